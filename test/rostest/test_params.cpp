// Parameters are read once into a validated struct; every error names the key.
#include <gtest/gtest.h>
#include <ros/package.h>
#include <ros/ros.h>

#include <string>

#include "edenet_localization/core/flat_yaml.hpp"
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

// A float for an integer parameter is an error on the node as offline (roscpp's getParam
// alone would round it: 64.5 -> 65).
TEST(LocalizerParams, AFloatForAnIntegerIsAnError) {
  copyShipped("/float_int");
  ros::param::set("/float_int/depth_bins", 64.5);
  EXPECT_NE(errorOf("/float_int").find("depth_bins must be an integer"), std::string::npos) << errorOf("/float_int");
}

namespace {
std::string packageFile(const std::string& relative) {
  return ros::package::getPath("edenet_localization") + "/" + relative;
}
}  // namespace

// params.test loaded test/rostest/yaml11_values.yaml with rosparam (PyYAML, YAML 1.1): the
// offline reader (FlatYaml over the same file) must give every key the type and value the
// parameter server holds, through each getter the parameter readers use.
TEST(LocalizerParams, TheOfflineReaderTypesYamlAsRosparamDoes) {
  const edenet::FlatYaml offline = edenet::FlatYaml::load(packageFile("test/rostest/yaml11_values.yaml"));
  const edenet::node::RosParamSource node(ros::NodeHandle("/yaml11_values"));
  ASSERT_EQ(offline.keys(), node.keys());
  ASSERT_GE(offline.keys().size(), 25u);
  for (const std::string& key : offline.keys()) {
    bool b1 = false, b2 = false;
    int i1 = 0, i2 = 0;
    double d1 = 0, d2 = 0;
    std::string s1, s2;
    EXPECT_EQ(offline.getBool(key, &b1), node.getBool(key, &b2)) << key << " as a boolean";
    EXPECT_EQ(b1, b2) << key;
    EXPECT_EQ(offline.getInt(key, &i1), node.getInt(key, &i2)) << key << " as an integer";
    EXPECT_EQ(i1, i2) << key;
    EXPECT_EQ(offline.getDouble(key, &d1), node.getDouble(key, &d2)) << key << " as a number";
    EXPECT_EQ(d1, d2) << key;
    EXPECT_EQ(offline.getString(key, &s1), node.getString(key, &s2)) << key << " as a string";
    EXPECT_EQ(s1, s2) << key;
  }
}

// The shipped config with an overlay in YAML 1.1 spellings (yes, off, False, .25, 0x20,
// 1_000): the node and the offline reader read the same configuration.
TEST(LocalizerParams, TheNodeAndTheOfflineReaderReadOneConfiguration) {
  const edenet::LocalizerConfig node = readLocalizerParams(ros::NodeHandle("/yaml11_localizer"));
  edenet::FlatYaml yaml = edenet::FlatYaml::load(packageFile("config/localizer.yaml"));
  yaml.overlay(edenet::FlatYaml::load(packageFile("test/rostest/yaml11_overlay.yaml")));
  edenet::ParamReader reader(yaml);
  const edenet::LocalizerConfig offline = edenet::readLocalizerConfig(reader);
  reader.rejectUnknownKeys();
  EXPECT_TRUE(node.gps_prior.enabled);
  EXPECT_EQ(offline.gps_prior.enabled, node.gps_prior.enabled);
  EXPECT_FALSE(node.output.publish_tf);
  EXPECT_EQ(offline.output.publish_tf, node.output.publish_tf);
  EXPECT_FALSE(node.preprocess.remove_dc);
  EXPECT_EQ(offline.preprocess.remove_dc, node.preprocess.remove_dc);
  EXPECT_DOUBLE_EQ(node.preprocess.first_break_threshold, 0.25);
  EXPECT_EQ(offline.preprocess.first_break_threshold, node.preprocess.first_break_threshold);
  EXPECT_EQ(node.preprocess.depth_bins, 32);
  EXPECT_EQ(offline.preprocess.depth_bins, node.preprocess.depth_bins);
  EXPECT_DOUBLE_EQ(node.preprocess.gain_max, 1000.0);
  EXPECT_EQ(offline.preprocess.gain_max, node.preprocess.gain_max);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_params");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
