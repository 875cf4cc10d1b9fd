// The online localizer's per-sweep cost (target p99 <= 2 ms with a 1M-entry map): preprocess + incremental
// EDENet + map search + filter, on one core, for every sweep of a real query bag
// (simulator, rainy, 126 Hz) — first against its real 576-entry map, then against the
// same map padded to 1M entries with synthetic distractor runs (random walks on the
// unit sphere, like a map's descriptors, far away in UTM), so the whole-map FLANN
// searches run over 1M entries while the filter still has the true road to track.
// Prints per-sweep p50 / p90 / p99 / max, the share of sweeps with a whole-map search,
// and the localization quality in both cases (distractors must not steal the fix).
// Then the fused descriptor (descriptor_dec_weight: EDENet and DEC, 456 floats per entry
// instead of 256) against its own map of the same run, padded alike, beside the same
// run's EDENet-alone replay (a cost comparison: the fused replay keeps EDENet's filter
// scales, so its localization figures say nothing about the fusion). And the channel shift
// search (search_channel_shifts, off by default) beside the same replay: its cost.
// Usage: bench_localizer [--map MAP.h5] [--bag QUERY.bag] [--entries N]
//                        [--fused-map MAP.h5 --dec-weight W] [--channel-shifts "1 -1"]
//   (defaults: the rostest data in <build>/test_data, made by the tests target; its fused
//   map has weight 0.8)
#include <algorithm>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "edenet_localization/core/flat_yaml.hpp"
#include "edenet_localization/localize/localizer.hpp"
#include "edenet_localization/map/map_file.hpp"
#include "edenet_localization/offline/survey_bag.hpp"
#include "padded_map.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// Thread CPU time: unlike wall time it excludes the time this thread was preempted, so
// it measures the work even while other processes load the machine.
double cpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Result {
  std::vector<double> ms, cpu_ms;
  std::vector<double> global_ms, local_ms;  // the sweeps with an output, by the search they ran
  size_t outputs = 0, tracking = 0, within2 = 0;
  uint64_t global = 0;
};

double pct(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[static_cast<size_t>(std::min<double>(v.size() - 1, p / 100.0 * (v.size() - 1)))];
}

Result replay(const edenet::LocalizerConfig& config, const edenet::WeightsFile& weights, edenet::DescriptorMap map,
              const edenet::offline::SurveyBag& bag) {
  edenet::Localizer localizer(config, weights, std::move(map));
  Result r;
  edenet::LocalizerOutput out;
  bag.forEachSweep([&](const edenet::Sweep& sweep) {
    double distance = NAN;
    if (!bag.distanceAt(sweep.stamp, &distance)) distance = NAN;
    bool produced = false;
    const auto t0 = Clock::now();
    const double c0 = cpuMs();
    localizer.push(sweep, distance, &out, &produced);
    r.cpu_ms.push_back(cpuMs() - c0);
    r.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (produced) {
      ++r.outputs;
      (out.global_search ? r.global_ms : r.local_ms).push_back(r.ms.back());
      edenet::PlanarPose truth;
      if (out.estimate.status == edenet::FilterStatus::kTracking) ++r.tracking;
      if (bag.poseAt(out.stamp, &truth) &&
          std::hypot(out.estimate.easting - truth.x, out.estimate.northing - truth.y) <= 2.0) {
        ++r.within2;
      }
    }
    return true;
  });
  r.global = localizer.globalSearches();
  return r;
}

