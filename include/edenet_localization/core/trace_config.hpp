// The trace adapter's parameters: what a driver's trace message does not say about itself
// (sample interval, array geometry, units), read once and validated.
#pragma once

#include <string>

#include "edenet_localization/core/params.hpp"

namespace edenet {

/// Most channels one array message may carry: far above any GPR array (tens of channels),
/// low enough that a corrupted layout cannot ask for a huge sweep.
constexpr int kMaxTraceChannels = 1024;
/// Most samples per channel: far above any radar's trace length (a few thousand samples),
/// and every count stays an int.
constexpr int kMaxTraceSamples = 1 << 24;

struct TraceConfig {
  int channels = 1;                 ///< channels of a message without a 2-D layout
  int samples = 0;                  ///< samples per channel every message must have; 0: any
  double sample_interval_ns = 0.0;  ///< required: no default could be right for every driver
  double channel_spacing_m = 0.0;   ///< lateral spacing; > 0 when channels > 1
  double scale = 1.0;               ///< multiplies every sample (e.g. int16 counts -> mV)
  std::string frame_id = "gpr_array";
};

/// Reads and validates channels, samples, sample_interval_ns (required), channel_spacing_m,
/// scale and frame_id; throws ConfigError naming the parameter.
TraceConfig readTraceConfig(ParamReader& params);

}  // namespace edenet
