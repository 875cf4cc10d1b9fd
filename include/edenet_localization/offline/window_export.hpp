// A survey bag -> the scan core's columns and a few whole windows in an HDF5 file
// (export_windows; the format is read by the training and evaluation code).
#pragma once

#include <string>

#include "edenet_localization/localize/localizer_config.hpp"
#include "edenet_localization/offline/survey_bag.hpp"
#include "edenet_localization/offline/tool_common.hpp"

namespace edenet::offline {

/// What exportWindows writes beside the columns.
struct WindowExportOptions {
  int references = 8;  ///< complete windows stored as the C++ core normalises them
  bool quiet = false;
  /// The run as if driven the other way (SurveyDirection; the poses stay the places',
  /// headings turn by pi, stamps are the pass's mirrored ones).
  bool reverse = false;
  /// Also every column moved along depth by each non-zero shift of the config's
  /// search_depth_shifts_ns (shiftDepth, as the localizer feeds its engines), so the
  /// evaluation searches the variants the localizer searches: dataset
  /// shifted_columns [S, M, C, D'], attribute depth_shifts_ns.
  bool depth_shifts = false;
};

/// Streams `bag_path` through the scan core of `config`; writes every column with its
/// stamp, travelled distance, window segment and pose, and the options' extras, to
/// `out_path` (atomically). Throws naming the fault.
void exportWindows(const edenet::LocalizerConfig& config, const std::string& bag_path, const SurveyTopics& topics,
                   const std::string& out_path, const WindowExportOptions& options);

}  // namespace edenet::offline
