// Reads a node's private parameters once, remembers which keys were read, and turns
// anything else found in the namespace into an error (a typo in a yaml must not pass
// silently, as cartographer_ros insists).
#pragma once

#include <ros/node_handle.h>

#include <set>
#include <stdexcept>
#include <string>

#include "edenet_localization/core/preprocess.hpp"
#include "edenet_localization/core/scan_pipeline.hpp"

namespace edenet_ros {

/// A configuration error: names the parameter, the value and what is allowed.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& private_nh) : nh_(private_nh) {}

  /// The value of `key`, or `fallback` when unset. A value of the wrong type is a
  /// ConfigError naming the key.
  bool get(const std::string& key, bool fallback);
  int get(const std::string& key, int fallback);
  double get(const std::string& key, double fallback);
  std::string get(const std::string& key, const std::string& fallback);

  /// Throws ConfigError listing every key in the private namespace that was not read.
  void rejectUnknownKeys() const;

  const std::string& ns() const { return nh_.getNamespace(); }

 private:
  template <typename T>
  T read(const std::string& key, const T& fallback, const char* type_name);

  ros::NodeHandle nh_;
  std::set<std::string> read_;
};

/// Reads the scan core's parameters (keys as in config/localizer.yaml) and validates them.
edenet::PreprocessConfig readPreprocessConfig(ParamReader& params);
edenet::WindowConfig readWindowConfig(ParamReader& params);

}  // namespace edenet_ros
