#include "edenet_localization/core/trace_layout.hpp"

#include <cmath>
#include <sstream>

namespace edenet {

const char* traceFaultName(TraceFault fault) {
  switch (fault) {
    case TraceFault::kNone: return "none";
    case TraceFault::kEmpty: return "empty";
    case TraceFault::kBadLayout: return "bad_layout";
    case TraceFault::kChannelMismatch: return "channel_mismatch";
    case TraceFault::kSizeMismatch: return "size_mismatch";
    case TraceFault::kTooFewSamples: return "too_few_samples";
    case TraceFault::kNonFinite: return "non_finite";
    case TraceFault::kMalformed: return "malformed";
    case TraceFault::kCount: break;
  }
  return "unknown";
}

namespace {

// Where channel c's samples start and how far apart channels are, once the layout is
// known to fit the values.
struct Placement {
  size_t first = 0;
  size_t row_stride = 0;
  int channels = 0;
  int samples = 0;
};

constexpr uint32_t kMaxSamplesPerChannel = kMaxTraceSamples;

template <typename... Parts>
TraceResult fail(TraceFault fault, const Parts&... parts) {
  std::ostringstream msg;
  (msg << ... << parts);
  return {fault, msg.str()};
}

TraceResult placeTwoDims(size_t count, const TraceLayout& layout, const TraceConfig& config, Placement* p) {
  const TraceDim& ch = layout.dims[0];
  const TraceDim& s = layout.dims[1];
  if (ch.size == 0 || s.size == 0) {
    return fail(TraceFault::kEmpty, "layout is ", ch.size, " channels x ", s.size, " samples");
  }
  if (ch.size != static_cast<uint32_t>(config.channels)) {
    // The spacing (and the localizer's model) were configured for that many channels.
    return fail(TraceFault::kChannelMismatch, "layout dim[0] has ", ch.size, " channels, parameter channels = ",
                config.channels);
  }
  if (s.size > kMaxSamplesPerChannel) {
    return fail(TraceFault::kBadLayout, "layout dim[1].size = ", s.size, " samples: more than ", kMaxSamplesPerChannel);
  }
  // A stride of 0 is "not filled in" (many publishers leave it so): rows are dense then.
  const size_t row = s.stride == 0 ? s.size : s.stride;
  if (row < s.size) {
    return fail(TraceFault::kBadLayout, "layout dim[1].stride = ", s.stride, " is smaller than its size ", s.size,
                ": channels would overlap");
  }
  const size_t last = layout.data_offset + row * (ch.size - 1) + s.size;  // one past the last value read
  if (count < last || count > layout.data_offset + row * ch.size) {
    return fail(TraceFault::kSizeMismatch, "data has ", count, " values; the layout (offset ", layout.data_offset,
                ", ", ch.size, " channels x ", s.size, " samples, row stride ", row, ") needs ", last, " to ",
                layout.data_offset + row * ch.size);
  }
  *p = {layout.data_offset, row, static_cast<int>(ch.size), static_cast<int>(s.size)};
  return {};
}

TraceResult placeFlat(size_t count, const TraceLayout& layout, const TraceConfig& config, Placement* p) {
  if (count < layout.data_offset) {
    return fail(TraceFault::kSizeMismatch, "data has ", count, " values but data_offset = ", layout.data_offset);
  }
  size_t n = count - layout.data_offset;
  if (layout.dims.size() == 1 && layout.dims[0].size != 0) {
    if (layout.dims[0].size > n) {
      return fail(TraceFault::kSizeMismatch, "layout dim[0].size = ", layout.dims[0].size, " but data has ", n,
                  " values after data_offset ", layout.data_offset);
    }
    n = layout.dims[0].size;
  }
  if (n == 0) return fail(TraceFault::kEmpty, "no samples");
  const size_t channels = static_cast<size_t>(config.channels);
  if (n % channels != 0) {
    return fail(TraceFault::kSizeMismatch, n, " values do not divide into channels = ", channels);
  }
  if (n / channels > kMaxSamplesPerChannel) {
    return fail(TraceFault::kSizeMismatch, n / channels, " samples per channel: more than ", kMaxSamplesPerChannel);
  }
  *p = {layout.data_offset, n / channels, config.channels, static_cast<int>(n / channels)};
  return {};
}

template <typename T>
TraceResult convert(const T* values, size_t count, const TraceLayout& layout, const TraceConfig& config,
                    double stamp, Sweep* out) {
  if (layout.dims.size() > 2) {
    return fail(TraceFault::kBadLayout, "layout has ", layout.dims.size(), " dims; expected (channels, samples)");
  }
  Placement p;
  TraceResult placed = layout.dims.size() == 2 ? placeTwoDims(count, layout, config, &p)
                                               : placeFlat(count, layout, config, &p);
  if (!placed.ok()) return placed;
  if (p.samples < 2) return fail(TraceFault::kTooFewSamples, p.samples, " samples per channel, need at least 2");
  if (config.samples != 0 && p.samples != config.samples) {
    return fail(TraceFault::kSizeMismatch, p.samples, " samples per channel, parameter samples = ", config.samples);
  }
  out->stamp = stamp;
  out->channels = p.channels;
  out->samples = p.samples;
  out->sample_interval_ns = config.sample_interval_ns;
  out->channel_spacing_m = config.channel_spacing_m;
  out->data.resize(static_cast<size_t>(p.channels) * p.samples);
  float* dst = out->data.data();
  for (int c = 0; c < p.channels; ++c) {
    const T* row = values + p.first + p.row_stride * c;
    for (int d = 0; d < p.samples; ++d) {
      const float v = static_cast<float>(static_cast<double>(row[d]) * config.scale);
      if (!std::isfinite(v)) {
        if (!std::isfinite(static_cast<double>(row[d]))) {
          return fail(TraceFault::kNonFinite, "channel ", c, ", sample ", d, " is ", row[d]);
        }
        return fail(TraceFault::kNonFinite, "channel ", c, ", sample ", d, " = ", row[d], " x scale ", config.scale,
                    " is not a finite float");
      }
      *dst++ = v;
    }
  }
  return {};
}

}  // namespace

TraceResult traceToSweep(const float* values, size_t count, const TraceLayout& layout, const TraceConfig& config,
                         double stamp, Sweep* out) {
  return convert(values, count, layout, config, stamp, out);
}

TraceResult traceToSweep(const int16_t* values, size_t count, const TraceLayout& layout, const TraceConfig& config,
                         double stamp, Sweep* out) {
  return convert(values, count, layout, config, stamp, out);
}

}  // namespace edenet
