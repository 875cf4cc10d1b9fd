#include "edenet_localization/core/odometry_check.hpp"

#include <cmath>

namespace edenet {

const char* odometryFaultName(OdometryFault fault) {
  switch (fault) {
    case OdometryFault::kNone: return "none";
    case OdometryFault::kBadStamp: return "bad_stamp";
    case OdometryFault::kNonFinite: return "non_finite";
    case OdometryFault::kAbsurdPosition: return "absurd_position";
    case OdometryFault::kCount: break;
  }
  return "unknown";
}

OdometryFault checkOdometry(double stamp, double x, double y, double yaw) {
  if (!std::isfinite(stamp) || stamp < 0.0) return OdometryFault::kBadStamp;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw)) return OdometryFault::kNonFinite;
  if (std::fabs(x) > kMaxOdometryCoordinateM || std::fabs(y) > kMaxOdometryCoordinateM) {
    return OdometryFault::kAbsurdPosition;
  }
  return OdometryFault::kNone;
}

}  // namespace edenet
