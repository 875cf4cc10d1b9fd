// build_map: mapping-run bags -> a descriptor map file (issue 5, first version).
//
// Each bag is read directly (no master, no playback); its sweeps go through the scan core
// (the same validation, preprocessing and distance-resampled window as the localizer) and
// the C++ EDENet engine's incremental forward; every --stride-m of travel (measured on the
// poses) the window's descriptor becomes a map entry labelled with the ground-truth / GPS
// pose of its newest column. The map is written atomically with its FLANN index.
// Not yet (issue 5): the validation pass before building, a launch wrapper.
//
// Usage: rosrun edenet_localization build_map --bag run.bag [--bag run2.bag]... --weights W
//          --out map.h5 [--utm-zone 19N] [--stride-m 0.5] [--index-type kdtree|kmeans|linear]
//          [--config config/localizer.yaml] [--set key=value]...
//          [--scan-topic T] [--odom-topic T] [--pose-topic T] [--fix-topic T] [--quiet]
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include "edenet_localization/map/map_file.hpp"
#include "edenet_localization/model/edenet.hpp"
#include "edenet_localization/model/json.hpp"
#include "offline_tool.hpp"

namespace {

using namespace edenet_tools;

struct Args {
  std::vector<std::string> bags;
  std::string weights, out, utm_zone;
  CommonArgs common;
  double stride_m = 0.5;
  std::string index_type = "kdtree";
};

[[noreturn]] void usage(const std::string& error) {
  std::cerr << "build_map: " << error << "\n"
            << "usage: build_map --bag BAG [--bag BAG]... --weights W --out MAP.h5 [--utm-zone 19N]\n"
            << "         [--stride-m M] [--index-type kdtree|kmeans|linear]\n         " << kCommonUsage << "\n";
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
    try {
      if (parseCommonFlag(flag, value, &a.common)) continue;
    } catch (const std::invalid_argument& e) {
      usage(e.what());
    }
    if (flag == "--bag") a.bags.push_back(value());
    else if (flag == "--weights") a.weights = value();
    else if (flag == "--out") a.out = value();
    else if (flag == "--utm-zone") a.utm_zone = value();
    else if (flag == "--stride-m") a.stride_m = std::stod(value());
    else if (flag == "--index-type") a.index_type = value();
    else usage("unknown argument '" + flag + "'");
  }
  if (a.bags.empty() || a.weights.empty() || a.out.empty()) usage("--bag, --weights and --out are required");
  if (!(a.stride_m > 0)) usage("--stride-m must be > 0");
  return a;
}

// "19N" -> zone 19, north. Empty: unknown (then the poses must come from GPS).
bool parseZone(const std::string& text, int* zone, bool* north) {
  if (text.empty()) return false;
  const char hemi = text.back();
  if (hemi != 'N' && hemi != 'S') throw std::runtime_error("--utm-zone '" + text + "': expected e.g. 19N or 33S");
  *zone = std::stoi(text.substr(0, text.size() - 1));
  *north = hemi == 'N';
  if (*zone < 1 || *zone > 60) throw std::runtime_error("--utm-zone '" + text + "': zone must be 1..60");
  return true;
}

// The weights were trained on windows of a given along-track spacing (meta.window_spacing_m);
// a map built with another spacing would describe other ground per window.
void checkSpacing(const edenet::WeightsFile& w, double spacing) {
  const edenet::JsonValue header = edenet::parseJson(w.header_json);
  const edenet::JsonValue* meta = header.find("meta");
  const edenet::JsonValue* trained = meta ? meta->find("window_spacing_m") : nullptr;
  if (trained && trained->isNumber() && std::fabs(trained->number - spacing) > 1e-9) {
    throw std::runtime_error("window_spacing_m = " + std::to_string(spacing) + " but " + w.path +
                             " was trained with window_spacing_m = " + std::to_string(trained->number) +
                             " (pass --set window_spacing_m=" + std::to_string(trained->number) + ")");
  }
}

std::string utcNow() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

