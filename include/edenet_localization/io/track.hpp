// Per-trace positions from sparse ones: linear interpolation in a key (scan number,
// time, distance), never extrapolated; headings from the track itself.
#pragma once

#include <array>
#include <vector>

#include "edenet_localization/io/recording.hpp"

namespace edenet::io {

struct TrackPoint {
  double key = 0.0;                 ///< strictly increasing along the track
  std::array<double, 3> xyz{};      ///< in the recording's position kind
  int fix_status = kFixPlain;
};

/// Position at `key`: linear between the two neighbouring points; invalid outside
/// [first key, last key] (a receiver that had no fix there tells us nothing). Points
/// must have strictly increasing keys (checked by the caller's reader).
TracePosition interpolateTrack(const std::vector<TrackPoint>& track, double key);

/// Cumulative horizontal (x, y) path length of `points`, starting at 0.
std::vector<double> pathLength(const std::vector<std::array<double, 3>>& points);

/// Sets yaw (ENU, rad) of every valid position from its valid neighbours' direction of
/// travel; left NaN where the track does not move. Geodetic positions use a local
/// east/north approximation (fine over one trace step).
void fillHeadings(PositionKind kind, std::vector<TracePosition>* positions);

}  // namespace edenet::io
