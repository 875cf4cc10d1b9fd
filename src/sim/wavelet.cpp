#include "edenet_localization/sim/wavelet.hpp"

#include <cmath>

namespace edenet::sim {

WaveletTable::WaveletTable(double freq_mhz, double sample_interval_ns, int oversample)
    : freq_ghz_(freq_mhz / 1000.0), dt_(sample_interval_ns), half_ns_(1.0 / (freq_mhz / 1000.0)), over_(oversample) {
  centre_ = static_cast<int>(std::ceil(half_ns_ / dt_ * over_));
  table_.resize(2 * centre_ + 1);
  for (int i = 0; i <= 2 * centre_; ++i) table_[i] = static_cast<float>(exact((i - centre_) * dt_ / over_));
}

double WaveletTable::exact(double t_ns) const {
  const double x = 3.141592653589793 * freq_ghz_ * t_ns, x2 = x * x;
  return (1.0 - 2.0 * x2) * std::exp(-x2);
}

void WaveletTable::add(float* trace, int samples, double t_ns, double amp) const {
  const double pos = t_ns / dt_;  // event time in samples
  int k0 = static_cast<int>(std::ceil(pos - half_ns_ / dt_)), k1 = static_cast<int>(std::floor(pos + half_ns_ / dt_));
  if (k0 < 0) k0 = 0;
  if (k1 > samples - 1) k1 = samples - 1;
  if (k0 > k1) return;
  // Table index of sample k: (k - pos) * over + centre, rounded once; then +over per k.
  const double first = (k0 - pos) * over_ + centre_;
  int idx = static_cast<int>(std::lround(first));
  const float a = static_cast<float>(amp);
  const int n = static_cast<int>(table_.size());
  for (int k = k0; k <= k1; ++k, idx += over_)
    if (idx >= 0 && idx < n) trace[k] += a * table_[idx];
}

}  // namespace edenet::sim
