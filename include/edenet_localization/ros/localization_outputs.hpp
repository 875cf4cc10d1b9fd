// The localizer's answer as ROS messages: the package's Localization message, a
// PoseWithCovarianceStamped in the map's UTM frame, a NavSatFix of the same position (for
// GPS consumers such as robot_localization's navsat_transform) and the REP-105
// map -> odom transform. Pure conversions: no publishers, no state.
#pragma once

#include <string>

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/NavSatFix.h>

#include "edenet_localization/Localization.h"
#include "edenet_localization/core/pose_history.hpp"
#include "edenet_localization/localize/localizer.hpp"

namespace edenet::node {

/// Status constant of the message for a filter status.
uint8_t statusOf(edenet::FilterStatus status);

edenet_localization::LocalizationPtr toLocalizationMsg(const edenet::LocalizerOutput& out,
                                                       const edenet::DescriptorMap& map, const std::string& frame);
/// Covariance: the filter's spread on x and y; heading from the map's trajectory with a
/// fixed 0.1 rad (unknown heading: 1e6); z, roll and pitch unobserved (1e6).
geometry_msgs::PoseWithCovarianceStampedPtr toPoseMsg(const edenet::LocalizerOutput& out, const std::string& frame);
sensor_msgs::NavSatFixPtr toNavSatFix(const edenet::LocalizerOutput& out, int utm_zone, bool northern,
                                      const std::string& frame);
/// map -> odom such that map -> odom -> base equals the estimate at the output's stamp.
geometry_msgs::TransformStamped mapToOdom(const edenet::LocalizerOutput& out, const edenet::PlanarPose& odom,
                                          const std::string& map_frame, const std::string& odom_frame);
/// map -> base directly (no odometry).
geometry_msgs::TransformStamped mapToBase(const edenet::LocalizerOutput& out, const std::string& map_frame,
                                          const std::string& base_frame);

}  // namespace edenet::node
