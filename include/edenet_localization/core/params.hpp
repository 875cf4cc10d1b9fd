// Parameters from any source (the ROS parameter server, a yaml file for offline tools),
// read once into validated structs by ONE list of keys per struct, with the same errors
// everywhere: a bad value names the key, the value and what is allowed; a key that no
// one read is an error (a typo never passes silently).
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "edenet_localization/core/preprocess.hpp"
#include "edenet_localization/core/scan_pipeline.hpp"

namespace edenet {

/// A configuration error: names the parameter, the value and what is allowed.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where values come from. get*() return false when the key holds another type.
class ParamSource {
 public:
  virtual ~ParamSource() = default;
  virtual bool has(const std::string& key) const = 0;
  virtual bool getBool(const std::string& key, bool* value) const = 0;
  virtual bool getInt(const std::string& key, int* value) const = 0;
  virtual bool getDouble(const std::string& key, double* value) const = 0;  ///< ints accepted
  virtual bool getString(const std::string& key, std::string* value) const = 0;
  /// Every top-level key present.
  virtual std::vector<std::string> keys() const = 0;
  /// Where the keys live, for messages ("/localizer", "config/localizer.yaml").
  virtual std::string where() const = 0;
};

/// Reads typed values with defaults, remembering which keys were read.
class ParamReader {
 public:
  explicit ParamReader(const ParamSource& source) : source_(source) {}

  bool get(const std::string& key, bool fallback);
  int get(const std::string& key, int fallback);
  double get(const std::string& key, double fallback);
  std::string get(const std::string& key, const std::string& fallback);
  std::string get(const std::string& key, const char* fallback) { return get(key, std::string(fallback)); }
  /// A list of numbers in one string ("0 -1 0.5"); a single number may come unquoted (a
  /// YAML number, or `--set key=-1`) and is returned as its text.
  std::string getNumberList(const std::string& key, const std::string& fallback);

  /// Throws unless lo <= value <= hi, naming the key.
  void requireRange(const std::string& key, double value, double lo, double hi) const;
  /// Marks keys as read without reading them (keys another component owns).
  void accept(const std::string& key) { read_.insert(key); }
  /// Throws ConfigError listing every key present that was not read.
  void rejectUnknownKeys() const;
  /// "<where>/<key>" for messages.
  std::string name(const std::string& key) const { return source_.where() + "/" + key; }

  /// The default each key was read with (the struct initialisers): a test holds them
  /// equal to the shipped config/localizer.yaml, so the two cannot drift apart.
  struct Default {
    bool is_text = false;
    double number = 0.0;  ///< numbers and booleans (0/1)
    std::string text;
  };
  const std::map<std::string, Default>& defaults() const { return defaults_; }

 private:
  const ParamSource& source_;
  std::set<std::string> read_;
  std::map<std::string, Default> defaults_;
};

/// The scan core's parameters (keys as in config/localizer.yaml), validated.
PreprocessConfig readPreprocessConfig(ParamReader& params);
WindowConfig readWindowConfig(ParamReader& params);

}  // namespace edenet
