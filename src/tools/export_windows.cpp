// export_windows: a survey bag -> the scan core's output, for training and analysis.
//
// Every column the rolling window receives (after validation, preprocessing and
// along-track resampling by the C++ scan core, the one implementation) is written with
// its stamp, travelled distance, window segment and ground-truth pose; training code
// slices windows out of these columns instead of preprocessing anything itself. A few
// complete windows as the C++ core normalises them are stored too, so the Python side
// can prove it assembles identical windows.
//
// Usage: rosrun edenet_localization export_windows --bag run.bag --out run_windows.h5
//          [--config config/localizer.yaml] [--set key=value]... [--references 8]
//          [--scan-topic /gpr/scan] [--odom-topic /odom] [--pose-topic /ground_truth/pose] [--quiet]
#include <ros/package.h>
#include <ros/time.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "edenet_localization/core/flat_yaml.hpp"
#include "edenet_localization/core/localizer_config.hpp"
#include "edenet_localization/core/progress.hpp"
#include "edenet_localization/map/h5_file.hpp"
#include "edenet_localization/ros/survey_bag.hpp"

namespace {

constexpr int kWindowsFormatVersion = 1;

struct Args {
  std::string bag, out, config;
  std::vector<std::pair<std::string, std::string>> sets;
  edenet_ros::SurveyTopics topics;
  int references = 8;
  bool quiet = false;
};

[[noreturn]] void usage(const std::string& error) {
  std::cerr << "export_windows: " << error << "\n"
            << "usage: export_windows --bag BAG --out OUT.h5 [--config YAML] [--set key=value]...\n"
            << "         [--references N] [--scan-topic T] [--odom-topic T] [--pose-topic T] [--quiet]\n";
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "--bag") a.bag = value();
    else if (flag == "--out") a.out = value();
    else if (flag == "--config") a.config = value();
    else if (flag == "--set") {
      const std::string kv = value();
      const size_t eq = kv.find('=');
      if (eq == std::string::npos) usage("--set takes key=value, got '" + kv + "'");
      a.sets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else if (flag == "--references") a.references = std::stoi(value());
    else if (flag == "--scan-topic") a.topics.scan = value();
    else if (flag == "--odom-topic") a.topics.odom = value();
    else if (flag == "--pose-topic") a.topics.pose = value();
    else if (flag == "--quiet") a.quiet = true;
    else usage("unknown argument '" + flag + "'");
  }
  if (a.bag.empty() || a.out.empty()) usage("--bag and --out are required");
  if (a.config.empty()) a.config = ros::package::getPath("edenet_localization") + "/config/localizer.yaml";
  return a;
}

// The columns as the window received them, plus labels.
struct Columns {
  std::vector<float> data;
  std::vector<double> stamp, distance, easting, northing;
  std::vector<float> heading;
  std::vector<int32_t> segment;
  std::vector<int32_t> reference_end;
  std::vector<float> reference_windows;
};

