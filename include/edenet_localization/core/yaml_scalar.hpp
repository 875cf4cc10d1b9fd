// What a yaml scalar means to the ROS parameter server: rosparam and roslaunch load yaml
// with PyYAML's SafeLoader, which types plain scalars by YAML 1.1 (`yes`/`on`/`True` are
// booleans, `017` is octal, `1_000` an integer, `1.0e-3` a float but `1e-3` a string).
// FlatYaml types every value with these rules, so a file means the same to the offline
// tools as to the nodes; yaml-cpp (YAML 1.2) only parses the file's structure.
#pragma once

#include <string>

namespace edenet {

struct YamlScalar {
  enum class Type { kNull, kBool, kInt, kFloat, kString, kOther };
  Type type = Type::kString;
  bool boolean = false;    ///< kBool
  long long integer = 0;   ///< kInt
  double real = 0.0;       ///< kFloat
  std::string text;        ///< the scalar as written (kString: the string)
  std::string other;       ///< kOther: what it is instead ("a timestamp", "tagged !degrees")
};

/// Types `text` as PyYAML's SafeLoader does. `tag` as yaml-cpp reports it: "?" for a plain
/// scalar (implicit typing), "!" for a quoted or block one (a string), else the explicit tag.
YamlScalar resolveYamlScalar(const std::string& text, const std::string& tag);

}  // namespace edenet
