#include "edenet_localization/sim/sensor.hpp"

namespace edenet::sim {

bool sensorPreset(const std::string& name, SensorConfig* out) {
  SensorConfig s;
  s.name = name;
  if (name == "grounded") {
    // GROUNDED / MIT LGPR-style vehicle array: 11 elements across a ~1.5 m wide array
    // (6 in = 0.1524 m pitch), 369 samples of 0.1 ns (36.9 ns record), 126 Hz,
    // ~400 MHz, mounted ~0.32 m above the road, 8-bit bins.
    s.channels = 11;
    s.channel_spacing_m = 0.1524;
    s.samples = 369;
    s.sample_interval_ns = 0.1;
    s.sweep_rate_hz = 126.0;
    s.centre_freq_mhz = 400.0;
    s.antenna_height_m = 0.32;
    s.direct_time_ns = 2.0;
    s.direct_amplitude = 160.0;  // clips the 8-bit digitiser, as real direct waves do
    s.ringing_amplitude = 0.005;
    s.beam_halfwidth_deg = 30.0;
    s.beam_cutoff_deg = 60.0;
    s.amplitude_scale = 80.0;    // surface echo of asphalt ~ 45 counts
    s.tvg_db_per_ns = 0.6;
    s.tvg_max_db = 24.0;
    s.thermal_sigma = 0.35;
    s.interference_amplitude = 4.0;
    s.adc_bits = 8;
    s.default_speed_mps = 8.0;   // ~29 km/h: 6.3 cm between sweeps
  } else if (name == "cmu") {
    // CMU-GPR: Sensors & Software Noggin 500 on a push cart: 1 channel, 201 int16
    // samples of 0.4 ns (80 ns window), ~20 Hz, 500 MHz, ground-coupled (2 cm).
    s.channels = 1;
    s.channel_spacing_m = 0.0;
    s.samples = 201;
    s.sample_interval_ns = 0.4;
    s.sweep_rate_hz = 20.0;
    s.centre_freq_mhz = 500.0;
    s.antenna_height_m = 0.02;
    s.direct_time_ns = 4.0;
    s.direct_amplitude = 20000.0;
    s.ringing_amplitude = 0.01;
    s.beam_halfwidth_deg = 30.0;  // in the ground (ground-coupled): weight 1 % at 65 deg
    s.beam_cutoff_deg = 65.0;
    s.amplitude_scale = 6000.0;
    s.tvg_db_per_ns = 0.25;
    s.tvg_max_db = 30.0;
    s.thermal_sigma = 15.0;
    s.interference_amplitude = 60.0;
    s.adc_bits = 16;
    s.default_speed_mps = 0.8;    // walking pace: 4 cm between sweeps
  } else {
    return false;
  }
  *out = s;
  return true;
}

}  // namespace edenet::sim
