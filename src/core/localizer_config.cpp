#include "edenet_localization/core/localizer_config.hpp"

namespace edenet {

LocalizerConfig readLocalizerConfig(ParamReader& p) {
  LocalizerConfig c;
  c.preprocess = readPreprocessConfig(p);
  c.window = readWindowConfig(p);
  c.expected_rate_hz = p.get("expected_rate_hz", c.expected_rate_hz);
  c.rate_tolerance = p.get("rate_tolerance", c.rate_tolerance);
  c.input_timeout_s = p.get("input_timeout_s", c.input_timeout_s);
  c.diagnostics_period_s = p.get("diagnostics_period_s", c.diagnostics_period_s);
  c.odom_max_extrapolation_s = p.get("odom_max_extrapolation_s", c.odom_max_extrapolation_s);
  p.requireRange("expected_rate_hz", c.expected_rate_hz, 0.1, 10000.0);
  p.requireRange("rate_tolerance", c.rate_tolerance, 0.0, 1.0);
  p.requireRange("input_timeout_s", c.input_timeout_s, 0.01, 3600.0);
  p.requireRange("diagnostics_period_s", c.diagnostics_period_s, 0.01, 60.0);
  p.requireRange("odom_max_extrapolation_s", c.odom_max_extrapolation_s, 0.0, 5.0);
  return c;
}

}  // namespace edenet
