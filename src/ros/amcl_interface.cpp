#include "edenet_localization/ros/amcl_interface.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

namespace edenet::node {
namespace {

geometry_msgs::Pose planarPose(double x, double y, double yaw) {
  geometry_msgs::Pose p;
  p.position.x = x;
  p.position.y = y;
  p.orientation.z = std::sin(0.5 * yaw);
  p.orientation.w = std::cos(0.5 * yaw);
  return p;
}

}  // namespace

std::string fromMsg(const geometry_msgs::PoseWithCovarianceStamped& msg, const std::string& map_frame,
                    InitialPose* out) {
  std::string frame = msg.header.frame_id;
  if (!frame.empty() && frame[0] == '/') frame.erase(0, 1);  // tf1 style
  if (frame != map_frame) return "frame '" + msg.header.frame_id + "' is not the map frame '" + map_frame + "'";
  const geometry_msgs::Point& p = msg.pose.pose.position;
  const double var_x = msg.pose.covariance[0], var_y = msg.pose.covariance[7];
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(var_x) || !std::isfinite(var_y) || var_x < 0 ||
      var_y < 0) {
    std::ostringstream why;
    why << "position (" << p.x << ", " << p.y << ") and x/y variances (" << var_x << ", " << var_y
        << ") must be finite, the variances >= 0";
    return why.str();
  }
  out->stamp = msg.header.stamp.toSec();
  out->easting = p.x;
  out->northing = p.y;
  out->sigma_m = std::sqrt(std::max(var_x, var_y));
  const geometry_msgs::Quaternion& q = msg.pose.pose.orientation;
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  // A zero quaternion (a tool that only sets the position) says nothing about the heading.
  out->yaw = std::isfinite(norm) && norm > 1e-6 ? tf2::getYaw(tf2::Quaternion(q.x, q.y, q.z, q.w).normalized()) : NAN;
  return "";
}

geometry_msgs::PoseArrayPtr toParticleCloud(const std::vector<edenet::PlaceFilter::ParticlePose>& particles,
                                            const std::string& frame, double stamp) {
  geometry_msgs::PoseArrayPtr m(new geometry_msgs::PoseArray);
  m->header.frame_id = frame;
  m->header.stamp.fromSec(stamp);
  m->poses.reserve(particles.size());
  for (const auto& p : particles) m->poses.push_back(planarPose(p.easting, p.northing, p.heading));
  return m;
}

geometry_msgs::PoseArrayPtr toMapEntries(const edenet::MapTrack& track, const std::string& frame,
                                         size_t max_poses) {
  geometry_msgs::PoseArrayPtr m(new geometry_msgs::PoseArray);
  m->header.frame_id = frame;
  const edenet::DescriptorMap& map = track.map();
  const size_t n = map.size();
  const size_t stride = std::max<size_t>(1, (n + max_poses - 1) / std::max<size_t>(1, max_poses));
  m->poses.reserve(n / stride + 1);
  for (size_t i = 0; i < n; i += stride) {
    const auto e = static_cast<uint32_t>(i);
    const double yaw = track.headingAt(track.runOf(e), track.arcOf(e));
    m->poses.push_back(planarPose(map.easting[e], map.northing[e], yaw));
  }
  return m;
}

}  // namespace edenet::node
