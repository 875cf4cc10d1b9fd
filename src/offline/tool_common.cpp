#include "edenet_localization/offline/tool_common.hpp"

#include <ros/package.h>
#include <ros/time.h>

#include <iostream>
#include <stdexcept>

#include "edenet_localization/core/flat_yaml.hpp"
#include "edenet_localization/util/progress.hpp"
#include "edenet_localization/ros/param_reader.hpp"

namespace edenet::offline {

edenet::LocalizerConfig loadConfig(const CommonArgs& args) {
  const std::string path =
      args.config.empty() ? ros::package::getPath("edenet_localization") + "/config/localizer.yaml" : args.config;
  edenet::FlatYaml yaml = edenet::FlatYaml::load(path);
  for (const std::string& overlay : args.overlays) yaml.overlay(edenet::FlatYaml::load(overlay));
  if (!args.weights.empty()) yaml.set("weights", args.weights);  // as the first --set: a --set still wins
  for (const auto& kv : args.sets) yaml.set(kv.first, kv.second);
  edenet::ParamReader params(yaml);
  edenet::LocalizerConfig config = edenet::readLocalizerConfig(params);
  params.rejectUnknownKeys();
  edenet::node::resolvePackageUrls(&config);
  return config;
}

SurveyRunStats pushSurvey(const edenet::offline::SurveyBag& bag, bool distance_mode, const std::string& label, bool quiet,
                          const std::function<edenet::PushResult(const edenet::Sweep&, double)>& push,
                          const std::function<void(const edenet::Sweep&, const edenet::PushResult&)>& on_push) {
  if (distance_mode && !bag.hasOdometry()) {
    throw std::runtime_error("window_spacing_m > 0 resamples by travelled distance, but " + bag.path() +
                             " has no odometry");
  }
  SurveyRunStats stats;
  edenet::ProgressBar progress(label, "sweeps", !quiet);
  bag.forEachSweep([&](const edenet::Sweep& sweep) {
    ++stats.sweeps;
    double distance = edenet::ScanPipeline::kNoDistance;
    if (distance_mode && !bag.distanceAt(sweep.stamp, &distance)) distance = edenet::ScanPipeline::kNoDistance;
    const edenet::PushResult r = push(sweep, distance);
    if (!r.accepted) {
      ++stats.rejected;
      ++stats.why[std::string("rejected ") + edenet::faultName(r.fault)];
    } else {
      if (r.reset != edenet::ResetReason::kNone) {
        ++stats.resets;
        ++stats.why[std::string("reset ") + edenet::resetReasonName(r.reset)];
      }
      on_push(sweep, r);
    }
    progress.update(stats.sweeps, bag.scanCount());
    return true;
  });
  progress.finish(stats.sweeps);
  return stats;
}

SurveyRunStats pushSurvey(const edenet::offline::SurveyBag& bag, edenet::ScanPipeline& pipeline, const std::string& label,
                          bool quiet, const std::function<void(const edenet::Sweep&, const edenet::PushResult&)>& on_push) {
  return pushSurvey(
      bag, pipeline.distanceMode(), label, quiet,
      [&pipeline](const edenet::Sweep& sweep, double distance) { return pipeline.push(sweep, distance); }, on_push);
}

int runTool(const char* tool, const std::function<int()>& body) {
  ros::Time::init();
  try {
    return body();
  } catch (const std::exception& e) {
    std::cerr << tool << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace edenet::offline
