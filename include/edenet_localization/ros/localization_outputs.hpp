// The localizer's answer as ROS messages: the package's Localization message, a
// PoseWithCovarianceStamped in the map's UTM frame, a NavSatFix of the same position (for
// GPS consumers such as robot_localization's navsat_transform) and the REP-105
// map -> odom transform. Pure conversions: no publishers, no state beyond odometry.
#pragma once

#include <deque>
#include <string>

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/NavSatFix.h>

#include "edenet_localization/Localization.h"
#include "edenet_localization/localize/localizer.hpp"

namespace edenet_ros {

/// Odometry poses of the last few seconds, looked up at an output's stamp (outputs are
/// stamped with their newest sweep, which odometry brackets a little later).
class OdomPoses {
 public:
  struct Pose {
    double stamp = 0.0, x = 0.0, y = 0.0, yaw = 0.0;
  };
  void add(const Pose& pose);
  /// Interpolated pose at `stamp` (the nearest end when outside the history); false if empty.
  bool at(double stamp, Pose* out) const;
  void clear() { poses_.clear(); }

 private:
  std::deque<Pose> poses_;
};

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
geometry_msgs::TransformStamped mapToOdom(const edenet::LocalizerOutput& out, const OdomPoses::Pose& odom,
                                          const std::string& map_frame, const std::string& odom_frame);
/// map -> base directly (no odometry).
geometry_msgs::TransformStamped mapToBase(const edenet::LocalizerOutput& out, const std::string& map_frame,
                                          const std::string& base_frame);

}  // namespace edenet_ros
