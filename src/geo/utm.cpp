#include "edenet_localization/geo/utm.hpp"

#include <GeographicLib/UTMUPS.hpp>

#include <stdexcept>
#include <string>

namespace edenet::geo {

int standardZone(const LatLon& ll) { return GeographicLib::UTMUPS::StandardZone(ll.lat_deg, ll.lon_deg); }

Utm toUtm(const LatLon& ll, int zone) {
  Utm out;
  double gamma = 0.0, k = 0.0;
  GeographicLib::UTMUPS::Forward(ll.lat_deg, ll.lon_deg, out.zone, out.north, out.easting, out.northing,
                                 gamma, k, zone > 0 ? zone : GeographicLib::UTMUPS::STANDARD);
  return out;
}

Utm toUtmIn(const LatLon& ll, int zone, bool north) {
  Utm u;
  try {
    u = toUtm(ll, zone);
  } catch (const std::exception& e) {
    throw std::runtime_error("lat " + std::to_string(ll.lat_deg) + ", lon " + std::to_string(ll.lon_deg) +
                             " lies too far outside UTM zone " + std::to_string(zone) + " to project into it: " +
                             e.what());
  }
  if (u.north != north) u.northing += north ? -1e7 : 1e7;  // southern false northing 10 000 km
  u.north = north;
  return u;
}

LatLon toLatLon(const Utm& utm) {
  LatLon out;
  GeographicLib::UTMUPS::Reverse(utm.zone, utm.north, utm.easting, utm.northing, out.lat_deg, out.lon_deg);
  return out;
}

double gridConvergenceDeg(const Utm& utm) {
  double lat = 0.0, lon = 0.0, gamma = 0.0, k = 0.0;
  GeographicLib::UTMUPS::Reverse(utm.zone, utm.north, utm.easting, utm.northing, lat, lon, gamma, k);
  return gamma;
}

}  // namespace edenet::geo
