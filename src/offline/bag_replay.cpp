#include "edenet_localization/offline/bag_replay.hpp"

#include <cmath>
#include <cstdio>

#include "edenet_localization/util/atomic_file.hpp"
#include "edenet_localization/util/progress.hpp"
#include "edenet_localization/localize/localizer_input.hpp"

namespace edenet::offline {

ReplayStats replayBag(const edenet::LocalizerConfig& config, const std::string& bag_path,
                      const edenet::offline::SurveyTopics& topics, const std::string& csv_path, bool quiet) {
  edenet::LocalizerModel model = edenet::loadLocalizerModel(config);
  edenet::Localizer localizer(config, model.weights, std::move(model.map));
  edenet::LocalizerInput input(&localizer);
  const edenet::DescriptorMap& map = localizer.map();
  const edenet::offline::SurveyBag bag(bag_path, topics, {map.meta.utm_zone, map.meta.northern});
  edenet::Mounting mount;  // as the node takes it from tf: outputs are the vehicle's pose
  const std::string no_mount = bag.mounting(config.output.base_frame, &mount);
  if (!no_mount.empty()) std::fprintf(stderr, "localize_bag: warning: %s\n", no_mount.c_str());
  localizer.setMounting(mount);
  if (localizer.pipeline().distanceMode() && !bag.hasOdometry()) {
    throw std::runtime_error("window_spacing_m > 0 resamples by travelled distance, but " + bag_path +
                             " has no odometry");
  }

  edenet::AtomicTextFile csv(csv_path);
  csv.stream() << kReplayColumns << "\n";
  ReplayStats stats;
  edenet::ProgressBar progress("localize_bag", "sweeps", !quiet);
  const edenet::LocalizerInput::Sink sink = [&](const edenet::LocalizerInput::Pushed& p) {
    stats.push_ms.push_back(p.push_ms);
    if (!p.result.accepted) {
      ++stats.input.rejected;
      ++stats.input.why[std::string("rejected ") + edenet::faultName(p.result.fault)];
      return;
    }
    if (p.result.reset != edenet::ResetReason::kNone) {
      ++stats.input.resets;
      ++stats.input.why[std::string("reset ") + edenet::resetReasonName(p.result.reset)];
    }
    if (!p.output) return;
    const edenet::LocalizerOutput& out = *p.output;
    const edenet::FilterEstimate& e = out.estimate;
    ++stats.outputs;
    if (e.status == edenet::FilterStatus::kTracking) ++stats.tracking;
    edenet::PlanarPose truth;
    const bool have_truth = bag.poseAt(out.stamp, &truth);
    const double error = have_truth ? std::hypot(e.easting - truth.x, e.northing - truth.y) : NAN;
    char line[512];
    const edenet::ConfidenceFeatures& f = out.confidence_features;
    std::snprintf(line, sizeof line,
                  "%.6f,%s,%.3f,%.3f,%.4f,%.3f,%u,%.4f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%.4f,%.2f,%.4f,%.4f\n", out.stamp,
                  edenet::filterStatusName(e.status), e.easting, e.northing, e.confidence, e.stddev_m, e.entry,
                  out.descriptor_distance, have_truth ? truth.x : NAN, have_truth ? truth.y : NAN, error, p.push_ms,
                  e.raw_confidence, f.base_confidence, f.match_mean, f.held_m, f.match_gap, e.off_map);
    csv.stream() << line;
  };
  edenet::offline::SurveyVisitor visit;
  visit.sweep = [&](const edenet::Sweep& sweep) {
    ++stats.input.sweeps;
    input.addSweep(sweep, sink);
    progress.update(stats.input.sweeps, bag.scanCount());
  };
  visit.odometry = [&](const edenet::PlanarPose& odom) { input.addOdometry(odom, sink); };
  if (config.gps_prior.enabled) {  // as the node: it subscribes to fixes only then
    visit.fix = [&](const edenet::geo::GpsFix& fix) {
      ++stats.fixes;
      if (input.addFix(fix) == edenet::FixUse::kUsed) ++stats.fixes_used;
    };
  }
  bag.forEachMessage(visit);
  input.flush(sink);
  progress.finish(stats.input.sweeps);
  csv.commit();
  stats.global_searches = localizer.globalSearches();
  return stats;
}

}  // namespace edenet::offline
