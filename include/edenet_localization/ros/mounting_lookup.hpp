// The array's mounting on tf: the transform base_frame <- sensor frame (the GprScan
// frame_id), static as a vehicle's URDF or static_transform_publisher gives it. One lookup
// for the node (its tf2_ros::Buffer) and the offline tools (a tf2::BufferCore filled from
// a bag's /tf_static), so a map and a replay read the same mounting; one message for the
// writers (simulator and importer bags, the trace adapter).
#pragma once

#include <string>

#include <geometry_msgs/TransformStamped.h>
#include <tf2/buffer_core.h>

#include "edenet_localization/core/mounting.hpp"

namespace edenet::node {

/// Empty when *out is set: the identity for a sensor frame that is empty or the base frame
/// itself, otherwise the planar part of the newest transform. Else why not, naming both
/// frames (*out unchanged).
std::string lookupMounting(const tf2::BufferCore& tf, const std::string& base_frame, const std::string& sensor_frame,
                           Mounting* out);

/// The static transform base_frame -> sensor_frame that places the array at `m`.
geometry_msgs::TransformStamped mountingTransform(const Mounting& m, const std::string& base_frame,
                                                  const std::string& sensor_frame, const ros::Time& stamp);

}  // namespace edenet::node
