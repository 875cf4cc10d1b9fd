#include "edenet_localization/ros/conversions.hpp"

#include <climits>

namespace edenet_ros {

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

}  // namespace edenet_ros
