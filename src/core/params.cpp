#include "edenet_localization/core/params.hpp"

#include <cstdlib>
#include <sstream>

namespace edenet {

namespace {
[[noreturn]] void wrongType(const ParamReader& p, const std::string& key, const char* type) {
  throw ConfigError("parameter " + p.name(key) + " must be " + type);
}

// A number that YAML 1.1 (rosparam's PyYAML) reads as a string: `1e-3` needs a dot and a
// signed exponent (`1.0e-3`). Named in the error, since it looks like a number to people.
[[noreturn]] void wrongNumber(const ParamSource& source, const ParamReader& p, const std::string& key, const char* type) {
  std::string text;
  if (source.getString(key, &text) && !text.empty()) {
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    if (*end == '\0') {
      throw ConfigError("parameter " + p.name(key) + " must be " + type + ": '" + text +
                        "' is a string to YAML 1.1 (rosparam), not a number: quoted, or a float without a dot and a "
                        "signed exponent (write 1.0e-3, not 1e-3)");
    }
  }
  wrongType(p, key, type);
}
}  // namespace

bool ParamReader::get(const std::string& key, bool fallback) {
  read_.insert(key);
  defaults_[key] = {false, fallback ? 1.0 : 0.0, {}};
  if (!source_.has(key)) return fallback;
  if (!source_.getBool(key, &fallback)) wrongType(*this, key, "a boolean");
  return fallback;
}

int ParamReader::get(const std::string& key, int fallback) {
  read_.insert(key);
  defaults_[key] = {false, static_cast<double>(fallback), {}};
  if (!source_.has(key)) return fallback;
  if (!source_.getInt(key, &fallback)) wrongNumber(source_, *this, key, "an integer");
  return fallback;
}

double ParamReader::get(const std::string& key, double fallback) {
  read_.insert(key);
  defaults_[key] = {false, fallback, {}};
  if (!source_.has(key)) return fallback;
  if (!source_.getDouble(key, &fallback)) wrongNumber(source_, *this, key, "a number");
  return fallback;
}

std::string ParamReader::get(const std::string& key, const std::string& fallback) {
  read_.insert(key);
  defaults_[key] = {true, 0.0, fallback};
  std::string value = fallback;
  if (!source_.has(key)) return value;
  if (!source_.getString(key, &value)) wrongType(*this, key, "a string");
  return value;
}

std::string ParamReader::getNumberList(const std::string& key, const std::string& fallback) {
  read_.insert(key);
  defaults_[key] = {true, 0.0, fallback};
  std::string value = fallback;
  if (!source_.has(key) || source_.getString(key, &value)) return value;
  double number = 0.0;
  if (!source_.getDouble(key, &number)) wrongType(*this, key, "a string of numbers (one number may be unquoted)");
  std::ostringstream s;
  s.precision(17);
  s << number;
  return s.str();
}

void ParamReader::requireRange(const std::string& key, double value, double lo, double hi) const {
  if (value >= lo && value <= hi) return;
  std::ostringstream s;
  s << "parameter " << name(key) << " = " << value << ": must be in [" << lo << ", " << hi << "]";
  throw ConfigError(s.str());
}

void ParamReader::rejectUnknownKeys() const {
  std::ostringstream msg;
  int unknown = 0;
  for (const std::string& key : source_.keys()) {
    if (read_.count(key)) continue;
    msg << (unknown++ ? " " : "") << key;
  }
  if (unknown == 0) return;
  throw ConfigError("unknown parameter(s) in " + source_.where() + ": " + msg.str() +
                    " (misspelt? the accepted keys are documented in config/localizer.yaml)");
}

PreprocessConfig readPreprocessConfig(ParamReader& p) {
  PreprocessConfig c;  // its member initialisers are the one source of defaults
  c.remove_dc = p.get("remove_dc", c.remove_dc);
  c.dewow_window_ns = p.get("dewow_window_ns", c.dewow_window_ns);
  const std::string mode = p.get("time_zero_mode", timeZeroModeName(c.time_zero_mode));
  if (!parseTimeZeroMode(mode, &c.time_zero_mode)) {
    throw ConfigError("parameter " + p.name("time_zero_mode") + " = '" + mode +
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
  c.agc_window_ns = p.get("agc_window_ns", c.agc_window_ns);
  c.agc_max_gain = p.get("agc_max_gain", c.agc_max_gain);
  c.background_window = p.get("background_window", c.background_window);
  const std::string norm = p.get("normalization", normalizationName(c.normalization));
  if (!parseNormalization(norm, &c.normalization)) {
    throw ConfigError("parameter " + p.name("normalization") + " = '" + norm + "': must be none or zscore");
  }
  const std::string error = c.validate();
  if (!error.empty()) throw ConfigError("parameter " + p.name(error));
  return c;
}

WindowConfig readWindowConfig(ParamReader& p) {
  WindowConfig c;
  c.length = p.get("window_length", c.length);
  c.spacing_m = p.get("window_spacing_m", c.spacing_m);
  c.sweep_stride = p.get("window_sweep_stride", c.sweep_stride);
  c.max_gap_s = p.get("window_max_gap_s", c.max_gap_s);
  c.max_distance_jump_m = p.get("window_max_distance_jump_m", c.max_distance_jump_m);
  const std::string error = c.validate();
  if (!error.empty()) throw ConfigError("parameter " + p.name(error));
  return c;
}

}  // namespace edenet
