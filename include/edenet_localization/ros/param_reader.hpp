// The ROS parameter server as a ParamSource: a node's private namespace, read once at
// start through edenet::ParamReader (the same key lists the offline tools use with
// config files).
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "edenet_localization/core/params.hpp"

namespace edenet_ros {

using edenet::ConfigError;

class RosParamSource : public edenet::ParamSource {
 public:
  explicit RosParamSource(const ros::NodeHandle& private_nh) : nh_(private_nh) {}

  bool has(const std::string& key) const override { return nh_.hasParam(key); }
  bool getBool(const std::string& key, bool* value) const override { return nh_.getParam(key, *value); }
  bool getInt(const std::string& key, int* value) const override { return nh_.getParam(key, *value); }
  // getParam(double) accepts integers too, so `gain_max: 100` works.
  bool getDouble(const std::string& key, double* value) const override { return nh_.getParam(key, *value); }
  bool getString(const std::string& key, std::string* value) const override { return nh_.getParam(key, *value); }
  std::vector<std::string> keys() const override;
  std::string where() const override { return nh_.getNamespace(); }

 private:
  ros::NodeHandle nh_;
};

}  // namespace edenet_ros
