// A survey bag -> the scan core's columns and a few whole windows in an HDF5 file
// (export_windows; the format is read by the training and evaluation code).
#pragma once

#include <string>

#include "edenet_localization/localize/localizer_config.hpp"
#include "edenet_localization/offline/survey_bag.hpp"
#include "edenet_localization/offline/tool_common.hpp"

namespace edenet::offline {

/// Streams `bag_path` through the scan core of `config`; writes every column with its
/// stamp, travelled distance, window segment and pose, and `references` complete windows
/// as the C++ core normalises them, to `out_path` (atomically). `reverse`: the run as if
/// driven the other way (SurveyDirection; the poses stay the places', headings turn by pi,
/// stamps are the pass's mirrored ones). Throws naming the fault.
void exportWindows(const edenet::LocalizerConfig& config, const std::string& bag_path, const SurveyTopics& topics,
                   const std::string& out_path, int references, bool quiet, bool reverse = false);

}  // namespace edenet::offline
