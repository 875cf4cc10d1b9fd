// UTM <-> WGS84 latitude/longitude through GeographicLib (exact Transverse Mercator
// series of Karney 2011, sub-millimetre inside a zone).
#pragma once

namespace edenet {
namespace geo {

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
LatLon toLatLon(const Utm& utm);
/// Grid convergence at the position (deg): angle from grid north to true north.
double gridConvergenceDeg(const Utm& utm);

}  // namespace geo
}  // namespace edenet
