#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include "edenet_localization/offline/map_build.hpp"

#include "edenet_localization/localize/compatibility.hpp"
#include "edenet_localization/map/map_file.hpp"
#include "edenet_localization/model/place_describer.hpp"
#include "edenet_localization/offline/bag_validator.hpp"
#include "edenet_localization/offline/map_extension.hpp"

namespace edenet::offline {

namespace {

// "19N" -> zone 19, north. Empty: not given.
edenet::offline::UtmZone parseZone(const std::string& text) {
  edenet::offline::UtmZone z;
  if (text.empty()) return z;
  const char hemi = text.back();
  size_t used = 0;
  try {
    z.zone = std::stoi(text.substr(0, text.size() - 1), &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if ((hemi != 'N' && hemi != 'S') || used == 0 || used != text.size() - 1 || z.zone < 1 || z.zone > 60) {
    throw std::runtime_error("--utm-zone '" + text + "': expected a zone 1..60 and N or S, e.g. 19N or 33S");
  }
  z.north = hemi == 'N';
  return z;
}

std::string utcNow() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string baseName(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

// The validation pass over every bag: prints each report (with --validate-only, or
// unless --quiet). A fatal problem in any bag: false with --validate-only, otherwise
// throws listing each bag's first fatal problem.
bool validateAll(const BuildMapArgs& args, const edenet::offline::ValidationOptions& options) {
  std::string fatal;
  for (const std::string& path : args.bags) {
    const edenet::offline::BagReport report = edenet::offline::validateBag(path, args.common.topics, options);
    if (args.validate_only || !args.common.quiet) std::cout << report.text();
    if (report.fatal()) fatal += "\n  " + report.firstFatal();
    if (!args.validate_only && !report.fatal() && report.pose_source == args.common.topics.pose &&
        args.utm_zone.empty()) {  // found before building, not after the bags before it
      fatal += "\n  bag " + path + ": poses come from " + args.common.topics.pose +
               ", which does not say its UTM zone: pass --utm-zone (e.g. 19N), or --pose-topic '' for GPS";
    }
  }
  if (fatal.empty()) return true;
  if (args.validate_only) return false;
  throw std::runtime_error("validation failed, nothing built:" + fatal);
}

// Entries of one bag, appended to `map` as run `run_id`.
struct Builder {
  const BuildMapArgs& args;
  const edenet::LocalizerConfig& config;
  const edenet::WeightsFile& weights;
  edenet::PlaceDescriber& describer;

  void addRun(const std::string& path, const edenet::offline::UtmZone& zone, bool zone_given, bool reverse,
              edenet::DescriptorMap* map) {
    const edenet::offline::SurveyTopics& topics = args.common.topics;
    const edenet::offline::SurveyBag bag(path, topics, zone);
    if (bag.utmZone() != 0) {  // poses from GPS: projected into `zone`, or the bag's own fixes' zone
      map->meta.utm_zone = bag.utmZone();
      map->meta.northern = bag.utmNorth();
      if (bag.fixesOutsideZone() > 0) {
        std::printf("build_map: %s: %zu fixes lay outside UTM zone %d%s and were projected into it\n", path.c_str(),
                    bag.fixesOutsideZone(), bag.utmZone(), bag.utmNorth() ? "N" : "S");
      }
    } else if (!zone_given) {
      throw std::runtime_error(path + ": poses come from " + topics.pose + " (frame '" + bag.poseFrame() +
                               "'), which does not say its UTM zone: pass --utm-zone (e.g. 19N)");
    }
    const uint16_t run_id = static_cast<uint16_t>(map->meta.runs.size() - 1);
    edenet::Mounting mount;
    const std::string no_mount = bag.mounting(config.output.base_frame, &mount);
    if (!no_mount.empty()) std::fprintf(stderr, "build_map: warning: %s\n", no_mount.c_str());
    const std::string frame = no_mount.empty() && !bag.sensorFrame().empty() ? bag.sensorFrame() : config.output.base_frame;
    if (map->meta.entry_frame.empty()) {
      map->meta.entry_frame = frame;
    } else if (frame != map->meta.entry_frame) {
      std::fprintf(stderr, "build_map: warning: %s: entries are places of %s, the map's so far of %s\n", path.c_str(),
                   frame.c_str(), map->meta.entry_frame.c_str());
    }

    edenet::ScanPipeline pipeline(config.preprocess, config.window);
    describer.reset();
    std::vector<float> descriptor(map->dim);
    bool have_last = false;
    edenet::PlanarPose last;  // pose of the previous entry: entries every stride_m of travel
    size_t entries = 0, unposed = 0;
    SurveyDirection direction;
    direction.reverse = reverse;
    const SurveyRunStats stats = pushSurvey(bag, pipeline, "build_map " + map->meta.runs.back(), args.common.quiet,
                                            [&](const edenet::Sweep& sweep, const edenet::PushResult& res) {
      if (res.reset != edenet::ResetReason::kNone) describer.reset();  // the window emptied
      if (sweep.channels != weights.arch.channels) {  // the validator refuses this first; kept as a guard
        throw std::runtime_error(path + ": sweeps have " + std::to_string(sweep.channels) +
                                 " channels, the weights expect " + std::to_string(weights.arch.channels));
      }
      const edenet::RollingWindow& w = pipeline.window();
      for (int k = res.columns_added; k > 0; --k) {
        const int i = w.size() - k;
        describer.push(w.column(i));
        if (!describer.ready()) continue;
        edenet::PlanarPose pose;
        if (!bag.sensorPoseAt(direction.recorded(w.stamp(i)), mount, &pose)) {
          ++unposed;
          continue;
        }
        if (have_last && std::hypot(pose.x - last.x, pose.y - last.y) < args.stride_m - 1e-6) continue;
        describer.describe(descriptor.data());  // only the windows that become entries
        // The pass's own stamp: a run's entries are ordered by stamp (MapTrack), and a
        // reversed run's order is its drive's, newest recorded first.
        map->add(descriptor.data(), pose.x, pose.y, static_cast<float>(direction.heading(pose.yaw)), run_id,
                 w.stamp(i));
        ++entries;
        last = pose;
        have_last = true;
      }
    }, &direction);
    std::printf("build_map: %s%s: %zu sweeps -> %zu entries (%zu rejected, %zu resets, %zu windows without a pose, "
                "%zu fixes skipped); places of %s (x %.3f y %.3f m, yaw %.3f rad in %s)\n",
                path.c_str(), reverse ? " (reversed)" : "", stats.sweeps, entries, stats.rejected, stats.resets, unposed, bag.fixesSkipped(),
                frame.c_str(), mount.x, mount.y, mount.yaw, config.output.base_frame.c_str());
  }
};

}  // namespace

int buildMap(const BuildMapArgs& args) {
  const edenet::LocalizerConfig config = loadConfig(args.common);
  edenet::offline::ValidationOptions options;
  options.max_scan_gap_s = args.max_scan_gap_s >= 0 ? args.max_scan_gap_s : config.window.max_gap_s;
  options.max_fix_gap_s = args.max_fix_gap_s;
  options.need_odometry = config.window.spacing_m > 0;
  // Without --weights, --validate-only checks the bags alone (no channel count to compare).
  if (args.validate_only && args.common.weights.empty()) return validateAll(args, options) ? 0 : 1;

  // --weights, else the configuration's (loadConfig applied --weights as the weights key).
  const edenet::WeightsFile weights = edenet::readWeightsFile(config.weights);
  options.expected_channels = weights.arch.channels;
  if (args.validate_only) return validateAll(args, options) ? 0 : 1;

  // The localizer's describer with one view: map entries are the windows as recorded.
  edenet::PlaceDescriber describer(weights, edenet::engineRequest(config, weights), config.descriptor, {0.0});

  // What this build would write: compared with the map being extended, if any.
  edenet::MapMetadata build = edenet::mapSettings(config, weights);
  const edenet::offline::UtmZone given = parseZone(args.utm_zone);
  build.utm_zone = given.zone;
  build.northern = given.north;

  edenet::DescriptorMap map;
  if (!args.extend.empty()) {
    map = edenet::readMapFile(args.extend);  // verified: version, sizes, checksum
    const std::string why = edenet::mapMismatch(map.meta, map.dim, build, describer.dim(), "this build");
    if (!why.empty()) throw std::runtime_error("cannot extend map " + args.extend + ": " + why);
  } else {
    map.dim = describer.dim();
    map.meta = build;
  }
  map.meta.index = indexConfig(args.extend.empty() ? edenet::IndexConfig{} : map.meta.index, args.index_flags);
  map.meta.build_time = utcNow();
  map.meta.builder = "edenet_localization build_map 0.2";
  const size_t old_entries = map.size();

  // Checksums first: a bag already in the map (or given twice) is refused before any building.
  std::vector<std::string> checksums;
  for (const std::string& path : args.bags) {
    const std::string sha = edenet::toHex(edenet::sha256File(path));
    std::string already = sourceWithChecksum(map.meta, sha);
    for (size_t j = 0; j < checksums.size() && already.empty(); ++j) {
      if (checksums[j] == sha) already = sha + " " + args.bags[j];
    }
    if (!already.empty()) throw std::runtime_error("bag " + path + " is already in the map (source " + already + ")");
    checksums.push_back(sha);
  }
  const size_t passes = args.both_directions ? 2 : 1;
  if (map.meta.runs.size() + passes * args.bags.size() > 65536) throw std::runtime_error("more than 65536 runs in one map");

  validateAll(args, options);  // throws on a fatal problem in any bag

  Builder builder{args, config, weights, describer};
  for (size_t r = 0; r < args.bags.size(); ++r) {
    map.meta.sources.push_back(checksums[r] + " " + args.bags[r]);
    map.meta.runs.push_back(baseName(args.bags[r]));
    const edenet::offline::UtmZone zone{map.meta.utm_zone, map.meta.northern};  // zone 0 until a bag fixes it
    builder.addRun(args.bags[r], zone, given.zone != 0, false, &map);
    if (args.both_directions) {
      map.meta.runs.push_back(baseName(args.bags[r]) + " reversed");
      builder.addRun(args.bags[r], {map.meta.utm_zone, map.meta.northern}, given.zone != 0, true, &map);
    }
  }
  if (map.size() == old_entries) throw std::runtime_error("no map entry: no full window with a pose in any bag");
  const edenet::DescriptorIndex index(map.descriptorData(), map.size(), map.dim, map.meta.index);
  map.index_blob = index.serialize();
  edenet::writeMapFile(args.out, map);
  std::printf("build_map: %zu entries (%zu new) in %zu runs, %d-dim, UTM zone %d%s, %s index -> %s\n", map.size(),
              map.size() - old_entries, map.meta.runs.size(), map.dim, map.meta.utm_zone, map.meta.northern ? "N" : "S",
              map.meta.index.type.c_str(), args.out.c_str());
  return 0;
}

}  // namespace edenet::offline
