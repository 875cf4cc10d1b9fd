#include "edenet_localization/ros/mounting_lookup.hpp"

#include <tf2/exceptions.h>
#include <tf2/utils.h>

namespace edenet::node {
namespace {
std::string withoutSlash(const std::string& frame) {  // tf1 style "/gpr_array"
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}
}  // namespace

std::string lookupMounting(const tf2::BufferCore& tf, const std::string& base_frame, const std::string& sensor_frame,
                           Mounting* out) {
  const std::string base = withoutSlash(base_frame), sensor = withoutSlash(sensor_frame);
  if (sensor.empty() || sensor == base) {
    *out = Mounting{};
    return "";
  }
  try {
    const geometry_msgs::TransformStamped t = tf.lookupTransform(base, sensor, ros::Time(0));
    *out = Mounting{t.transform.translation.x, t.transform.translation.y, tf2::getYaw(t.transform.rotation)};
    return "";
  } catch (const tf2::TransformException& e) {
    return "no tf from " + base + " to the array frame " + sensor + " (" + e.what() + ")";
  }
}

}  // namespace edenet::node
