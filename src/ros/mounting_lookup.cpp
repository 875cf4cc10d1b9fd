#include "edenet_localization/ros/mounting_lookup.hpp"

#include <cmath>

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

geometry_msgs::TransformStamped mountingTransform(const Mounting& m, const std::string& base_frame,
                                                  const std::string& sensor_frame, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = base_frame;
  t.child_frame_id = sensor_frame;
  t.transform.translation.x = m.x;
  t.transform.translation.y = m.y;
  t.transform.rotation.z = std::sin(0.5 * m.yaw);
  t.transform.rotation.w = std::cos(0.5 * m.yaw);
  return t;
}

}  // namespace edenet::node
