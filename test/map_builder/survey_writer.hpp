// Small survey bags written message by message, so a test knows every stamp, count and
// fault it put in (validator and zone tests).
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/NavSatFix.h>
#include <unistd.h>

#include <string>

#include "edenet_localization/GprScan.h"

namespace edenet::test::survey_writer {

inline std::string tempBag(const std::string& name) {
  return "/tmp/edenet_mapbuilder_" + std::to_string(getpid()) + "_" + name + ".bag";
}

inline ros::Time stampOf(double t) { return ros::Time(t); }

inline void scan(rosbag::Bag& bag, double t, uint32_t channels = 11, uint32_t samples = 64,
                 double interval_ns = 0.1, double header_offset_s = 0.0) {
  // Recorded at t; header_offset_s != 0 makes the message's own stamp disagree (a clock jump).
  edenet_localization::GprScan m;
  m.header.stamp = stampOf(t + header_offset_s);
  m.header.frame_id = "gpr_array";
  m.channels = channels;
  m.samples = samples;
  m.sample_interval_ns = interval_ns;
  m.channel_spacing_m = channels > 1 ? 0.075 : 0.0;
  m.data.assign(static_cast<size_t>(channels) * samples, 1.0f);
  bag.write("/gpr/scan", stampOf(t), m);
}

inline void odom(rosbag::Bag& bag, double t, double x) {
  nav_msgs::Odometry m;
  m.header.stamp = stampOf(t);
  m.pose.pose.position.x = x;
  m.pose.pose.orientation.w = 1.0;
  bag.write("/odom", m.header.stamp, m);
}

inline void pose(rosbag::Bag& bag, double t, double x, double y, const std::string& topic = "/ground_truth/pose") {
  geometry_msgs::PoseStamped m;
  m.header.stamp = stampOf(t);
  m.header.frame_id = "utm";
  m.pose.position.x = x;
  m.pose.position.y = y;
  m.pose.orientation.w = 1.0;
  bag.write(topic, m.header.stamp, m);
}

inline void fix(rosbag::Bag& bag, double t, double lat, double lon, bool has_fix = true) {
  sensor_msgs::NavSatFix m;
  m.header.stamp = stampOf(t);
  m.status.status = has_fix ? sensor_msgs::NavSatStatus::STATUS_FIX : sensor_msgs::NavSatStatus::STATUS_NO_FIX;
  m.latitude = lat;
  m.longitude = lon;
  bag.write("/gps/fix", m.header.stamp, m);
}

}  // namespace edenet::test::survey_writer
