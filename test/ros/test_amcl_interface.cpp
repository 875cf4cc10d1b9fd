// The amcl-style conversions: which initial poses are refused and why, the sigma taken
// from the covariance, the heading from the orientation, the particle cloud's poses and the map entries' subsampling.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "edenet_localization/ros/amcl_interface.hpp"

using edenet::node::InitialPose;

namespace {

geometry_msgs::PoseWithCovarianceStamped clicked(const std::string& frame, double x, double y, double var_x,
                                                 double var_y) {
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header.frame_id = frame;
  m.header.stamp.fromSec(12.5);
  m.pose.pose.position.x = x;
  m.pose.pose.position.y = y;
  m.pose.pose.orientation.w = 1.0;
  m.pose.covariance[0] = var_x;
  m.pose.covariance[7] = var_y;
  return m;
}

}  // namespace

TEST(AmclInterface, InitialPoseTakesTheLargerSigmaInTheMapFrame) {
  InitialPose p;
  ASSERT_EQ(edenet::node::fromMsg(clicked("utm", 300100.0, 4700000.0, 0.25, 4.0), "utm", &p), "");
  EXPECT_DOUBLE_EQ(p.stamp, 12.5);
  EXPECT_DOUBLE_EQ(p.easting, 300100.0);
  EXPECT_DOUBLE_EQ(p.northing, 4700000.0);
  EXPECT_DOUBLE_EQ(p.sigma_m, 2.0);
  EXPECT_EQ(edenet::node::fromMsg(clicked("/utm", 1, 2, 0, 0), "utm", &p), "");  // tf1-style name
  EXPECT_DOUBLE_EQ(p.sigma_m, 0.0);  // the localizer applies its floor
}

TEST(AmclInterface, InitialPoseHeadingFromTheOrientation) {
  InitialPose p;
  auto m = clicked("utm", 1, 2, 1, 1);
  m.pose.pose.orientation.z = 2.0 * std::sin(0.5);  // yaw 1 rad, not normalised (a tool's quaternion)
  m.pose.pose.orientation.w = 2.0 * std::cos(0.5);
  ASSERT_EQ(edenet::node::fromMsg(m, "utm", &p), "");
  EXPECT_NEAR(p.yaw, 1.0, 1e-12);
  m.pose.pose.orientation.z = m.pose.pose.orientation.w = 0.0;  // no orientation at all
  ASSERT_EQ(edenet::node::fromMsg(m, "utm", &p), "");
  EXPECT_TRUE(std::isnan(p.yaw));  // the localizer then widens sigma by the mounting's offset
}

TEST(AmclInterface, InitialPoseRefusals) {
  InitialPose p;
  EXPECT_EQ(edenet::node::fromMsg(clicked("map", 1, 2, 1, 1), "utm", &p), "frame 'map' is not the map frame 'utm'");
  EXPECT_NE(edenet::node::fromMsg(clicked("", 1, 2, 1, 1), "utm", &p), "");
  EXPECT_NE(edenet::node::fromMsg(clicked("utm", NAN, 2, 1, 1), "utm", &p).find("must be finite"), std::string::npos);
  EXPECT_NE(edenet::node::fromMsg(clicked("utm", 1, 2, INFINITY, 1), "utm", &p), "");
  EXPECT_NE(edenet::node::fromMsg(clicked("utm", 1, 2, 1, -1), "utm", &p).find(">= 0"), std::string::npos);
}

TEST(AmclInterface, ParticleCloudPosesAreHeadedAlongTheRun) {
  const std::vector<edenet::PlaceFilter::ParticlePose> particles = {{300000.0, 4700000.0, M_PI / 2, 0.5},
                                                                    {300001.0, 4700002.0, 0.0, 0.5}};
  const auto m = edenet::node::toParticleCloud(particles, "utm", 3.25);
  EXPECT_EQ(m->header.frame_id, "utm");
  EXPECT_DOUBLE_EQ(m->header.stamp.toSec(), 3.25);
  ASSERT_EQ(m->poses.size(), 2u);
  EXPECT_DOUBLE_EQ(m->poses[0].position.x, 300000.0);
  EXPECT_NEAR(m->poses[0].orientation.z, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(m->poses[0].orientation.w, std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(m->poses[1].position.y, 4700002.0);
  EXPECT_DOUBLE_EQ(m->poses[1].orientation.w, 1.0);
}

TEST(AmclInterface, MapEntriesAreSubsampledToTheLimit) {
  edenet::DescriptorMap map;
  map.dim = 1;
  map.meta.runs = {"a"};
  const float d = 0;
  for (int i = 0; i < 1001; ++i) map.add(&d, 300000.0 + i, 4700000.0, NAN, 0, i);  // heading unknown
  const edenet::MapTrack track(map);
  const auto all = edenet::node::toMapEntries(track, "utm", 5000);
  EXPECT_EQ(all->poses.size(), 1001u);
  EXPECT_EQ(all->header.frame_id, "utm");
  EXPECT_NEAR(all->poses[10].orientation.w, 1.0, 1e-12);  // eastward, from the run's direction
  const auto some = edenet::node::toMapEntries(track, "utm", 400);  // every 3rd: 334 poses
  EXPECT_EQ(some->poses.size(), 334u);
  EXPECT_DOUBLE_EQ(some->poses[1].position.x, 300003.0);
}
