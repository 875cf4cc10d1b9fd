#include "edenet_localization/ros/localization_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "edenet_localization/geo/utm.hpp"

namespace edenet::node {
namespace {

constexpr double kUnobserved = 1e6;     // variance of what the GPR cannot see
constexpr double kHeadingSigma = 0.1;   // rad: the map trajectory's heading at the entry
// m^2: the published x/y variance is at least this, so that a cluster of particles on one map
// entry does not claim centimetres (the evaluation's NEES uses the same floor:
// online_metrics.POSITION_VARIANCE_FLOOR_M2).
constexpr double kPositionVarianceFloor = 0.01;

double positionVariance(const edenet::LocalizerOutput& out) {
  return std::max(out.estimate.stddev_m * out.estimate.stddev_m, kPositionVarianceFloor);
}

double yawOf(const edenet::LocalizerOutput& out) { return out.estimate.heading_valid ? out.estimate.heading : 0.0; }

tf2::Transform planar(double x, double y, double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  return tf2::Transform(q, tf2::Vector3(x, y, 0.0));
}

}  // namespace

uint8_t statusOf(edenet::FilterStatus status) {
  using M = edenet_localization::Localization;
  switch (status) {
    case edenet::FilterStatus::kTracking: return M::STATUS_TRACKING;
    case edenet::FilterStatus::kRelocalizing: return M::STATUS_RELOCALIZING;
    case edenet::FilterStatus::kLost: return M::STATUS_LOST;
    case edenet::FilterStatus::kInitializing: break;
  }
  return M::STATUS_INITIALIZING;
}

edenet_localization::LocalizationPtr toLocalizationMsg(const edenet::LocalizerOutput& out,
                                                       const edenet::DescriptorMap& map, const std::string& frame) {
  edenet_localization::LocalizationPtr m(new edenet_localization::Localization);
  const edenet::FilterEstimate& e = out.estimate;
  m->header.stamp.fromSec(out.stamp);
  m->header.frame_id = frame;
  m->status = statusOf(e.status);
  m->easting = e.easting;
  m->northing = e.northing;
  m->utm_zone = static_cast<uint8_t>(map.meta.utm_zone);
  m->northern_hemisphere = map.meta.northern;
  m->heading = e.heading;
  m->heading_valid = e.heading_valid;
  m->position_stddev_m = e.stddev_m;
  m->confidence = static_cast<float>(e.confidence);
  m->map_entry = e.entry;
  m->descriptor_distance = out.descriptor_distance;
  m->map_id = map.checksum;
  m->candidates.resize(out.candidates.size());
  for (size_t i = 0; i < out.candidates.size(); ++i) {
    const edenet::LocalizerCandidate& c = out.candidates[i];
    edenet_localization::LocalizationCandidate& mc = m->candidates[i];
    mc.map_entry = c.entry;
    mc.easting = map.easting[c.entry];
    mc.northing = map.northing[c.entry];
    mc.descriptor_distance = c.distance;
    mc.score = c.score;
  }
  return m;
}

geometry_msgs::PoseWithCovarianceStampedPtr toPoseMsg(const edenet::LocalizerOutput& out, const std::string& frame) {
  geometry_msgs::PoseWithCovarianceStampedPtr m(new geometry_msgs::PoseWithCovarianceStamped);
  m->header.stamp.fromSec(out.stamp);
  m->header.frame_id = frame;
  tf2::toMsg(planar(out.estimate.easting, out.estimate.northing, yawOf(out)), m->pose.pose);
  const double var = positionVariance(out);
  m->pose.covariance[0] = m->pose.covariance[7] = var;               // x, y
  m->pose.covariance[14] = m->pose.covariance[21] = m->pose.covariance[28] = kUnobserved;  // z, roll, pitch
  m->pose.covariance[35] = out.estimate.heading_valid ? kHeadingSigma * kHeadingSigma : kUnobserved;
  return m;
}

sensor_msgs::NavSatFixPtr toNavSatFix(const edenet::LocalizerOutput& out, int utm_zone, bool northern,
                                      const std::string& frame) {
  sensor_msgs::NavSatFixPtr m(new sensor_msgs::NavSatFix);
  m->header.stamp.fromSec(out.stamp);
  m->header.frame_id = frame;
  edenet::geo::Utm utm;
  utm.zone = utm_zone;
  utm.north = northern;
  utm.easting = out.estimate.easting;
  utm.northing = out.estimate.northing;
  const edenet::geo::LatLon ll = edenet::geo::toLatLon(utm);
  m->latitude = ll.lat_deg;
  m->longitude = ll.lon_deg;
  m->altitude = std::numeric_limits<double>::quiet_NaN();  // the GPR does not observe height
  m->status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;  // closest category: a global fix
  m->status.status = out.estimate.status == edenet::FilterStatus::kTracking ? sensor_msgs::NavSatStatus::STATUS_FIX
                                                                             : sensor_msgs::NavSatStatus::STATUS_NO_FIX;
  const double var = positionVariance(out);
  m->position_covariance[0] = m->position_covariance[4] = var;
  m->position_covariance[8] = kUnobserved;
  m->position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
  return m;
}

geometry_msgs::TransformStamped mapToOdom(const edenet::LocalizerOutput& out, const edenet::PlanarPose& odom,
                                          const std::string& map_frame, const std::string& odom_frame) {
  const tf2::Transform map_base = planar(out.estimate.easting, out.estimate.northing, yawOf(out));
  const tf2::Transform odom_base = planar(odom.x, odom.y, odom.yaw);
  geometry_msgs::TransformStamped t;
  t.header.stamp.fromSec(out.stamp);
  t.header.frame_id = map_frame;
  t.child_frame_id = odom_frame;
  t.transform = tf2::toMsg(map_base * odom_base.inverse());
  return t;
}

geometry_msgs::TransformStamped mapToBase(const edenet::LocalizerOutput& out, const std::string& map_frame,
                                          const std::string& base_frame) {
  geometry_msgs::TransformStamped t;
  t.header.stamp.fromSec(out.stamp);
  t.header.frame_id = map_frame;
  t.child_frame_id = base_frame;
  t.transform = tf2::toMsg(planar(out.estimate.easting, out.estimate.northing, yawOf(out)));
  return t;
}

}  // namespace edenet::node