int run(const Args& args) {
  edenet::FlatYaml yaml = edenet::FlatYaml::load(args.config);
  for (const auto& kv : args.sets) yaml.set(kv.first, kv.second);
  edenet::ParamReader params(yaml);
  const edenet::LocalizerConfig config = edenet::readLocalizerConfig(params);
  params.rejectUnknownKeys();

  const edenet_ros::SurveyBag bag(args.bag, args.topics);
  if (config.window.spacing_m > 0 && !bag.hasOdometry()) {
    throw std::runtime_error("window_spacing_m > 0 needs odometry, but " + args.bag + " has none on " + args.topics.odom);
  }
  edenet::ScanPipeline pipeline(config.preprocess, config.window);
  Columns out;
  int segment = 0, channels = 0;
  size_t sweeps = 0, rejected = 0, resets = 0, unposed = 0;
  std::map<std::string, size_t> why;  // rejections and resets by reason
  const size_t reference_every = args.references > 0 ? std::max<size_t>(1, bag.scanCount() / (args.references + 1)) : 0;
  size_t next_reference = reference_every;
  const int L = config.window.length, bins = config.preprocess.depth_bins;
  edenet::ProgressBar progress("export_windows", "sweeps", !args.quiet);

  bag.forEachSweep([&](const edenet::Sweep& sweep) {
    ++sweeps;
    double distance = edenet::ScanPipeline::kNoDistance;
    if (pipeline.distanceMode() && !bag.distanceAt(sweep.stamp, &distance)) distance = edenet::ScanPipeline::kNoDistance;
    const edenet::PushResult r = pipeline.push(sweep, distance);
    if (!r.accepted) {
      ++rejected;
      ++why[std::string("rejected ") + edenet::faultName(r.fault)];
      return true;
    }
    if (r.reset != edenet::ResetReason::kNone) {
      ++resets;
      ++segment;
      ++why[std::string("reset ") + edenet::resetReasonName(r.reset)];
    }
    if (channels && channels != sweep.channels) {
      throw std::runtime_error("channel count changed from " + std::to_string(channels) + " to " +
                               std::to_string(sweep.channels) + " within " + args.bag + ": export one array per file");
    }
    channels = sweep.channels;
    const edenet::RollingWindow& w = pipeline.window();
    for (int k = r.columns_added; k > 0; --k) {
      const int i = w.size() - k;
      const float* col = w.column(i);
      out.data.insert(out.data.end(), col, col + channels * bins);
      out.stamp.push_back(w.stamp(i));
      out.distance.push_back(w.distance(i));
      out.segment.push_back(segment);
      edenet_ros::TimedPose pose;
      const bool posed = bag.poseAt(w.stamp(i), &pose);
      unposed += !posed;
      out.easting.push_back(posed ? pose.x : NAN);
      out.northing.push_back(posed ? pose.y : NAN);
      out.heading.push_back(posed ? static_cast<float>(pose.yaw) : NAN);
    }
    // Reference windows at the first new column after every reference_every sweeps.
    if (reference_every && sweeps >= next_reference && pipeline.ready() && r.columns_added > 0 &&
        static_cast<int>(out.reference_end.size()) < args.references) {
      next_reference = sweeps + reference_every;
      out.reference_end.push_back(static_cast<int32_t>(out.stamp.size() - 1));
      const size_t at = out.reference_windows.size();
      out.reference_windows.resize(at + static_cast<size_t>(channels) * bins * L);
      pipeline.copyWindow(out.reference_windows.data() + at);
    }
    progress.update(sweeps, bag.scanCount());
    return true;
  });
  progress.finish(sweeps);
  if (out.stamp.empty()) throw std::runtime_error("no sweep of " + args.bag + " passed validation");

  edenet::H5Writer file(args.out);
  const hsize_t m = out.stamp.size(), R = out.reference_end.size();
  file.dataset("columns", out.data, {m, static_cast<hsize_t>(channels), static_cast<hsize_t>(bins)});
  file.dataset("stamp", out.stamp, {m});
  file.dataset("distance", out.distance, {m});
  file.dataset("segment", out.segment, {m});
  file.dataset("easting", out.easting, {m});
  file.dataset("northing", out.northing, {m});
  file.dataset("heading", out.heading, {m});
  file.dataset("reference_end", out.reference_end, {R});
  file.dataset("reference_windows", out.reference_windows,
               {R, static_cast<hsize_t>(channels), static_cast<hsize_t>(bins), static_cast<hsize_t>(L)});
  file.attr("format", "edenet_windows");
  file.attr("version", kWindowsFormatVersion);
  file.attr("preprocessing", config.preprocess.canonical());
  file.attr("normalization", edenet::normalizationName(config.preprocess.normalization));
  file.attr("window_length", L);
  file.attr("window_spacing_m", config.window.spacing_m);
  file.attr("window_sweep_stride", config.window.sweep_stride);
  file.attr("source_bag", args.bag);
  file.attr("pose_frame", bag.poseFrame());
  file.attr("sweeps", static_cast<double>(sweeps));
  file.attr("rejected_sweeps", static_cast<double>(rejected));
  file.attr("window_resets", static_cast<double>(resets));
  file.commit();
  std::printf("export_windows: %zu sweeps -> %zu columns (%zu rejected, %zu resets, %zu without pose), "
              "%zu reference windows -> %s\n",
              sweeps, out.stamp.size(), rejected, resets, unposed, out.reference_end.size(), args.out.c_str());
  for (const auto& kv : why) std::printf("  %s: %zu\n", kv.first.c_str(), kv.second);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  ros::Time::init();
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::cerr << "export_windows: " << e.what() << "\n";
    return 1;
  }
}
