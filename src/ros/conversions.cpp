#include "edenet_localization/ros/conversions.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include <tf2/utils.h>

namespace edenet::node {

namespace {
int toInt(uint32_t value) { return value > static_cast<uint32_t>(INT_MAX) ? -1 : static_cast<int>(value); }
}  // namespace

void fromMsg(const edenet_localization::GprScan& msg, edenet::Sweep* out) {
  out->stamp = msg.header.stamp.toSec();
  out->channels = toInt(msg.channels);
  out->samples = toInt(msg.samples);
  out->sample_interval_ns = msg.sample_interval_ns;
  out->channel_spacing_m = msg.channel_spacing_m;
  out->data.assign(msg.data.begin(), msg.data.end());
}

edenet::geo::GpsFix fromMsg(const sensor_msgs::NavSatFix& msg) {
  edenet::geo::GpsFix f;
  f.stamp = msg.header.stamp.toSec();
  f.lat_deg = msg.latitude;
  f.lon_deg = msg.longitude;
  f.has_fix = msg.status.status >= sensor_msgs::NavSatStatus::STATUS_FIX;
  if (msg.position_covariance_type != sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN) {
    const double variance = std::max(msg.position_covariance[0], msg.position_covariance[4]);
    f.sigma_m = variance > 0 ? std::sqrt(variance) : 0.0;  // NaN stays NaN: usable() does not read it
  }
  return f;
}

edenet::PlanarPose fromMsg(const nav_msgs::Odometry& msg) {
  const geometry_msgs::Point& p = msg.pose.pose.position;
  return {msg.header.stamp.toSec(), p.x, p.y, tf2::getYaw(msg.pose.pose.orientation)};
}

edenet_localization::GprScanPtr toMsg(const edenet::Sweep& sweep, const std::string& frame_id) {
  edenet_localization::GprScanPtr msg(new edenet_localization::GprScan);
  msg->header.stamp.fromSec(sweep.stamp);
  msg->header.frame_id = frame_id;
  msg->channels = static_cast<uint32_t>(sweep.channels);
  msg->samples = static_cast<uint32_t>(sweep.samples);
  msg->sample_interval_ns = sweep.sample_interval_ns;
  msg->channel_spacing_m = sweep.channel_spacing_m;
  msg->data = sweep.data;
  return msg;
}

}  // namespace edenet::node
