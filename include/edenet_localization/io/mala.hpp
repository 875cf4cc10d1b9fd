// MALA .RD3 (int16) / .RD7 (int32) headerless traces with their .RAD KEY:value header
// and the optional .COR per-trace GPS file.
#pragma once

#include <string>

#include "edenet_localization/io/options.hpp"
#include "edenet_localization/io/recording.hpp"

namespace edenet::io {

/// Sample interval 1000 / FREQUENCY (the .RAD's sampling frequency, MHz) ns. Stamps:
/// start + i x TIME INTERVAL (or DISTANCE INTERVAL / options.speed_mps). Positions:
/// .COR fixes (geodetic) by trace number (1-based), interpolated, never extrapolated.
GprRecording readMala(const std::string& path, const ImportOptions& options);

}  // namespace edenet::io
