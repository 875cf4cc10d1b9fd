#include "edenet_localization/ros/param_reader.hpp"

#include <ros/package.h>

#include <set>

namespace edenet::node {

bool RosParamSource::getInt(const std::string& key, int* value) const {
  XmlRpc::XmlRpcValue v;
  if (!nh_.getParam(key, v) || v.getType() != XmlRpc::XmlRpcValue::TypeInt) return false;
  *value = static_cast<int>(v);
  return true;
}

std::vector<std::string> RosParamSource::keys() const {
  std::vector<std::string> names;
  ros::NodeHandle(nh_).getParamNames(names);
  const std::string ns = nh_.getNamespace();
  const std::string prefix = ns == "/" ? "/" : ns + "/";
  std::set<std::string> keys;
  for (const std::string& name : names) {
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    keys.insert(name.substr(prefix.size(), name.find('/', prefix.size()) - prefix.size()));
  }
  return {keys.begin(), keys.end()};
}

std::string resolvePackageUrl(const std::string& url, const std::string& what) {
  static const std::string kScheme = "package://";
  if (url.compare(0, kScheme.size(), kScheme) != 0) return url;
  const size_t slash = url.find('/', kScheme.size());
  const std::string package = url.substr(kScheme.size(), slash - kScheme.size());
  const std::string root = package.empty() ? std::string() : ros::package::getPath(package);
  if (root.empty()) throw ConfigError(what + " = '" + url + "': no ROS package '" + package + "' found");
  return slash == std::string::npos ? root : root + url.substr(slash);
}

void resolvePackageUrls(edenet::LocalizerConfig* config) {
  config->weights = resolvePackageUrl(config->weights, "parameter weights");
  config->map = resolvePackageUrl(config->map, "parameter map");
}

}  // namespace edenet::node
