// GROUNDED-style arrays as the EDENet authors store a run: run.npy [N, D, C] (N sweeps,
// D depth bins, C channels) and run_UTM_point.npy [N, C, 2] (UTM easting, northing of
// every channel; the centre channel C/2 is the vehicle).
#pragma once

#include <string>

#include "edenet_localization/io/options.hpp"
#include "edenet_localization/io/recording.hpp"

namespace edenet::io {

/// GROUNDED's sweep rate (the paper's 126 Hz); stamps are start + i / rate.
constexpr double kGroundedRateHz = 126.0;

/// Positions: the centre channel's UTM point (projected), yaw from the line through the
/// channels (channel 0 is the leftmost, REP-103), channel spacing from the channel
/// points unless options give it. options.sample_interval_ns is required (not in the
/// files). The UTM file is `<stem>_UTM_point.npy` beside `path`, or options.positions_file.
GprRecording readGrounded(const std::string& path, const ImportOptions& options);

}  // namespace edenet::io
