// ImpulseRadar (CrossOver, Raptor, PinPointR) recordings: a .iprh text header of
// "KEY: value" lines and a headerless .iprb of little-endian samples, trace after trace.
// A multi-channel unit (e.g. the dual-frequency CrossOver) writes one pair per channel,
// `<name>_0.iprh/.iprb`, `<name>_1...`.
#pragma once

#include <string>

#include "edenet_localization/io/options.hpp"
#include "edenet_localization/io/recording.hpp"

namespace edenet::io {

/// The header and data file of `path` (either of the pair): for options.channel K >= 0
/// the pair `<name>_K` beside it, else the pair `path` names.
struct IprFiles {
  std::string header, data;
};
IprFiles iprFiles(const std::string& path, int channel);

/// Samples: int16 when DATA VERSION is 16, int32 when 32; SAMPLES per trace, LAST TRACE
/// traces (the .iprb must hold exactly that many). Sample interval TIMEWINDOW / SAMPLES.
/// Stamps: DATE + START TIME (UTC assumed), then TIME INTERVAL apart (TRIG SOURCE time),
/// or for the survey wheel spread evenly up to STOP TIME (else DISTANCE INTERVAL /
/// options.speed_mps). Wheel: trace i is DISTANCE INTERVAL x i along the line (local
/// positions unless the user places the line) and the wheel's distance is the odometry.
GprRecording readIpr(const std::string& path, const ImportOptions& options);

}  // namespace edenet::io
