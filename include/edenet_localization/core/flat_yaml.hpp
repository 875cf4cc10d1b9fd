// The shipped configuration files (config/*.yaml) are flat `key: value` maps with
// comments. Offline tools (map builder, window export, evaluation) read them with this
// small parser, the nodes through the ROS parameter server: both feed the same
// ParamReader, so one list of keys and one set of errors serve every path.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "edenet_localization/core/params.hpp"

namespace edenet {

class FlatYaml : public ParamSource {
 public:
  /// Parses `path`; throws ConfigError naming the file and line of anything that is not
  /// a flat `key: scalar` line (nesting, lists, duplicate keys, unterminated quotes).
  static FlatYaml load(const std::string& path);
  /// Parses text; `where` names it in messages.
  static FlatYaml parse(const std::string& text, const std::string& where);

  /// Overrides or adds `key` with `value` (typed as a yaml scalar would be), e.g. from a
  /// command-line `--set key=value`.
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
  struct Scalar {
    std::string text;
    bool quoted = false;
  };
  std::string where_;
  std::map<std::string, Scalar> values_;
};

}  // namespace edenet
