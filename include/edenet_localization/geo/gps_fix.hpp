// A GPS fix as the localizer and the offline tools take it (sensor_msgs/NavSatFix without
// ROS): which fixes are usable is decided here once, for the node, the map builder, the
// bag validator and the replays alike.
#pragma once

namespace edenet::geo {

struct GpsFix {
  double stamp = 0.0;
  double lat_deg = 0.0, lon_deg = 0.0;
  bool has_fix = false;  ///< the receiver's status is at least STATUS_FIX
  double sigma_m = 0.0;  ///< horizontal 1-sigma from the covariance; 0: unknown
};

/// A fix with a position that UTM can hold: has_fix, finite, |latitude| <= 84 deg.
bool usable(const GpsFix& fix);

}  // namespace edenet::geo
