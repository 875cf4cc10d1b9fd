// Odometry samples checked before they reach any state.
//
// One NaN position would otherwise travel into the travelled distance and poison every
// later lookup (every sweep then lacks a distance); a position of 1e300 m makes each later
// 5 cm step vanish in the sum, so the window never fills again. A sample is refused, not
// clamped: the next good one continues the path.
#pragma once

namespace edenet {

enum class OdometryFault { kNone, kBadStamp, kNonFinite, kAbsurdPosition, kCount };

const char* odometryFaultName(OdometryFault fault);

/// Largest |x| or |y| accepted (m): a UTM northing in the southern hemisphere's false
/// northing is 1e7 m, so any planar frame a vehicle uses stays well inside 1e8 m.
constexpr double kMaxOdometryCoordinateM = 1e8;

/// The fault of one odometry sample (stamp in s, position in m, yaw in rad), or kNone.
OdometryFault checkOdometry(double stamp, double x, double y, double yaw);

}  // namespace edenet
