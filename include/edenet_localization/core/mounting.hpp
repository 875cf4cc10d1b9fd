// Where the GPR array sits on the vehicle: the pose of the array frame (GprScan
// header.frame_id) in the base frame, as a URDF or static_transform_publisher gives it.
// The map holds the ground positions the array saw, so a map is valid for any vehicle that
// carries the same array; the localizer matches the array's place and reports the
// vehicle's. Planar: height, roll and pitch of the mounting do not move the place seen.
#pragma once

#include <cmath>

#include "edenet_localization/core/pose_history.hpp"

namespace edenet {

struct Mounting {
  double x = 0.0, y = 0.0;  ///< array origin in the base frame (m): x forward, y left
  double yaw = 0.0;         ///< array heading relative to the base's (rad)

  bool identity() const { return x == 0.0 && y == 0.0 && yaw == 0.0; }
  /// Horizontal distance of the array from the base origin (m).
  double offset() const { return std::hypot(x, y); }
};

/// The array's pose for a base pose (base composed with the mounting).
PlanarPose sensorPose(const PlanarPose& base, const Mounting& m);
/// The base pose for an array pose (array composed with the inverse mounting).
PlanarPose basePose(const PlanarPose& sensor, const Mounting& m);

}  // namespace edenet
