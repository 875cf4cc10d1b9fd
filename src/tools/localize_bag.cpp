// localize_bag: the online localizer replayed offline, straight from a bag (no master,
// no playback, as fast as the CPU allows). The same edenet::Localizer class the nodelet
// runs, fed the same sweeps and travelled distance, so the numbers it prints are the
// localizer's, not an approximation. Writes one CSV row per estimate, with the bag's
// ground truth (pose topic or GPS) beside it, and prints a summary.
//
// Usage: rosrun edenet_localization localize_bag --map MAP.h5 [--weights W.edenet] --bag Q.bag
//          --out OUT.csv [--config YAML] [--set key=value]... [--scan-topic T] ... [--quiet]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <ros/package.h>

#include "edenet_localization/core/atomic_file.hpp"
#include "edenet_localization/localize/localizer.hpp"
#include "offline_tool.hpp"

namespace {

using namespace edenet_tools;

struct Args {
  std::string bag, out;
  CommonArgs common;
};

[[noreturn]] void usage(const std::string& error) {
  std::cerr << "localize_bag: " << error << "\n"
            << "usage: localize_bag --map MAP.h5 --weights W.edenet --bag QUERY.bag --out OUT.csv\n         "
            << kCommonUsage << "\n";
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  parseFlags(argc, argv, &a.common, [&a](const std::string& flag, const std::function<std::string()>& value) {
    if (flag == "--bag") a.bag = value();
    else if (flag == "--out") a.out = value();
    else if (flag == "--map") a.common.sets.emplace_back("map", value());
    else if (flag == "--weights") a.common.sets.emplace_back("weights", value());
    else return false;
    return true;
  }, usage);
  if (a.bag.empty() || a.out.empty()) usage("--bag and --out are required");
  return a;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::min<double>(v.size() - 1, std::floor(p / 100.0 * (v.size() - 1) + 0.5)))];
}

int run(const Args& args) {
  edenet::LocalizerConfig config = loadConfig(args.common);
  if (config.weights.empty()) {  // as localizer.launch: the shipped weights by default
    config.weights = ros::package::getPath("edenet_localization") + "/config/weights/edenet_grounded_v1.edenet";
  }
  edenet::LocalizerModel model = edenet::loadLocalizerModel(config);
  edenet::Localizer localizer(config, model.weights, std::move(model.map));
  const edenet::DescriptorMap& map = localizer.map();
  const edenet_ros::SurveyBag bag(args.bag, args.common.topics, {map.meta.utm_zone, map.meta.northern});

  edenet::AtomicTextFile csv(args.out);
  csv.stream() << "stamp,status,easting,northing,confidence,stddev_m,map_entry,descriptor_distance,"
                  "truth_easting,truth_northing,error_m,latency_ms,raw_confidence\n";
  std::vector<double> latency, errors_tracking;
  size_t outputs = 0, tracking = 0;
  edenet::LocalizerOutput out;
  bool produced = false;
  double push_ms = 0.0;
  const SurveyRunStats stats = pushSurvey(
      bag, localizer.pipeline().distanceMode(), "localize_bag", args.common.quiet,
      [&](const edenet::Sweep& sweep, double distance) {
        const auto t0 = std::chrono::steady_clock::now();
        const edenet::PushResult r = localizer.push(sweep, distance, &out, &produced);
        push_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        latency.push_back(push_ms);
        return r;
      },
      [&](const edenet::Sweep&, const edenet::PushResult&) {
        if (!produced) return;
        ++outputs;
        const edenet::FilterEstimate& e = out.estimate;
        edenet_ros::TimedPose truth;
        const bool have_truth = bag.poseAt(out.stamp, &truth);
        const double error = have_truth ? std::hypot(e.easting - truth.x, e.northing - truth.y) : NAN;
        if (e.status == edenet::FilterStatus::kTracking) {
          ++tracking;
          if (have_truth) errors_tracking.push_back(error);
        }
        char line[512];
        std::snprintf(line, sizeof line, "%.6f,%s,%.3f,%.3f,%.4f,%.3f,%u,%.4f,%.3f,%.3f,%.3f,%.4f,%.4f\n", out.stamp,
                      edenet::filterStatusName(e.status), e.easting, e.northing, e.confidence, e.stddev_m, e.entry,
                      out.descriptor_distance, have_truth ? truth.x : NAN, have_truth ? truth.y : NAN, error, push_ms,
                      e.raw_confidence);
        csv.stream() << line;
      });
  csv.commit();
  std::printf("localize_bag: %s: %zu sweeps (%zu rejected, %zu resets), %zu estimates, %zu tracking (%.1f%%)\n",
              args.bag.c_str(), stats.sweeps, stats.rejected, stats.resets, outputs, tracking,
              outputs ? 100.0 * tracking / outputs : 0.0);
  std::printf("localize_bag: error while tracking p50 %.2f m, p95 %.2f m; per-sweep time p50 %.3f ms, p99 %.3f ms"
              " (%lu global searches) -> %s\n",
              percentile(errors_tracking, 50), percentile(errors_tracking, 95), percentile(latency, 50),
              percentile(latency, 99), static_cast<unsigned long>(localizer.globalSearches()), args.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  return runTool("localize_bag", [&] { return run(args); });
}
