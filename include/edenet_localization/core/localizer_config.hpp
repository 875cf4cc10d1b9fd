// Everything config/localizer.yaml holds, as one validated struct. The localizer node
// reads it from its private namespace; offline tools (window export, map builder,
// evaluation) read the same file, so every path uses the same preprocessing and window.
#pragma once

#include "edenet_localization/core/params.hpp"

namespace edenet {

struct LocalizerConfig {
  PreprocessConfig preprocess;
  WindowConfig window;
  double expected_rate_hz = 126.0;        ///< input rate diagnostics compare against
  double rate_tolerance = 0.5;            ///< accepted fraction below/above expected_rate_hz
  double input_timeout_s = 1.0;           ///< no sweep for this long is an error
  double diagnostics_period_s = 1.0;
  double odom_max_extrapolation_s = 0.1;  ///< distance mode: lookups past the newest odometry
};

/// Reads and validates every key; the caller then calls params.rejectUnknownKeys().
LocalizerConfig readLocalizerConfig(ParamReader& params);

}  // namespace edenet
