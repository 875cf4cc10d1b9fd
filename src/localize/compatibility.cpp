#include "edenet_localization/localize/compatibility.hpp"

#include <sstream>

namespace edenet {

namespace {
std::string zoneText(int zone, bool north) { return std::to_string(zone) + (north ? "N" : "S"); }
}  // namespace

EngineRequest engineRequest(const LocalizerConfig& config, const WeightsFile& weights) {
  checkTrainedSpacing(weights, config.window.spacing_m);
  EngineRequest r;
  r.channels = weights.arch.channels;
  r.depth_bins = config.preprocess.depth_bins;
  r.length = config.window.length;
  r.preprocess = &config.preprocess;  // refused, naming the key, if training used other preprocessing
  return r;
}

MapMetadata mapSettings(const LocalizerConfig& config, const WeightsFile& weights) {
  MapMetadata m;
  m.weights_fingerprint = toHex(weights.fingerprint);
  m.preprocessing = config.preprocess.canonical();
  m.descriptor = config.descriptor.canonical(config.preprocess.depth_bins, config.window.length);
  m.window_length = config.window.length;
  m.window_spacing_m = config.window.spacing_m;
  m.utm_zone = 0;
  return m;
}

std::string mapMismatch(const MapMetadata& map, int map_dim, const MapMetadata& expected, int dim,
                        const std::string& user) {
  std::ostringstream s;
  s.precision(10);  // enough to tell settings apart, short enough to read
  if (map.weights_fingerprint != expected.weights_fingerprint) {
    s << "weights fingerprint: the map was built with " << map.weights_fingerprint << ", these weights are "
      << expected.weights_fingerprint << " (rebuild the map with these weights)";
  } else if (map.preprocessing != expected.preprocessing) {
    s << "preprocessing: " << canonicalDifferences(map.preprocessing, expected.preprocessing, "the map", user);
  } else if (map.descriptor != expected.descriptor) {
    s << "descriptor: the map has '" << map.descriptor << "', " << user << " '" << expected.descriptor
      << "' (descriptor_dec_weight)";
  } else if (map.window_length != expected.window_length) {
    s << "window_length: the map has " << map.window_length << ", " << user << " " << expected.window_length;
  } else if (map.window_spacing_m != expected.window_spacing_m) {
    s << "window_spacing_m: the map has " << map.window_spacing_m << ", " << user << " " << expected.window_spacing_m;
  } else if (map_dim != dim) {
    s << "descriptor dimension: the map has " << map_dim << ", the engine produces " << dim;
  } else if (expected.utm_zone != 0 && (map.utm_zone != expected.utm_zone || map.northern != expected.northern)) {
    s << "UTM zone: the map is in zone " << zoneText(map.utm_zone, map.northern) << ", --utm-zone says "
      << zoneText(expected.utm_zone, expected.northern);
  }
  return s.str();
}

}  // namespace edenet
