// A CMU-GPR sequence folder: gpr_meas.csv (t, a1..aD int16 counts), ts_meas.csv
// (t, x, y, z total-station positions) and we_odom.csv (t, distance), all optional but
// the first.
#pragma once

#include <string>

#include "edenet_localization/io/options.hpp"
#include "edenet_localization/io/recording.hpp"

namespace edenet::io {

/// Amplitude of a CMU-GPR count in mV (the dataset's documented scale).
inline double cmuCountToMillivolt(double count) { return count / 32767.0 * 50.0; }

/// `path` is the sequence folder or its gpr_meas.csv. Amplitudes are mV. Stamps are the
/// CSV's t (+ kDefaultStartTime when t starts below 1 s, or shifted so trace 0 is at
/// options.start_time). The files hold no sample interval: options.sample_interval_ns
/// is required. Positions: ts_meas.csv interpolated at each trace's t (local frame).
GprRecording readCmu(const std::string& path, const ImportOptions& options);

}  // namespace edenet::io
