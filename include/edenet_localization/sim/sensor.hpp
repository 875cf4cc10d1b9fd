// Radar sensor presets: array geometry, timing, wavelet, beam, gain and digitiser.
// Numbers and their sources are in docs/simulator.md; presets are the one source.
#pragma once

#include <string>

namespace edenet::sim {

struct SensorConfig {
  std::string name;
  int channels = 1;
  double channel_spacing_m = 0.0;  ///< lateral spacing (GprScan: channel 0 leftmost)
  int samples = 201;
  double sample_interval_ns = 0.4;
  double sweep_rate_hz = 20.0;     ///< time-triggered sweeps
  double centre_freq_mhz = 500.0;  ///< Ricker peak frequency
  double antenna_height_m = 0.02;  ///< feed point above the ground surface
  double direct_time_ns = 2.0;     ///< arrival of the direct coupling in the record
  double direct_amplitude = 1.0;   ///< direct coupling, in amplitude units (below)
  double ringing_amplitude = 0.02; ///< antenna ringing tail relative to the direct wave
  double beam_halfwidth_deg = 30;  ///< two-way 1/e half-width of the beam in the ground
  double beam_cutoff_deg = 60;     ///< no echo beyond this angle from vertical
  double amplitude_scale = 1.0;    ///< digitiser units per unit reflectivity at 1 m
  double tvg_db_per_ns = 0.0;      ///< hardware time-varying gain after the surface echo
  double tvg_max_db = 30.0;
  double thermal_sigma = 0.5;      ///< receiver noise at the input, digitiser units
  double interference_amplitude = 6.0;  ///< typical burst amplitude at the input
  int adc_bits = 16;               ///< 8: offset binary 0..255; 16: signed int16
  double channel_delay_sigma_ns = 0.05;  ///< fixed per-channel cable delay spread
  double channel_gain_sigma = 0.05;      ///< fixed per-channel gain spread (relative)
  double default_speed_mps = 1.0;
};

/// "grounded" | "cmu"; false if unknown.
bool sensorPreset(const std::string& name, SensorConfig* out);

}  // namespace edenet::sim
