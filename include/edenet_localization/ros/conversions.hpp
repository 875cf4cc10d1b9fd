// ROS messages <-> the ROS-free types of the core: GprScan <-> Sweep, NavSatFix -> GpsFix,
// Odometry -> PlanarPose (one conversion each, for the node and the offline tools).
#pragma once

#include <string>

#include <nav_msgs/Odometry.h>
#include <sensor_msgs/NavSatFix.h>

#include "edenet_localization/GprScan.h"
#include "edenet_localization/core/pose_history.hpp"
#include "edenet_localization/geo/gps_fix.hpp"
#include "edenet_localization/core/sweep.hpp"

namespace edenet::node {

/// Fills `out` from `msg`, reusing out's buffer (no allocation once sized). Sizes that
/// do not fit an int become -1 so that validateSweep() rejects them by name.
void fromMsg(const edenet_localization::GprScan& msg, edenet::Sweep* out);

/// The fix, its status and its horizontal sigma (the larger of the E/N variances; 0 when unknown).
edenet::geo::GpsFix fromMsg(const sensor_msgs::NavSatFix& msg);
/// The planar odometry pose (x, y, yaw about z).
edenet::PlanarPose fromMsg(const nav_msgs::Odometry& msg);

/// A new message holding `sweep`, stamped with sweep.stamp.
edenet_localization::GprScanPtr toMsg(const edenet::Sweep& sweep, const std::string& frame_id);

}  // namespace edenet::node