void print(const char* label, size_t entries, const Result& r) {
  std::printf("%-20s %7zu entries: per sweep wall p50 %.3f p99 %.3f max %.2f ms | CPU p50 %.3f p99 %.3f max %.2f ms;"
              " %zu outputs, %.1f%% tracking, %.1f%% within 2 m; whole-map searches %.1f%% of sweeps\n",
              label, entries, pct(r.ms, 50), pct(r.ms, 99), pct(r.ms, 100), pct(r.cpu_ms, 50), pct(r.cpu_ms, 99),
              pct(r.cpu_ms, 100), r.outputs,
              100.0 * r.tracking / std::max<size_t>(1, r.outputs), 100.0 * r.within2 / std::max<size_t>(1, r.outputs),
              100.0 * r.global / std::max<size_t>(1, r.ms.size()));
  std::printf("%-20s   sweeps searching near the hypotheses: wall p50 %.3f p99 %.3f ms; the whole map: p50 %.3f"
              " p99 %.3f ms\n", "", pct(r.local_ms, 50), pct(r.local_ms, 99), pct(r.global_ms, 50), pct(r.global_ms, 99));
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = EDENET_TEST_DATA;
  std::string map_path = data + "/map.h5", bag_path = data + "/query_rainy.bag", fused_path = data + "/map_fused.h5";
  size_t entries = 1000000;
  double dec_weight = 0.8;
  std::string channel_shifts = "1 -1";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--map") map_path = argv[i + 1];
    else if (a == "--bag") bag_path = argv[i + 1];
    else if (a == "--entries") entries = std::stoul(argv[i + 1]);
    else if (a == "--fused-map") fused_path = argv[i + 1];
    else if (a == "--dec-weight") dec_weight = std::stod(argv[i + 1]);
    else if (a == "--channel-shifts") channel_shifts = argv[i + 1];
  }
  try {
    const edenet::FlatYaml yaml = edenet::FlatYaml::load(std::string(EDENET_SOURCE_DIR) + "/config/localizer.yaml");
    edenet::ParamReader params(yaml);
    edenet::LocalizerConfig config = edenet::readLocalizerConfig(params);
    config.weights = std::string(EDENET_SOURCE_DIR) + "/config/weights/edenet_grounded_v2.edenet";
    config.map = map_path;
    const edenet::LocalizerModel model = edenet::loadLocalizerModel(config);
    const edenet::offline::SurveyBag bag(bag_path, edenet::offline::SurveyTopics{}, {model.map.meta.utm_zone, model.map.meta.northern});
    std::printf("bench_localizer: %s (%zu sweeps) against %s, one core\n", bag_path.c_str(), bag.scanCount(),
                map_path.c_str());
    const Result small = replay(config, model.weights, model.map, bag);
    print("real map", model.map.size(), small);
    edenet::DescriptorMap big = model.map;
    const auto t0 = Clock::now();
    edenet::bench::padMap(&big, entries, 7);
    const size_t big_size = big.size();
    std::printf("  (padded to %zu entries in %.1f s; the index is built inside the Localizer)\n", big_size,
                std::chrono::duration<double>(Clock::now() - t0).count());
    const Result large = replay(config, model.weights, big, bag);
    print("with 1M distractors", big_size, large);
    if (!channel_shifts.empty() && config.search.channel_shifts.empty()) {
      edenet::LocalizerConfig shifted = config;
      shifted.search.channel_shifts = edenet::parseChannelShifts(channel_shifts, model.weights.arch.channels - 1);
      const Result c = replay(shifted, model.weights, big, bag);
      print("1M, channel shifts too", big_size, c);
      std::printf("channel shifts '%s' beside the depth shifts (1M map): p50 %.2fx, p99 wall %.2fx, CPU %.2fx; "
                  "target p99 <= 2 ms: wall %s, CPU %s\n",
                  channel_shifts.c_str(), pct(c.ms, 50) / pct(large.ms, 50), pct(c.ms, 99) / pct(large.ms, 99),
                  pct(c.cpu_ms, 99) / pct(large.cpu_ms, 99), pct(c.ms, 99) <= 2.0 ? "met" : "MISSED",
                  pct(c.cpu_ms, 99) <= 2.0 ? "met" : "MISSED");
    }
    if (config.search.depth_shifts_ns.size() > 1) {
      // The baseline of the depth shift search: one engine, the window as it is.
      edenet::LocalizerConfig single = config;
      single.search.depth_shifts_ns = {0.0};
      const Result one = replay(single, model.weights, std::move(big), bag);
      print("1M, one depth shift (0)", big_size, one);
      std::printf("depth shifts %zu vs 1 (1M map): p50 %.2fx, p99 wall %.2fx, CPU %.2fx\n",
                  config.search.depth_shifts_ns.size(), pct(large.ms, 50) / pct(one.ms, 50),
                  pct(large.ms, 99) / pct(one.ms, 99), pct(large.cpu_ms, 99) / pct(one.cpu_ms, 99));
    }
    std::printf("p99 ratio (1M / real map): wall %.2fx, CPU %.2fx; target p99 <= 2 ms: wall %s, CPU %s"
                " (load average now: wall time includes preemption by other processes)\n",
                pct(large.ms, 99) / pct(small.ms, 99), pct(large.cpu_ms, 99) / pct(small.cpu_ms, 99),
                pct(large.ms, 99) <= 2.0 ? "met" : "MISSED", pct(large.cpu_ms, 99) <= 2.0 ? "met" : "MISSED");
    if (!fused_path.empty()) {
      edenet::LocalizerConfig fused = config;
      fused.descriptor.dec_weight = dec_weight;
      fused.map = fused_path;
      const edenet::LocalizerModel fused_model = edenet::loadLocalizerModel(fused);
      edenet::DescriptorMap fused_big = fused_model.map;
      edenet::bench::padMap(&fused_big, entries, 7);
      const size_t fused_size = fused_big.size();
      const Result f = replay(fused, fused_model.weights, std::move(fused_big), bag);
      print("1M, fused with DEC", fused_size, f);
      std::printf("fused (w %g, %d floats) vs EDENet alone (%d), 1M map: p50 %.2fx, p99 wall %.2fx, CPU %.2fx; "
                  "target p99 <= 2 ms: wall %s, CPU %s\n",
                  dec_weight, fused_model.map.dim, model.map.dim, pct(f.ms, 50) / pct(large.ms, 50),
                  pct(f.ms, 99) / pct(large.ms, 99), pct(f.cpu_ms, 99) / pct(large.cpu_ms, 99),
                  pct(f.ms, 99) <= 2.0 ? "met" : "MISSED", pct(f.cpu_ms, 99) <= 2.0 ? "met" : "MISSED");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_localizer: %s\n", e.what());
    return 1;
  }
  return 0;
}
