#include "edenet_localization/sim/receiver.hpp"

#include <algorithm>
#include <cmath>

namespace edenet::sim {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr uint64_t kUnitSeed = 0x5EED0F7417ull;  // "this radar unit": same in every run
}  // namespace

NoiseRates NoiseRates::none() {
  NoiseRates r;
  r.thermal = false;
  r.interference_bursts_per_s = 0;
  r.ringing_band_level = 0;
  r.ringing_episodes_per_s = 0;
  r.drop_probability = 0;
  r.drop_bursts_per_s = 0;
  r.spike_probability = 0;
  return r;
}

Receiver::Receiver(const SensorConfig& sensor, const NoiseRates& rates, uint64_t run_seed)
    : s_(sensor),
      r_(rates),
      noise_rng_(run_seed, 600),
      event_rng_(run_seed, 601),
      drop_rng_(run_seed, 602),
      ring_rng_(run_seed, 603) {
  const int C = s_.channels, D = s_.samples;
  const double dt = s_.sample_interval_ns;
  // The unit's fixed per-channel properties, and this run's time-zero drift (cable
  // temperature) shared by all channels.
  Rng unit(kUnitSeed, static_cast<uint64_t>(C) * 1000 + D);
  Rng run(run_seed, 604);
  const double drift = 0.05 * run.normal();
  for (int c = 0; c < C; ++c) {
    delay_.push_back(s_.channel_delay_sigma_ns * unit.normal() + drift);
    chan_gain_.push_back(static_cast<float>(1.0 + s_.channel_gain_sigma * unit.normal()));
  }
  // TVG: exponential in time from the ground-surface echo on, capped.
  const double t_surface = s_.direct_time_ns + 2 * s_.antenna_height_m / 0.299792458;
  for (int k = 0; k < D; ++k) {
    const double db = std::min(s_.tvg_max_db, s_.tvg_db_per_ns * std::max(0.0, k * dt - t_surface));
    gain_.push_back(static_cast<float>(std::pow(10.0, db / 20.0)));
  }
  // Ringing bands: three fixed-time sinusoidal bands (system/cable resonances) per channel.
  bands_.assign(static_cast<size_t>(C) * D, 0.0f);
  for (int b = 0; b < 3; ++b) {
    const double tb = unit.uniform(0.3, 0.9) * D * dt, width = unit.uniform(1.0, 4.0);
    const double f = s_.centre_freq_mhz / 1000.0 * unit.uniform(0.6, 1.2);
    for (int c = 0; c < C; ++c) {
      const double ph = unit.uniform(0, kTwoPi);
      for (int k = 0; k < D; ++k) {
        const double x = (k * dt - tb) / width;
        bands_[static_cast<size_t>(c) * D + k] += static_cast<float>(std::exp(-0.5 * x * x) * std::sin(kTwoPi * f * k * dt + ph));
      }
    }
  }
  if (s_.adc_bits == 8) {
    lo_ = 0;
    hi_ = 255;
    offset_ = 128;
  } else {
    lo_ = -32768;
    hi_ = 32767;
    offset_ = 0;
  }
  next_burst_ = r_.interference_bursts_per_s > 0 ? event_rng_.exponential(r_.interference_bursts_per_s) : 1e300;
  next_ring_ = r_.ringing_episodes_per_s > 0 ? ring_rng_.exponential(r_.ringing_episodes_per_s) : 1e300;
  next_drop_burst_ = r_.drop_bursts_per_s > 0 ? drop_rng_.exponential(r_.drop_bursts_per_s) : 1e300;
  burst_sin_.resize(D);
  burst_cos_.resize(D);
}

void Receiver::scheduleInterference(double t) {
  while (t >= next_burst_) {  // start the burst due now (a missed one is skipped)
    burst_start_ = next_burst_;
    burst_end_ = burst_start_ + event_rng_.uniform(0.05, 0.3);
    burst_amp_ = s_.interference_amplitude * event_rng_.uniform(0.5, 2.0);
    const double w = kTwoPi * event_rng_.uniform(0.1, 0.9);  // rad/ns (100-900 MHz)
    for (int k = 0; k < s_.samples; ++k) {
      burst_sin_[k] = static_cast<float>(std::sin(w * k * s_.sample_interval_ns));
      burst_cos_[k] = static_cast<float>(std::cos(w * k * s_.sample_interval_ns));
    }
    next_burst_ = burst_start_ + event_rng_.exponential(r_.interference_bursts_per_s);
  }
}

bool Receiver::dropped(double t) {
  if (drop_left_ > 0) return --drop_left_, true;
  if (t >= next_drop_burst_) {
    drop_left_ = 5 + drop_rng_.below(36) - 1;
    next_drop_burst_ = t + drop_rng_.exponential(r_.drop_bursts_per_s);
    return true;
  }
  return r_.drop_probability > 0 && drop_rng_.chance(r_.drop_probability);
}

void Receiver::process(double t, float* traces) {
  const int C = s_.channels, D = s_.samples;
  scheduleInterference(t);
  const bool burst = t >= burst_start_ && t < burst_end_;
  while (t >= next_ring_) {
    ring_end_ = next_ring_ + ring_rng_.uniform(3.0, 15.0);
    next_ring_ += ring_rng_.exponential(r_.ringing_episodes_per_s);
  }
  const float band = static_cast<float>(r_.ringing_band_level * s_.thermal_sigma * (t < ring_end_ ? 5.0 : 1.0));
  const float sigma = r_.thermal ? static_cast<float>(s_.thermal_sigma) : 0.0f;
  for (int c = 0; c < C; ++c) {
    float* x = traces + static_cast<size_t>(c) * D;
    const float* bands = bands_.data() + static_cast<size_t>(c) * D;
    float bs = 0, bc = 0;
    if (burst) {  // a fresh phase every sweep: the source is not synchronised to the radar
      const double ph = event_rng_.uniform(0, kTwoPi);
      bs = static_cast<float>(burst_amp_ * std::cos(ph));
      bc = static_cast<float>(burst_amp_ * std::sin(ph));
    }
    const float cg = chan_gain_[c];
    for (int k = 0; k < D; ++k) {
      float v = x[k];
      if (sigma > 0) v += sigma * noise_rng_.fastNormal();
      if (burst) v += bs * burst_sin_[k] + bc * burst_cos_[k];
      v = v * gain_[k] * cg + band * bands[k];
      v = std::nearbyint(v) + offset_;
      x[k] = std::min(hi_, std::max(lo_, v));
    }
  }
  if (r_.spike_probability > 0 && event_rng_.chance(r_.spike_probability)) {
    const int c = event_rng_.below(C), n = 1 + event_rng_.below(3), k0 = event_rng_.below(D - 3);
    const float v = event_rng_.chance(0.5) ? hi_ : lo_;
    for (int i = 0; i < n; ++i) traces[static_cast<size_t>(c) * D + k0 + i] = v;
  }
}

}  // namespace edenet::sim
