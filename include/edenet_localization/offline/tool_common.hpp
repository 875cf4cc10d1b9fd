// What every offline tool over survey bags shares (export_windows, build_map): the common
// flags, the configuration (the shipped config/localizer.yaml or --config, with --set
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

/// --config YAML, --overlay YAML..., --set key=value, --scan-topic/--odom-topic/--pose-topic/--fix-topic T, --quiet.
struct CommonArgs {
  std::string config;  ///< empty: the package's config/localizer.yaml
  /// Partial files whose keys override the config's, in order (e.g. config/localizer_cmu.yaml:
  /// what the cmu weights need beyond the defaults); --set still wins over them.
  std::vector<std::string> overlays;
  std::vector<std::pair<std::string, std::string>> sets;
  edenet::offline::SurveyTopics topics;
  bool quiet = false;
};
constexpr char kCommonUsage[] =
    "[--config YAML] [--overlay YAML]... [--set key=value]... [--scan-topic T] [--odom-topic T] [--pose-topic T] [--fix-topic T] [--quiet]";

/// Takes `flag` (reading its value through `value`) when it is a common flag; false if not.
/// Throws std::invalid_argument on a malformed --set.
bool parseCommonFlag(const std::string& flag, const std::function<std::string()>& value, CommonArgs* args);

/// Walks argv: common flags into *common, the tool's own through `own` (false: unknown
/// flag). `usage(error)` must not return (print and exit).
void parseFlags(int argc, char** argv, CommonArgs* common,
                const std::function<bool(const std::string& flag, const std::function<std::string()>& value)>& own,
                const std::function<void(const std::string& error)>& usage);

/// The configuration the tool runs with; throws edenet::ConfigError naming the key.
edenet::LocalizerConfig loadConfig(const CommonArgs& args);

struct SurveyRunStats {
  size_t sweeps = 0, rejected = 0, resets = 0;
  std::map<std::string, size_t> why;  ///< "rejected <fault>" / "reset <reason>" -> count
};

/// Pushes every sweep of `bag` into `pipeline` (with the travelled distance when it
/// resamples by distance; throws when the bag has no odometry then) and calls `on_push`
/// after each accepted push. A progress bar named `label` unless quiet.
SurveyRunStats pushSurvey(const edenet::offline::SurveyBag& bag, edenet::ScanPipeline& pipeline, const std::string& label,
                          bool quiet, const std::function<void(const edenet::Sweep&, const edenet::PushResult&)>& on_push);

/// The same loop for anything that pushes sweeps (e.g. the whole localizer): `push`
/// gets each sweep with its travelled distance (NaN unless distance_mode).
SurveyRunStats pushSurvey(const edenet::offline::SurveyBag& bag, bool distance_mode, const std::string& label, bool quiet,
                          const std::function<edenet::PushResult(const edenet::Sweep&, double)>& push,
                          const std::function<void(const edenet::Sweep&, const edenet::PushResult&)>& on_push);

/// A tool's main(): runs `body`, and on an exception prints "<tool>: <what>" and returns 1.
int runTool(const char* tool, const std::function<int()>& body);

}  // namespace edenet::offline
