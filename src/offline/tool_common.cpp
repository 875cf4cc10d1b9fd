#include "edenet_localization/offline/tool_common.hpp"

#include <ros/package.h>
#include <ros/time.h>

#include <algorithm>
#include <cmath>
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

double SurveyDirection::heading(double yaw) const {
  return reverse ? std::atan2(-std::sin(yaw), -std::cos(yaw)) : yaw;
}

namespace {

// Each channel's mean trace over the whole run: what the unit adds to every sweep of that
// channel whatever the ground (direct coupling, ringing, its gain on the surface echo).
// Empty when the shape changes within the run.
std::vector<double> channelMeans(const edenet::offline::SurveyBag& bag, int* channels, int* samples) {
  std::vector<double> sum;
  size_t n = 0;
  bool mixed = false;
  bag.forEachSweep([&](const edenet::Sweep& s) {
    if (sum.empty()) {
      *channels = s.channels;
      *samples = s.samples;
      sum.assign(s.data.size(), 0.0);
    }
    if (s.channels != *channels || s.samples != *samples || s.data.size() != sum.size()) {
      mixed = true;
      return false;
    }
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += s.data[i];
    ++n;
    return true;
  });
  if (mixed || n == 0) return {};
  for (double& v : sum) v /= static_cast<double>(n);
  return sum;
}

// `sweep` as the array would record the same ground driven the other way: the channels in
// the opposite order (channel-major data), each keeping its own unit signature (its mean
// trace moved back to it), since cables and antennas do not swap sides with the ground.
void mirrorChannels(const edenet::Sweep& sweep, const std::vector<double>& means, int channels, int samples,
                    edenet::Sweep* out) {
  *out = sweep;
  const size_t d = static_cast<size_t>(sweep.samples);
  const bool signature = !means.empty() && sweep.channels == channels && sweep.samples == samples;
  for (int c = 0; c < sweep.channels; ++c) {
    const int m = sweep.channels - 1 - c;
    const float* from = sweep.data.data() + static_cast<size_t>(m) * d;
    float* to = out->data.data() + static_cast<size_t>(c) * d;
    for (size_t k = 0; k < d; ++k) {
      to[k] = signature ? static_cast<float>(from[k] - means[m * d + k] + means[c * d + k]) : from[k];
    }
  }
}

}  // namespace

SurveyRunStats pushSurvey(const edenet::offline::SurveyBag& bag, bool distance_mode, const std::string& label, bool quiet,
                          const std::function<edenet::PushResult(const edenet::Sweep&, double)>& push,
                          const std::function<void(const edenet::Sweep&, const edenet::PushResult&)>& on_push,
                          SurveyDirection* direction) {
  if (distance_mode && !bag.hasOdometry()) {
    throw std::runtime_error("window_spacing_m > 0 resamples by travelled distance, but " + bag.path() +
                             " has no odometry");
  }
  const bool reverse = direction && direction->reverse;
  SurveyRunStats stats;
  edenet::ProgressBar progress(label, "sweeps", !quiet);
  bool mirrors_set = false, distance_set = false;
  edenet::Sweep mirrored;
  int channels = 0, samples = 0;
  const std::vector<double> means = reverse ? channelMeans(bag, &channels, &samples) : std::vector<double>{};
  auto each = [&](const edenet::Sweep& recorded) {
    ++stats.sweeps;
    double distance = edenet::ScanPipeline::kNoDistance;
    if (distance_mode && !bag.distanceAt(recorded.stamp, &distance)) distance = edenet::ScanPipeline::kNoDistance;
    const edenet::Sweep* sweep = &recorded;
    if (reverse) {
      // Mirrored about the newest sweep: the pass starts at its stamp and distance.
      if (!mirrors_set) direction->mirror_stamp = 2.0 * recorded.stamp;
      mirrors_set = true;
      if (std::isfinite(distance)) {
        if (!distance_set) direction->mirror_distance = 2.0 * distance;
        distance_set = true;
        distance = direction->mirror_distance - distance;
      }
      mirrorChannels(recorded, means, channels, samples, &mirrored);
      mirrored.stamp = direction->mirror_stamp - recorded.stamp;
      sweep = &mirrored;
    }
    const edenet::PushResult r = push(*sweep, distance);
    if (!r.accepted) {
      ++stats.rejected;
      ++stats.why[std::string("rejected ") + edenet::faultName(r.fault)];
    } else {
      if (r.reset != edenet::ResetReason::kNone) {
        ++stats.resets;
        ++stats.why[std::string("reset ") + edenet::resetReasonName(r.reset)];
      }
      on_push(*sweep, r);
    }
    progress.update(stats.sweeps, bag.scanCount());
    return true;
  };
  if (reverse) {
    bag.forEachSweepReversed(each);
  } else {
    bag.forEachSweep(each);
  }
  progress.finish(stats.sweeps);
  return stats;
}

SurveyRunStats pushSurvey(const edenet::offline::SurveyBag& bag, edenet::ScanPipeline& pipeline, const std::string& label,
                          bool quiet, const std::function<void(const edenet::Sweep&, const edenet::PushResult&)>& on_push,
                          SurveyDirection* direction) {
  return pushSurvey(
      bag, pipeline.distanceMode(), label, quiet,
      [&pipeline](const edenet::Sweep& sweep, double distance) { return pipeline.push(sweep, distance); }, on_push,
      direction);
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
