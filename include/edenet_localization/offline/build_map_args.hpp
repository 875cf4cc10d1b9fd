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
  std::string weights, out, utm_zone;
  std::string extend;          ///< existing map to append the bags to; empty: a new map
  bool validate_only = false;  ///< print the validation report and exit
  CommonArgs common;
  double stride_m = 0.5;
  double max_scan_gap_s = -1.0;  ///< < 0: the config's window_max_gap_s
  double max_fix_gap_s = 1.0;
  /// --index-* flags given, by IndexConfig field name ("type", "trees", ...): applied over
  /// the default (new map) or the extended map's own index settings.
  std::map<std::string, std::string> index_flags;
};

constexpr char kBuildMapUsage[] =
    "usage: build_map --bag BAG [--bag BAG | --bags \"B1 B2\"]... --out MAP.h5 [--weights W] [--extend OLD.h5] [--utm-zone 19N]\n"
    "         [--stride-m M] [--index-type linear|kdtree|kmeans] [--index-trees N] [--index-checks N]\n"
    "         [--index-branching N] [--index-iterations N] [--validate-only] [--max-scan-gap-s S]\n"
    "         [--max-fix-gap-s S]\n         ";

/// Parses argv; a bad or missing argument prints the usage naming it and exits with 2.
BuildMapArgs parseBuildMapArgs(int argc, char** argv);

/// `base` with the --index-* flags applied and validated; throws std::invalid_argument
/// naming the flag, the value and what is allowed.
edenet::IndexConfig indexConfig(const edenet::IndexConfig& base, const std::map<std::string, std::string>& flags);

}  // namespace edenet::offline
