// A positions table: a text file of per-trace (or sparse) positions whose header line
// names its columns, e.g. "E,N,Z", "N,E,Z", "x y z", "distance,elevation", "trace,E,N".
// Read here for every format; placement.hpp decides which trace gets which row.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace edenet::io {

struct PositionsTable {
  /// What a row is keyed by: its order (one row per trace, or sparse points along the
  /// line), a `trace` column (0-based trace index), or a `distance` column (m along the line).
  enum class Key { kRow, kTrace, kDistance };
  Key key = Key::kRow;
  bool horizontal = false;  ///< has E,N or x,y
  bool east_north = false;  ///< the horizontal pair is E,N (else x,y)
  bool elevation = false;   ///< has a Z / elevation column
  std::vector<double> keys;                  ///< per row, strictly increasing (kTrace, kDistance)
  std::vector<std::array<double, 3>> xyz;    ///< per row: E or x, N or y, Z (0 when absent)
  std::vector<int> line_numbers;             ///< 1-based source line of each row
};

/// Column names (case-insensitive): E/east/easting, N/north/northing, x, y, Z/z/elevation/
/// altitude, distance, trace. A table without a header line reads as E,N,Z with 3 columns
/// and distance,elevation with 2 (the GPS.xyz / topo and GPRPy profile files). Throws
/// ImportError naming the file and the line or column at fault (an unknown or repeated
/// name, E without N, keys that do not increase, fewer than 2 rows of a sparse table).
PositionsTable readPositionsTable(const std::string& file);

}  // namespace edenet::io
