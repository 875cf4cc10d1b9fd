#include "edenet_localization/geo/gps_fix.hpp"

#include <cmath>

namespace edenet::geo {

bool usable(const GpsFix& f) {
  return f.has_fix && std::isfinite(f.lat_deg) && std::isfinite(f.lon_deg) && std::fabs(f.lat_deg) <= 84.0 &&
         std::fabs(f.lon_deg) <= 180.0;
}

}  // namespace edenet::geo
