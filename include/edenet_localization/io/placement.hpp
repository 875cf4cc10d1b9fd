// Where the traces are: the one mechanism by which user-given positions reach a
// recording of any format (docs/importers.md, "Positions"): a positions table
// (--positions), a straight line (--line-origin, --line-azimuth, --trace-spacing),
// --reversed, --crs, --no-positions. Every reader ends with finishRecording.
#pragma once

#include <string>

#include "edenet_localization/io/options.hpp"
#include "edenet_localization/io/recording.hpp"

namespace edenet::io {

/// Applies the options above to `rec` (what the reader found): user positions replace
/// the file's own; the reader's metadata is kept. Without user positions, a recording
/// that has along-line distances (rec.along_m) but no positions gets local x = distance.
/// Throws ImportError naming the option or the table line at fault.
void placeTraces(GprRecording* rec, const ImportOptions& options, const std::string& source);

/// placeTraces, headings from the direction of travel, checkRecording: the last call of
/// every reader, so a recording leaves a reader complete, placed and checked.
void finishRecording(GprRecording* rec, const ImportOptions& options, const std::string& source);

/// Unit vector (east, north) of travel at `azimuth_deg` clockwise from grid north; exact
/// for multiples of 90 degrees, so a line along +x keeps y exactly 0.
struct Direction {
  double east, north;
};
Direction azimuthDirection(double azimuth_deg);

/// "UTM 32N" / "utm32n" -> true with zone 32, north; false when `crs` is no UTM name.
/// Throws ImportError(source, "--crs", ...) for a UTM name with a bad zone.
bool parseUtmCrs(const std::string& crs, const std::string& source, int* zone, bool* north);

}  // namespace edenet::io
