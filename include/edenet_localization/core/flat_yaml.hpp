// The shipped configuration files (config/*.yaml) are flat `key: value` maps with
// comments. Offline tools (map builder, window export, evaluation) read them with
// yaml-cpp, the nodes through the ROS parameter server (rosparam: PyYAML): both feed the
// same ParamReader, so one list of keys and one set of errors serve every path. Values
// are typed as rosparam types them (YAML 1.1, core/yaml_scalar.hpp), so a file means the
// same on both paths: `gps_prior: yes` is true to both, `1e-3` a string to both.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "edenet_localization/core/params.hpp"
#include "edenet_localization/core/yaml_scalar.hpp"

namespace edenet {

class FlatYaml : public ParamSource {
 public:
  /// Parses `path`; throws ConfigError naming the file and line of malformed yaml and of
  /// anything no parameter can hold: a top level that is not a map, nesting, lists,
  /// duplicate keys, a key without a value, more than one document.
  static FlatYaml load(const std::string& path);
  /// Parses text; `where` names it in messages.
  static FlatYaml parse(const std::string& text, const std::string& where);

  /// Overrides or adds `key` with `value`, typed as `rosparam set` types it (one yaml
  /// scalar; an empty value is the empty string), e.g. from a command-line `--set key=value`.
  void set(const std::string& key, const std::string& value);
  /// Every key of `other` replaces or adds the same key here (a sensor's overlay file on
  /// the shipped defaults); where() then names both files.
  void overlay(const FlatYaml& other);

  bool has(const std::string& key) const override { return values_.count(key) > 0; }
  bool getBool(const std::string& key, bool* value) const override;
  bool getInt(const std::string& key, int* value) const override;
  bool getDouble(const std::string& key, double* value) const override;
  bool getString(const std::string& key, std::string* value) const override;
  std::vector<std::string> keys() const override;
  std::string where() const override { return where_; }

 private:
  std::string where_;
  std::map<std::string, YamlScalar> values_;
};

}  // namespace edenet
