// A GPR driver's trace message (an array of samples, maybe with a std_msgs
// MultiArrayLayout) as a Sweep, or the reason it cannot be one. ROS-free: the adapter
// nodelet hands over the message's values and layout.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "edenet_localization/core/sweep.hpp"
#include "edenet_localization/core/trace_config.hpp"

namespace edenet {

/// One dimension of a std_msgs/MultiArrayLayout (its label is not needed).
struct TraceDim {
  uint32_t size = 0;
  uint32_t stride = 0;
};

/// std_msgs/MultiArrayLayout: 2 dims are (channels, samples), element (c, d) at
/// data_offset + dims[1].stride * c + d; 0 or 1 dims: the configured channel count, each
/// channel's samples one after the other from data_offset.
struct TraceLayout {
  std::vector<TraceDim> dims;
  uint32_t data_offset = 0;
};

/// Why a message was dropped. Stable values: counted on diagnostics by name.
enum class TraceFault : uint8_t {
  kNone = 0,
  kEmpty,            ///< no samples
  kBadLayout,        ///< more than 2 dims, a row stride smaller than the row, absurd sizes
  kChannelMismatch,  ///< the layout's channel count is not the configured one
  kSizeMismatch,     ///< the values do not fill the layout / divide into the channels / are not `samples`
  kTooFewSamples,    ///< fewer than 2 samples per channel
  kNonFinite,        ///< NaN or Inf (after scaling)
  kMalformed,        ///< the message's bytes do not decode (lengths past the end)
  kCount
};

/// Short machine-friendly name ("size_mismatch", ...).
const char* traceFaultName(TraceFault fault);

using TraceResult = FaultCheck<TraceFault>;

/// Fills `out` (stamp, shape, config's sample interval and spacing, values x config.scale;
/// reusing its buffer) from `count` values laid out as `layout`. On a fault `out` is
/// unspecified. Never throws.
TraceResult traceToSweep(const float* values, size_t count, const TraceLayout& layout, const TraceConfig& config,
                         double stamp, Sweep* out);
/// The same for integer samples (Int16MultiArray): converted to float, then scaled.
TraceResult traceToSweep(const int16_t* values, size_t count, const TraceLayout& layout, const TraceConfig& config,
                         double stamp, Sweep* out);

}  // namespace edenet
