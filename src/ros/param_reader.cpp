#include "edenet_localization/ros/param_reader.hpp"

#include <set>

namespace edenet_ros {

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

}  // namespace edenet_ros
