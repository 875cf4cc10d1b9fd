// The published contract of one estimate (docs/localizer.md, "Topics and frames"): the
// pose and its covariance, the NavSatFix at the same place (checked by an independent
// GeographicLib projection back to UTM), its status and covariance, and the REP-105
// map -> odom transform that, composed with the odometry, gives the estimate.
#include <GeographicLib/UTMUPS.hpp>
#include <gtest/gtest.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>

#include "edenet_localization/ros/localization_outputs.hpp"

namespace {

using edenet::FilterStatus;
using edenet::LocalizerOutput;

LocalizerOutput estimate(FilterStatus status, bool heading_valid) {
  LocalizerOutput out;
  out.stamp = 1700000123.25;
  out.estimate.status = status;
  out.estimate.easting = 345678.9;   // UTM zone 19N, near Boston
  out.estimate.northing = 4712345.6;
  out.estimate.heading = 2.5;
  out.estimate.heading_valid = heading_valid;
  out.estimate.stddev_m = 0.7;
  out.estimate.confidence = 0.8;
  return out;
}

TEST(LocalizationOutputs, PoseCarriesTheSpreadAsXYVarianceAndLeavesWhatIsUnseenOpen) {
  const auto pose = edenet::node::toPoseMsg(estimate(FilterStatus::kTracking, true), "utm");
  EXPECT_EQ(pose->header.frame_id, "utm");
  EXPECT_NEAR(pose->header.stamp.toSec(), 1700000123.25, 1e-6);
  EXPECT_DOUBLE_EQ(pose->pose.pose.position.x, 345678.9);
  EXPECT_DOUBLE_EQ(pose->pose.pose.position.y, 4712345.6);
  EXPECT_NEAR(tf2::getYaw(pose->pose.pose.orientation), 2.5, 1e-12);
  const auto& c = pose->pose.covariance;
  EXPECT_NEAR(c[0], 0.49, 1e-12);
  EXPECT_NEAR(c[7], 0.49, 1e-12);
  EXPECT_EQ(c[1], 0.0);  // x and y independent
  EXPECT_EQ(c[14], 1e6);
  EXPECT_EQ(c[21], 1e6);
  EXPECT_EQ(c[28], 1e6);
  EXPECT_NEAR(c[35], 0.01, 1e-12);  // heading 0.1 rad from the map's trajectory
  const auto unknown = edenet::node::toPoseMsg(estimate(FilterStatus::kTracking, false), "utm");
  EXPECT_EQ(unknown->pose.covariance[35], 1e6);  // no heading: yaw unobserved
  EXPECT_NEAR(tf2::getYaw(unknown->pose.pose.orientation), 0.0, 1e-12);
}

TEST(LocalizationOutputs, ATightClusterStillPublishesATenthOfAMetre) {
  // Particles gathered on one map entry spread over centimetres; the published x/y variance
  // is at least 0.01 m^2 on both messages (the evaluation's NEES uses the same floor).
  LocalizerOutput tight = estimate(FilterStatus::kTracking, true);
  tight.estimate.stddev_m = 0.03;
  const auto pose = edenet::node::toPoseMsg(tight, "utm");
  EXPECT_NEAR(pose->pose.covariance[0], 0.01, 1e-12);
  EXPECT_NEAR(pose->pose.covariance[7], 0.01, 1e-12);
  const auto fix = edenet::node::toNavSatFix(tight, 19, true, "gps");
  EXPECT_NEAR(fix->position_covariance[0], 0.01, 1e-12);
  EXPECT_NEAR(fix->position_covariance[4], 0.01, 1e-12);
}

TEST(LocalizationOutputs, NavSatFixIsTheSamePlaceWithItsStatusAndCovariance) {
  for (const FilterStatus s : {FilterStatus::kTracking, FilterStatus::kRelocalizing}) {
    const auto fix = edenet::node::toNavSatFix(estimate(s, true), 19, true, "base_link");
    int zone = 0;
    bool north = false;
    double x = 0.0, y = 0.0;
    GeographicLib::UTMUPS::Forward(fix->latitude, fix->longitude, zone, north, x, y, 19);
    EXPECT_EQ(zone, 19);
    EXPECT_TRUE(north);
    EXPECT_NEAR(x, 345678.9, 1e-3);
    EXPECT_NEAR(y, 4712345.6, 1e-3);
    EXPECT_EQ(fix->status.status, s == FilterStatus::kTracking ? sensor_msgs::NavSatStatus::STATUS_FIX
                                                               : sensor_msgs::NavSatStatus::STATUS_NO_FIX);
    EXPECT_EQ(fix->position_covariance_type, sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN);
    EXPECT_NEAR(fix->position_covariance[0], 0.49, 1e-12);
    EXPECT_NEAR(fix->position_covariance[4], 0.49, 1e-12);
    EXPECT_TRUE(std::isnan(fix->altitude));
    EXPECT_EQ(fix->header.frame_id, "base_link");
  }
}

TEST(LocalizationOutputs, MapToOdomComposedWithTheOdometryIsTheEstimate) {
  const LocalizerOutput out = estimate(FilterStatus::kTracking, true);
  const edenet::PlanarPose odom{out.stamp, 12.0, -3.5, 0.4};
  const geometry_msgs::TransformStamped t = edenet::node::mapToOdom(out, odom, "utm", "odom");
  EXPECT_EQ(t.header.frame_id, "utm");
  EXPECT_EQ(t.child_frame_id, "odom");
  tf2::Transform map_odom, odom_base;
  tf2::fromMsg(t.transform, map_odom);
  tf2::Quaternion q;
  q.setRPY(0, 0, odom.yaw);
  odom_base = tf2::Transform(q, tf2::Vector3(odom.x, odom.y, 0));
  const tf2::Transform map_base = map_odom * odom_base;
  EXPECT_NEAR(map_base.getOrigin().x(), 345678.9, 1e-6);
  EXPECT_NEAR(map_base.getOrigin().y(), 4712345.6, 1e-6);
  EXPECT_NEAR(tf2::getYaw(map_base.getRotation()), 2.5, 1e-9);

  const geometry_msgs::TransformStamped direct = edenet::node::mapToBase(out, "utm", "base_link");
  EXPECT_EQ(direct.child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(direct.transform.translation.x, 345678.9);
  EXPECT_NEAR(tf2::getYaw(direct.transform.rotation), 2.5, 1e-12);
}

}  // namespace
