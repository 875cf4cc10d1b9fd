// The receiver chain after the antenna: thermal noise and radio interference enter at
// the input, the hardware time-varying gain (TVG) amplifies signal and noise alike,
// system ringing bands and spikes are added after it, and the digitiser rounds and
// clips. Event rates are documented in docs/simulator.md (NoiseRates holds them).
#pragma once

#include <cstdint>
#include <vector>

#include "edenet_localization/sim/rng.hpp"
#include "edenet_localization/sim/sensor.hpp"

namespace edenet::sim {

struct NoiseRates {
  bool thermal = true;
  double interference_bursts_per_s = 0.05;  ///< Poisson; each 0.05-0.3 s, 100-900 MHz
  double ringing_band_level = 1.0;          ///< always-on bands, x thermal sigma (after TVG)
  double ringing_episodes_per_s = 1.0 / 60; ///< Poisson; each 3-15 s at 5x the band level
  double drop_probability = 0.002;          ///< single dropped sweeps
  double drop_bursts_per_s = 0.01;          ///< Poisson; each 5-40 consecutive sweeps lost
  double spike_probability = 0.004;         ///< per sweep: 1-3 saturated samples, one channel
  /// All event processes off (thermal too): a clean digitised signal, for tests.
  static NoiseRates none();
};

class Receiver {
 public:
  Receiver(const SensorConfig& sensor, const NoiseRates& rates, uint64_t run_seed);
  /// Per-channel fixed cable delay of this unit (ns; the same for every run).
  const std::vector<double>& channelDelays() const { return delay_; }
  /// Processes one sweep in place: `traces` holds channels x samples of noise-free input
  /// signal; on return it holds digitiser values. `t` is the sweep's run time (s).
  void process(double t, float* traces);
  /// True when the sweep at run time t is lost (dropped sweeps and drop bursts).
  bool dropped(double t);
  double gainAt(int sample) const { return gain_[sample]; }

 private:
  void scheduleInterference(double t);
  SensorConfig s_;
  NoiseRates r_;
  std::vector<double> delay_;
  std::vector<float> gain_;         // TVG per sample
  std::vector<float> chan_gain_;    // per channel
  std::vector<float> bands_;        // channels x samples: ringing band pattern
  Rng noise_rng_, event_rng_, drop_rng_, ring_rng_;
  // Interference burst in progress.
  double burst_start_ = 0, burst_end_ = -1, next_burst_ = 0, burst_amp_ = 0;
  std::vector<float> burst_sin_, burst_cos_;
  double ring_end_ = -1, next_ring_ = 0;
  double next_drop_burst_ = 0;
  int drop_left_ = 0;
  float lo_ = 0, hi_ = 0, offset_ = 0;
};

}  // namespace edenet::sim
