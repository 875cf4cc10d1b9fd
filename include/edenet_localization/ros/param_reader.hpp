// The ROS parameter server as a ParamSource: a node's private namespace, read once at
// start through edenet::ParamReader (the same key lists the offline tools use with
// config files).
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "edenet_localization/core/params.hpp"
#include "edenet_localization/localize/localizer_config.hpp"

namespace edenet::node {

using edenet::ConfigError;

class RosParamSource : public edenet::ParamSource {
 public:
  explicit RosParamSource(const ros::NodeHandle& private_nh) : nh_(private_nh) {}

  bool has(const std::string& key) const override { return nh_.hasParam(key); }
  bool getBool(const std::string& key, bool* value) const override { return nh_.getParam(key, *value); }
  /// An integer only: NodeHandle::getParam(int) rounds a float (64.5 -> 65), which the
  /// offline reader (FlatYaml) refuses; here both refuse it.
  bool getInt(const std::string& key, int* value) const override;
  // getParam(double) accepts integers too, so `gain_max: 100` works.
  bool getDouble(const std::string& key, double* value) const override { return nh_.getParam(key, *value); }
  bool getString(const std::string& key, std::string* value) const override { return nh_.getParam(key, *value); }
  std::vector<std::string> keys() const override;
  std::string where() const override { return nh_.getNamespace(); }

 private:
  ros::NodeHandle nh_;
};

/// A node's private namespace read by `read(ParamReader&)` (one of the core's readers),
/// with diagnostic_updater's own key accepted and every other unread key refused.
template <typename Read>
auto readNodeParams(const ros::NodeHandle& private_nh, Read read) {
  const RosParamSource source(private_nh);
  edenet::ParamReader p(source);
  auto config = read(p);
  p.accept("diagnostic_period");  // read by diagnostic_updater itself
  p.rejectUnknownKeys();
  return config;
}

/// `package://<package>/<path>` (the ROS resource convention of URDF meshes and
/// camera_info_url) as a file path in that package; any other text unchanged. Throws
/// ConfigError naming `what` when the package is not found.
std::string resolvePackageUrl(const std::string& url, const std::string& what);
/// The weights and map paths of `config` resolved as above.
void resolvePackageUrls(edenet::LocalizerConfig* config);

}  // namespace edenet::node
