// What a user can tell an importer that the file does not say (or says wrongly).
#pragma once

#include <cmath>
#include <initializer_list>
#include <string>

namespace edenet::io {

/// Stamp of the first trace when neither the file nor the user gives a time base:
/// rosbag refuses time 0, so a recording without a clock starts at 1 s.
constexpr double kDefaultStartTime = 1.0;

struct ImportOptions {
  double start_time = std::nan("");          ///< epoch s of trace 0; NaN: the file's own (else kDefaultStartTime)
  double trace_rate_hz = std::nan("");       ///< NaN: the file's rate; set: stamp_i = start + i / rate
  double sample_interval_ns = std::nan("");  ///< NaN: the file's; required where the format has none
  double channel_spacing_m = std::nan("");   ///< NaN: the file's; required for multi-channel DZT
  double speed_mps = 1.0;                    ///< distance-triggered data with no clock: assumed speed
  bool no_positions = false;                 ///< ignore every position source
  bool keep_header_samples = false;          ///< DZT: keep samples 0-1 (trace number, mark) as they are
  int channel = -1;                          ///< ImpulseRadar: channel file pair `_K`; -1: the one INPUT names

  // Positions the user gives (docs/importers.md, "Positions"); they replace the file's own.
  std::string positions_file;  ///< a positions table (any format); GROUNDED: also its [N, C, 2] UTM .npy
  std::string crs;             ///< CRS of the table's E/N or the line origin: "local", "UTM 32N", "EPSG:2056"
  bool line_geometry = false;  ///< place traces on a straight line (the three fields below)
  double line_origin_e = 0.0, line_origin_n = 0.0;  ///< where the line's first trace is (m)
  double line_azimuth_deg = 90.0;            ///< direction of travel, clockwise from grid north: 90 = +x (east)
  double trace_spacing_m = std::nan("");     ///< NaN: the file's along-line distances; set: trace i at i x spacing
  bool reversed = false;                     ///< the traces run against the positions (from the far end)
  double line_length_m = std::nan("");       ///< reversed: the far end's distance; NaN: the line's own extent
};

/// `path` with its extension replaced by each of `extensions` in turn: the first that
/// exists, else "". Sidecars of the DOS-era formats come in either case.
std::string findSidecar(const std::string& path, std::initializer_list<const char*> extensions);

/// Extension of `path` upper-cased without the dot ("DZT"), "" when none.
std::string upperExtension(const std::string& path);

}  // namespace edenet::io
