// Small helpers shared by the core tests: hand-made sweeps with known contents.
#pragma once

#include <functional>

#include "edenet_localization/core/sweep.hpp"

namespace edenet::testing {

/// A C x D sweep with data[c][d] = value(c, d).
inline Sweep makeSweep(int channels, int samples, double dt_ns, double stamp,
                       const std::function<float(int, int)>& value) {
  Sweep s;
  s.stamp = stamp;
  s.channels = channels;
  s.samples = samples;
  s.sample_interval_ns = dt_ns;
  s.channel_spacing_m = channels > 1 ? 0.075 : 0.0;
  s.data.resize(static_cast<size_t>(channels) * samples);
  for (int c = 0; c < channels; ++c)
    for (int d = 0; d < samples; ++d) s.data[static_cast<size_t>(c) * samples + d] = value(c, d);
  return s;
}

inline Sweep constantSweep(int channels, int samples, float v, double stamp = 0.0) {
  return makeSweep(channels, samples, 0.1, stamp, [v](int, int) { return v; });
}

}  // namespace edenet::testing
