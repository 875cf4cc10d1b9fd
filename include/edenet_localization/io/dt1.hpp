// Sensors & Software pulseEKKO / Noggin .DT1 traces with their .HD text header, plus an
// optional position file (GPS.xyz-style E,N,Z points, or one E N Z row per trace).
#pragma once

#include <string>

#include "edenet_localization/io/options.hpp"
#include "edenet_localization/io/recording.hpp"

namespace edenet::io {

/// Stamps: the .HD date (UTC assumed) + each trace header's time of day, unless
/// options give a start / rate. Positions: with options.positions_file, projected
/// E/N/Z — taken row by row when the file has one row per trace, otherwise placed along
/// the points' polyline by the trace's fraction of the line length; without it, local
/// x = the trace header's position converted to metres.
GprRecording readDt1(const std::string& path, const ImportOptions& options);

}  // namespace edenet::io
