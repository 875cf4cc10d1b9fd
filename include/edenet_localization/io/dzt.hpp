// GSSI .DZT (SIR-3000 / SIR-4000 and kin), with its .DZG NMEA sidecar when present.
#pragma once

#include <string>

#include "edenet_localization/io/options.hpp"
#include "edenet_localization/io/recording.hpp"

namespace edenet::io {

/// Reads every scan of `path`. Stamps: trace 0 at the header's creation date (UTC
/// assumed) unless options say otherwise, then 1 / (scans per second) apart; a
/// distance-triggered file with no rate uses scans per metre x options.speed_mps.
/// Positions: .DZG fixes (geodetic, by scan number) when the sidecar exists, else for a
/// distance-triggered file the distance along the line (local x = i / scans per metre,
/// z from options.positions_file rows "distance elevation" when given).
GprRecording readDzt(const std::string& path, const ImportOptions& options);

}  // namespace edenet::io
