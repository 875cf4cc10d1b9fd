#include "edenet_localization/offline/window_export.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "edenet_localization/core/depth_shift.hpp"
#include "edenet_localization/map/h5_file.hpp"

namespace edenet::offline {

namespace {

constexpr int kWindowsFormatVersion = 1;

// The columns as the window received them, plus labels.
struct Columns {
  std::vector<float> data;
  std::vector<double> stamp, distance, easting, northing;
  std::vector<float> heading;
  std::vector<int32_t> segment;
  std::vector<int32_t> reference_end;
  std::vector<float> reference_windows;
};

std::string joined(const std::vector<double>& values) {
  std::ostringstream text;
  for (size_t i = 0; i < values.size(); ++i) text << (i ? " " : "") << values[i];
  return text.str();
}

}  // namespace

void exportWindows(const edenet::LocalizerConfig& config, const std::string& bag_path, const SurveyTopics& topics,
                   const std::string& out_path, const WindowExportOptions& options) {
  const int references = options.references;
  const SurveyBag bag(bag_path, topics);
  edenet::Mounting mount;  // windows are the array's places, as map entries are
  const std::string no_mount = bag.mounting(config.output.base_frame, &mount);
  if (!no_mount.empty()) std::fprintf(stderr, "export_windows: warning: %s\n", no_mount.c_str());
  edenet::ScanPipeline pipeline(config.preprocess, config.window);
  Columns out;
  int segment = 0, channels = 0;
  size_t accepted = 0, unposed = 0;
  const size_t reference_every = references > 0 ? std::max<size_t>(1, bag.scanCount() / (references + 1)) : 0;
  size_t next_reference = reference_every;
  const int L = config.window.length, bins = config.preprocess.depth_bins;

  SurveyDirection direction;
  direction.reverse = options.reverse;
  std::vector<double> shift_bins, shift_ns;
  if (options.depth_shifts) {
    for (const double ns : config.search.depth_shifts_ns) {
      if (ns == 0.0) continue;  // the columns themselves
      shift_ns.push_back(ns);
      shift_bins.push_back(ns / config.preprocess.binNs());
    }
  }
  std::vector<std::vector<float>> shifted(shift_bins.size());
  std::vector<float> moved;
  const SurveyRunStats stats = pushSurvey(bag, pipeline, "export_windows", options.quiet,
                                          [&](const edenet::Sweep& sweep, const edenet::PushResult& r) {
    ++accepted;
    if (r.reset != edenet::ResetReason::kNone) ++segment;
    if (channels && channels != sweep.channels) {
      throw std::runtime_error("channel count changed from " + std::to_string(channels) + " to " +
                               std::to_string(sweep.channels) + " within " + bag_path + ": export one array per file");
    }
    channels = sweep.channels;
    const edenet::RollingWindow& w = pipeline.window();
    for (int k = r.columns_added; k > 0; --k) {
      const int i = w.size() - k;
      const float* col = w.column(i);
      out.data.insert(out.data.end(), col, col + channels * bins);
      moved.resize(static_cast<size_t>(channels) * bins);
      for (size_t s = 0; s < shift_bins.size(); ++s) {
        shiftDepth(col, channels, bins, shift_bins[s], moved.data());
        shifted[s].insert(shifted[s].end(), moved.begin(), moved.end());
      }
      out.stamp.push_back(w.stamp(i));
      out.distance.push_back(w.distance(i));
      out.segment.push_back(segment);
      edenet::PlanarPose pose;
      const bool posed = bag.sensorPoseAt(direction.recorded(w.stamp(i)), mount, &pose);
      unposed += !posed;
      out.easting.push_back(posed ? pose.x : NAN);
      out.northing.push_back(posed ? pose.y : NAN);
      out.heading.push_back(posed ? static_cast<float>(direction.heading(pose.yaw)) : NAN);
    }
    // Reference windows at the first new column after every reference_every sweeps.
    if (reference_every && accepted >= next_reference && pipeline.ready() && r.columns_added > 0 &&
        static_cast<int>(out.reference_end.size()) < references) {
      next_reference = accepted + reference_every;
      out.reference_end.push_back(static_cast<int32_t>(out.stamp.size() - 1));
      const size_t at = out.reference_windows.size();
      out.reference_windows.resize(at + static_cast<size_t>(channels) * bins * L);
      pipeline.copyWindow(out.reference_windows.data() + at);
    }
  }, &direction);
  if (out.stamp.empty()) throw std::runtime_error("no sweep of " + bag_path + " passed validation");

  edenet::H5Writer file(out_path);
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
  file.attr("source_bag", bag_path);
  file.attr("direction", options.reverse ? "reverse" : "forward");
  if (options.depth_shifts) file.attr("search_depth_shifts_ns", joined(config.search.depth_shifts_ns));
  if (!shift_ns.empty()) {
    std::vector<float> all;
    for (const auto& v : shifted) all.insert(all.end(), v.begin(), v.end());
    file.dataset("shifted_columns", all,
                 {static_cast<hsize_t>(shift_ns.size()), m, static_cast<hsize_t>(channels), static_cast<hsize_t>(bins)});
    file.attr("depth_shifts_ns", joined(shift_ns));
  }
  file.attr("pose_frame", bag.poseFrame());
  file.attr("sweeps", static_cast<double>(stats.sweeps));
  file.attr("rejected_sweeps", static_cast<double>(stats.rejected));
  file.attr("window_resets", static_cast<double>(stats.resets));
  file.commit();
  std::printf("export_windows: %zu sweeps -> %zu columns (%zu rejected, %zu resets, %zu without pose), "
              "%zu reference windows -> %s\n",
              stats.sweeps, out.stamp.size(), stats.rejected, stats.resets, unposed, out.reference_end.size(),
              out_path.c_str());
  for (const auto& kv : stats.why) std::printf("  %s: %zu\n", kv.first.c_str(), kv.second);
}


}  // namespace edenet::offline
