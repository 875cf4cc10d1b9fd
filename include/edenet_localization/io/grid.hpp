// A survey grid: a folder of parallel lines, one data file (pair) per line, imported in
// one command into one local metric frame (docs/importers.md, "Grids").
#pragma once

#include <set>
#include <string>
#include <vector>

#include "edenet_localization/io/importer.hpp"
#include "edenet_localization/io/options.hpp"

namespace edenet::io {

struct GridLine {
  std::string path;  ///< the line's data file (.DT1, .iprh, ...)
  std::string stem;  ///< its name without folder and extension: "XLINE07", "beach_0008_0"
  long number = 0;   ///< the first number in the name (beach_0008_0 -> 8; the channel suffix is not it)
  int index = 0;     ///< number - the lowest number in the folder: the line's k
};

/// The folder's data files of `format` (.DZT, .DT1, .rd3/.rd7, .iprh; any case), ordered
/// by the number in their name. ImpulseRadar: only the pairs of `channel` (`_K`; -1: 0).
/// Throws ImportError for a folder without lines, a name without a number, or two files
/// with one number.
std::vector<GridLine> listGridLines(const std::string& folder, Format format, int channel);

/// The one format whose data files the folder holds; throws ImportError when it holds
/// none or several (then --format must say).
Format detectGridFormat(const std::string& folder);

/// "1-19/2,10,12,20-102/2": numbers and ranges A-B, every S-th with /S. Throws
/// std::invalid_argument naming the piece that is not one.
std::set<int> parseLineSet(const std::string& spec);

struct GridOptions {
  double line_spacing_m = 0.0;  ///< > 0: line k starts k x spacing left of line 0 (left of the azimuth)
  std::set<int> reversed;       ///< line indices k recorded against the positions / line direction
};

/// The options for one line: `base` with the line geometry's origin moved for line k (when
/// a line spacing is given), "{stem}" in the positions file replaced by the line's stem
/// (a relative name is taken inside `folder`), and --reversed for the listed lines.
ImportOptions lineOptions(const ImportOptions& base, const GridOptions& grid, const GridLine& line,
                          const std::string& folder);

}  // namespace edenet::io
