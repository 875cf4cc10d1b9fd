// UTM <-> WGS84 latitude/longitude through GeographicLib (exact Transverse Mercator
// series of Karney 2011, sub-millimetre inside a zone).
#pragma once

namespace edenet::geo {

struct LatLon {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

/// A UTM position. `zone` 1..60, `north` true for the northern hemisphere.
struct Utm {
  int zone = 0;
  bool north = true;
  double easting = 0.0;   ///< m
  double northing = 0.0;  ///< m
};

/// Standard zone for the position (GeographicLib's rules, incl. Norway/Svalbard).
int standardZone(const LatLon& ll);
/// Forward projection; `zone` <= 0 picks the standard zone, otherwise that zone is forced
/// (a route that crosses a zone boundary stays in one metric frame).
Utm toUtm(const LatLon& ll, int zone = 0);
/// Projection into the given zone and hemisphere, whatever the position's own: a run that
/// crosses a zone boundary or the equator stays in one metric frame (the other hemisphere
/// only moves the false northing by 10 000 km). Throws std::runtime_error when the
/// position lies too far from the zone for GeographicLib to project it.
Utm toUtmIn(const LatLon& ll, int zone, bool north);
LatLon toLatLon(const Utm& utm);
/// Grid convergence at the position (deg): angle from grid north to true north.
double gridConvergenceDeg(const Utm& utm);

}  // namespace edenet::geo
