// Parameters are read once into a validated struct; every error names the key.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>

#include "edenet_localization/ros/localizer_ros.hpp"
#include "edenet_localization/ros/param_reader.hpp"

using edenet::node::ConfigError;
using edenet::node::readLocalizerParams;

namespace {

// Copies the shipped yaml into `ns` so a test can spoil one key of a valid config.
void copyShipped(const std::string& ns) {
  XmlRpc::XmlRpcValue shipped;
  ASSERT_TRUE(ros::param::get("/shipped_localizer", shipped));
  ros::param::set(ns, shipped);
}

std::string errorOf(const std::string& ns) {
  try {
    readLocalizerParams(ros::NodeHandle(ns));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(LocalizerParams, ShippedConfigLoads) {
  const edenet::LocalizerConfig p = readLocalizerParams(ros::NodeHandle("/shipped_localizer"));
  EXPECT_EQ(p.window.length, 100);
  EXPECT_EQ(p.preprocess.depth_bins, 64);
  EXPECT_EQ(p.preprocess.time_zero_mode, edenet::TimeZeroMode::kFirstBreakCommon);
  EXPECT_DOUBLE_EQ(p.preprocess.crop_end_ns, 32.0);
  EXPECT_DOUBLE_EQ(p.expected_rate_hz, 126.0);
}

TEST(LocalizerParams, UnknownKeyIsAnError) {
  copyShipped("/typo");
  ros::param::set("/typo/dewow_windw_ns", 3.0);
  const std::string e = errorOf("/typo");
  EXPECT_NE(e.find("unknown parameter"), std::string::npos) << e;
  EXPECT_NE(e.find("dewow_windw_ns"), std::string::npos) << e;
}

TEST(LocalizerParams, OutOfRangeValueNamesKeyAndValue) {
  copyShipped("/range");
  ros::param::set("/range/depth_bins", 1);
  const std::string e = errorOf("/range");
  EXPECT_NE(e.find("/range/depth_bins = 1"), std::string::npos) << e;
  EXPECT_NE(e.find("[2, 4096]"), std::string::npos) << e;

  copyShipped("/rate");
  ros::param::set("/rate/expected_rate_hz", -5.0);
  EXPECT_NE(errorOf("/rate").find("expected_rate_hz = -5"), std::string::npos);
}

TEST(LocalizerParams, WrongTypeAndBadEnumAreErrors) {
  copyShipped("/type");
  ros::param::set("/type/depth_bins", std::string("sixty-four"));
  EXPECT_NE(errorOf("/type").find("depth_bins must be an integer"), std::string::npos) << errorOf("/type");

  copyShipped("/enum");
  ros::param::set("/enum/time_zero_mode", std::string("sometimes"));
  const std::string e = errorOf("/enum");
  EXPECT_NE(e.find("time_zero_mode = 'sometimes'"), std::string::npos) << e;
}

TEST(LocalizerParams, DistanceModeNeedsAJumpLimitAboveTheSpacing) {
  copyShipped("/distance");
  ros::param::set("/distance/window_spacing_m", 0.05);
  EXPECT_EQ(errorOf("/distance"), "");
  ros::param::set("/distance/window_max_distance_jump_m", 0.01);
  EXPECT_NE(errorOf("/distance").find("window_max_distance_jump_m = 0.01"), std::string::npos)
      << errorOf("/distance");
}

TEST(LocalizerParams, IntegersAreAcceptedForRealValues) {
  copyShipped("/ints");
  ros::param::set("/ints/gain_max", 50);
  EXPECT_DOUBLE_EQ(readLocalizerParams(ros::NodeHandle("/ints")).preprocess.gain_max, 50.0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_params");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
