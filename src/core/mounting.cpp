#include "edenet_localization/core/mounting.hpp"

namespace edenet {
namespace {
double wrapped(double a) { return std::atan2(std::sin(a), std::cos(a)); }
}  // namespace

PlanarPose sensorPose(const PlanarPose& base, const Mounting& m) {
  const double c = std::cos(base.yaw), s = std::sin(base.yaw);
  return {base.stamp, base.x + c * m.x - s * m.y, base.y + s * m.x + c * m.y, wrapped(base.yaw + m.yaw)};
}

PlanarPose basePose(const PlanarPose& sensor, const Mounting& m) {
  const double yaw = wrapped(sensor.yaw - m.yaw);
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {sensor.stamp, sensor.x - (c * m.x - s * m.y), sensor.y - (s * m.x + c * m.y), yaw};
}

}  // namespace edenet
