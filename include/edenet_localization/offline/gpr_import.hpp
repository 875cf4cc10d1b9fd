// Vendor GPR files -> bags (import_gpr): one recording, or a whole survey grid into one
// metric frame (docs/importers.md). Nothing is written unless every file reads cleanly.
#pragma once

#include <string>

#include "edenet_localization/io/grid.hpp"
#include "edenet_localization/io/importer.hpp"

namespace edenet::offline {

struct ImportRequest {
  io::ImportOptions opt;
  io::GridOptions grid_opt;
  std::string format;  ///< empty: from the file name
  std::string out, input, grid, frame_id = "gpr_array";
  bool odometry_from_positions = false;
};

/// `input` -> the bag `out` (atomically); prints a one-line summary. Throws io::ImportError
/// naming the file, the field and the fault.
void importFile(const ImportRequest& request);
/// Every line file of the folder `grid` -> `out`/<stem>.bag and `out`/lines.csv, in a new
/// folder that appears complete or not at all.
void importGrid(const ImportRequest& request);

}  // namespace edenet::offline