int run(const Args& args) {
  const edenet::LocalizerConfig config = loadConfig(args.common);

  const edenet::WeightsFile weights = edenet::readWeightsFile(args.weights);
  checkSpacing(weights, config.window.spacing_m);
  edenet::EngineRequest request;
  request.channels = weights.arch.channels;
  request.depth_bins = config.preprocess.depth_bins;
  request.length = config.window.length;
  request.preprocess = &config.preprocess;  // refused, naming the key, if training used other preprocessing
  edenet::EdenetEngine engine(weights, request);

  edenet::DescriptorMap map;
  map.dim = engine.descriptorDim();
  map.meta.weights_fingerprint = edenet::toHex(weights.fingerprint);
  map.meta.preprocessing = config.preprocess.canonical();
  map.meta.window_length = config.window.length;
  map.meta.window_spacing_m = config.window.spacing_m;
  map.meta.build_time = utcNow();
  map.meta.builder = "edenet_localization build_map 0.1";
  map.meta.index.type = args.index_type;
  const bool zone_given = parseZone(args.utm_zone, &map.meta.utm_zone, &map.meta.northern);
  std::vector<float> descriptor(map.dim);

  for (size_t r = 0; r < args.bags.size(); ++r) {
    const edenet_ros::SurveyTopics& topics = args.common.topics;
    const edenet_ros::SurveyBag bag(args.bags[r], topics);
    if (!bag.hasPoses()) {
      throw std::runtime_error(args.bags[r] + ": no poses (neither " + topics.pose + " nor fixes on " + topics.fix + ")");
    }
    if (bag.utmZone() != 0) {  // poses from GPS: the bag knows its zone
      if (map.meta.utm_zone != 0 && (bag.utmZone() != map.meta.utm_zone || bag.utmNorth() != map.meta.northern)) {
        throw std::runtime_error(args.bags[r] + " lies in UTM zone " + std::to_string(bag.utmZone()) +
                                 ", the map in zone " + std::to_string(map.meta.utm_zone) + ": one zone per map");
      }
      map.meta.utm_zone = bag.utmZone();
      map.meta.northern = bag.utmNorth();
    } else if (!zone_given) {
      throw std::runtime_error(args.bags[r] + ": poses come from " + topics.pose + " (frame '" + bag.poseFrame() +
                               "'), which does not say its UTM zone: pass --utm-zone (e.g. 19N)");
    }
    map.meta.sources.push_back(edenet::toHex(edenet::sha256File(args.bags[r])) + " " + args.bags[r]);
    map.meta.runs.push_back(args.bags[r].substr(args.bags[r].find_last_of('/') + 1));

    edenet::ScanPipeline pipeline(config.preprocess, config.window);
    engine.reset();
    bool have_last = false;
    edenet_ros::TimedPose last;  // pose of the previous entry: entries every stride_m of travel
    size_t entries = 0, unposed = 0;
    const SurveyRunStats stats = pushSurvey(bag, pipeline, "build_map " + map.meta.runs.back(), args.common.quiet,
                                            [&](const edenet::Sweep& sweep, const edenet::PushResult& res) {
      if (res.reset != edenet::ResetReason::kNone) engine.reset();  // the window emptied
      if (sweep.channels != weights.arch.channels) {
        throw std::runtime_error(args.bags[r] + ": sweeps have " + std::to_string(sweep.channels) +
                                 " channels, the weights expect " + std::to_string(weights.arch.channels));
      }
      const edenet::RollingWindow& w = pipeline.window();
      for (int k = res.columns_added; k > 0; --k) {
        const int i = w.size() - k;
        if (!engine.pushColumn(w.column(i), descriptor.data())) continue;
        edenet_ros::TimedPose pose;
        if (!bag.poseAt(w.stamp(i), &pose)) {
          ++unposed;
          continue;
        }
        if (have_last && std::hypot(pose.x - last.x, pose.y - last.y) < args.stride_m - 1e-6) continue;
        map.add(descriptor.data(), pose.x, pose.y, static_cast<float>(pose.yaw), static_cast<uint16_t>(r), w.stamp(i));
        ++entries;
        last = pose;
        have_last = true;
      }
    });
    std::printf("build_map: %s: %zu sweeps -> %zu entries (%zu rejected, %zu resets, %zu windows without a pose)\n",
                args.bags[r].c_str(), stats.sweeps, entries, stats.rejected, stats.resets, unposed);
  }
  if (map.size() == 0) throw std::runtime_error("no map entry: no full window with a pose in any bag");
  const edenet::DescriptorIndex index(map.descriptors.data(), map.size(), map.dim, map.meta.index);
  map.index_blob = index.serialize();
  edenet::writeMapFile(args.out, map);
  std::printf("build_map: %zu entries, %d-dim, UTM zone %d%s, %s index -> %s\n", map.size(), map.dim,
              map.meta.utm_zone, map.meta.northern ? "N" : "S", map.meta.index.type.c_str(), args.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  return runTool("build_map", [&] { return run(args); });
}
