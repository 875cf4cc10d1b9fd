// build_map's command line: what to build from, into what, and how to index it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "edenet_localization/map/descriptor_index.hpp"
#include "edenet_localization/offline/tool_common.hpp"

namespace edenet::offline {

struct BuildMapArgs {
  std::vector<std::string> bags;
  std::string out, utm_zone;
  std::string extend;          ///< existing map to append the bags to; empty: a new map
  bool validate_only = false;  ///< print the validation report and exit
  CommonArgs common;           ///< with --weights (common.weights; empty: the config's)
  double stride_m = 0.5;
  bool both_directions = false;  ///< also a reversed run of every bag (SurveyDirection)
  double max_scan_gap_s = -1.0;  ///< < 0: the config's window_max_gap_s
  double max_fix_gap_s = 1.0;
  /// --index-* flags given, by IndexConfig field name ("type", "trees", ...): applied over
  /// the default (new map) or the extended map's own index settings.
  std::map<std::string, std::string> index_flags;
};

/// Parses argv; a bad or missing argument prints the usage naming it and exits with 2.
BuildMapArgs parseBuildMapArgs(int argc, char** argv);

/// `base` with the --index-* flags applied and validated; throws std::invalid_argument
/// naming the flag, the value and what is allowed.
edenet::IndexConfig indexConfig(const edenet::IndexConfig& base, const std::map<std::string, std::string>& flags);

}  // namespace edenet::offline
