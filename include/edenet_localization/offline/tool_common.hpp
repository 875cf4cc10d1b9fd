// What every offline tool over survey bags shares (export_windows, build_map, localize_bag):
// the common flags' values, the configuration (the shipped config/localizer.yaml or --config, with --set
// overrides, validated whole), and the loop that streams a bag through the scan core with
// travelled distance from odometry, counting rejections and resets by reason.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "edenet_localization/localize/localizer_config.hpp"
#include "edenet_localization/core/scan_pipeline.hpp"
#include "edenet_localization/offline/survey_bag.hpp"

namespace edenet::offline {

/// The flags the tools over survey bags share (ToolOptions::addCommon, addWeights).
struct CommonArgs {
  std::string config;  ///< empty: the package's config/localizer.yaml
  /// Partial files whose keys override the config's, in order (e.g. config/localizer_cmu.yaml:
  /// what the cmu weights need beyond the defaults); --set still wins over them.
  std::vector<std::string> overlays;
  std::vector<std::pair<std::string, std::string>> sets;
  std::string weights;  ///< --weights: the config's weights key; empty: the config's own
  edenet::offline::SurveyTopics topics;
  bool quiet = false;
};

/// The configuration the tool runs with; throws edenet::ConfigError naming the key.
edenet::LocalizerConfig loadConfig(const CommonArgs& args);

struct SurveyRunStats {
  size_t sweeps = 0, rejected = 0, resets = 0;
  std::map<std::string, size_t> why;  ///< "rejected <fault>" / "reset <reason>" -> count
};

/// Which way a survey is pushed. Reverse: the run as a vehicle driving the same lane the
/// other way would have recorded it (a road mapped eastbound, driven westbound): the sweeps
/// newest first, each with its channels mirrored (the array's left is the other side of the
/// road), stamps and travelled distances mirrored so that both still increase. Places
/// stay where they were; headings turn by pi.
struct SurveyDirection {
  bool reverse = false;
  double mirror_stamp = 0.0;     ///< set while pushing: pushed stamp = mirror_stamp - recorded
  double mirror_distance = 0.0;  ///< likewise for the travelled distance
  /// The recorded stamp of a pushed one (to look up the pose of a window's column).
  double recorded(double pushed_stamp) const { return reverse ? mirror_stamp - pushed_stamp : pushed_stamp; }
  /// The heading of the pass at a place whose recorded heading is `yaw` (rad).
  double heading(double yaw) const;
};

/// Pushes every sweep of `bag` into `pipeline` (with the travelled distance when it
/// resamples by distance; throws when the bag has no odometry then) and calls `on_push`
/// after each accepted push. A progress bar named `label` unless quiet. `direction`
/// (nullptr: as recorded) picks the pass; on_push then sees the pushed (mirrored) sweeps.
SurveyRunStats pushSurvey(const edenet::offline::SurveyBag& bag, edenet::ScanPipeline& pipeline, const std::string& label,
                          bool quiet, const std::function<void(const edenet::Sweep&, const edenet::PushResult&)>& on_push,
                          SurveyDirection* direction = nullptr);

/// The same loop for anything that pushes sweeps (e.g. the whole localizer): `push`
/// gets each sweep with its travelled distance (NaN unless distance_mode).
SurveyRunStats pushSurvey(const edenet::offline::SurveyBag& bag, bool distance_mode, const std::string& label, bool quiet,
                          const std::function<edenet::PushResult(const edenet::Sweep&, double)>& push,
                          const std::function<void(const edenet::Sweep&, const edenet::PushResult&)>& on_push,
                          SurveyDirection* direction = nullptr);

/// A tool's main(): runs `body`, and on an exception prints "<tool>: <what>" and returns 1.
int runTool(const char* tool, const std::function<int()>& body);

}  // namespace edenet::offline
