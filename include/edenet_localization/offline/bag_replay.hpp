// A recorded bag through the online localizer, as fast as the CPU allows (localize_bag):
// its scans, odometry and GPS fixes in the bag's order through the same
// edenet::LocalizerInput the node uses, so an offline replay gives the node's outputs.
// One CSV row per estimate with the bag's ground truth beside it; the columns are the
// package's one replay schema (kReplayColumns), scored by scripts/score_replay.py and
// evaluate.py.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "edenet_localization/localize/localizer_config.hpp"
#include "edenet_localization/offline/survey_bag.hpp"
#include "edenet_localization/offline/tool_common.hpp"

namespace edenet::offline {

/// The CSV header (one source; the Python schema is checked against it by a test).
constexpr char kReplayColumns[] =
    "stamp,status,easting,northing,confidence,stddev_m,map_entry,descriptor_distance,"
    "truth_easting,truth_northing,error_m,latency_ms,raw_confidence,"
    "base_confidence,match_distance_mean,held_m,match_gap_mean,off_map";

struct ReplayStats {
  SurveyRunStats input;  ///< sweeps, rejections and resets by reason
  size_t outputs = 0, tracking = 0;
  size_t fixes = 0, fixes_used = 0;  ///< GPS fixes read / used (gps_prior only)
  std::vector<double> push_ms;       ///< per sweep
  uint64_t global_searches = 0;
};

/// Replays `bag_path` into a localizer built from `config` (weights and map named in it)
/// and writes the CSV to `csv_path` atomically. Throws naming the file and the fault.
ReplayStats replayBag(const edenet::LocalizerConfig& config, const std::string& bag_path,
                      const edenet::offline::SurveyTopics& topics, const std::string& csv_path, bool quiet);

}  // namespace edenet::offline
