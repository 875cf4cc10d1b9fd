#include "edenet_localization/ros/param_reader.hpp"

#include <sstream>
#include <vector>

namespace edenet_ros {

template <typename T>
T ParamReader::read(const std::string& key, const T& fallback, const char* type_name) {
  read_.insert(key);
  if (!nh_.hasParam(key)) return fallback;
  T value;
  if (!nh_.getParam(key, value)) {
    throw ConfigError("parameter " + ns() + "/" + key + " must be " + type_name);
  }
  return value;
}

bool ParamReader::get(const std::string& key, bool fallback) {
  return read(key, fallback, "a boolean");
}
int ParamReader::get(const std::string& key, int fallback) {
  return read(key, fallback, "an integer");
}
double ParamReader::get(const std::string& key, double fallback) {
  // getParam(double) accepts integers too, so `gain_max: 100` works.
  return read(key, fallback, "a number");
}
std::string ParamReader::get(const std::string& key, const std::string& fallback) {
  return read(key, fallback, "a string");
}

void ParamReader::rejectUnknownKeys() const {
  std::vector<std::string> names;
  ros::NodeHandle(nh_).getParamNames(names);
  const std::string prefix = ns() == "/" ? "/" : ns() + "/";
  std::set<std::string> unknown;
  for (const std::string& name : names) {
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string key = name.substr(prefix.size(), name.find('/', prefix.size()) - prefix.size());
    if (!read_.count(key)) unknown.insert(key);
  }
  if (unknown.empty()) return;
  std::ostringstream msg;
  msg << "unknown parameter(s) in " << ns() << ":";
  for (const std::string& key : unknown) msg << " " << key;
  msg << " (misspelt? the accepted keys are documented in config/localizer.yaml)";
  throw ConfigError(msg.str());
}

edenet::PreprocessConfig readPreprocessConfig(ParamReader& p) {
  edenet::PreprocessConfig c;  // its member initialisers are the one source of defaults
  c.remove_dc = p.get("remove_dc", c.remove_dc);
  c.dewow_window_ns = p.get("dewow_window_ns", c.dewow_window_ns);
  const std::string mode = p.get("time_zero_mode", std::string(edenet::timeZeroModeName(c.time_zero_mode)));
  if (!edenet::parseTimeZeroMode(mode, &c.time_zero_mode)) {
    throw ConfigError("parameter " + p.ns() + "/time_zero_mode = '" + mode +
                      "': must be fixed, first_break or first_break_common");
  }
  c.time_zero_ns = p.get("time_zero_ns", c.time_zero_ns);
  c.first_break_threshold = p.get("first_break_threshold", c.first_break_threshold);
  c.first_break_offset_ns = p.get("first_break_offset_ns", c.first_break_offset_ns);
  c.crop_start_ns = p.get("crop_start_ns", c.crop_start_ns);
  c.crop_end_ns = p.get("crop_end_ns", c.crop_end_ns);
  c.depth_bins = p.get("depth_bins", c.depth_bins);
  c.gain_linear_per_ns = p.get("gain_linear_per_ns", c.gain_linear_per_ns);
  c.gain_exp_db_per_ns = p.get("gain_exp_db_per_ns", c.gain_exp_db_per_ns);
  c.gain_max = p.get("gain_max", c.gain_max);
  const std::string norm = p.get("normalization", std::string(edenet::normalizationName(c.normalization)));
  if (!edenet::parseNormalization(norm, &c.normalization)) {
    throw ConfigError("parameter " + p.ns() + "/normalization = '" + norm + "': must be none or zscore");
  }
  const std::string error = c.validate();
  if (!error.empty()) throw ConfigError("parameter " + p.ns() + "/" + error);
  return c;
}

edenet::WindowConfig readWindowConfig(ParamReader& p) {
  edenet::WindowConfig c;
  c.length = p.get("window_length", c.length);
  c.spacing_m = p.get("window_spacing_m", c.spacing_m);
  c.sweep_stride = p.get("window_sweep_stride", c.sweep_stride);
  c.max_gap_s = p.get("window_max_gap_s", c.max_gap_s);
  c.max_distance_jump_m = p.get("window_max_distance_jump_m", c.max_distance_jump_m);
  const std::string error = c.validate();
  if (!error.empty()) throw ConfigError("parameter " + p.ns() + "/" + error);
  return c;
}

}  // namespace edenet_ros
