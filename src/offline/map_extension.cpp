#include "edenet_localization/offline/map_extension.hpp"

#include <sstream>

namespace edenet::offline {

namespace {
std::string zoneText(int zone, bool north) { return std::to_string(zone) + (north ? "N" : "S"); }
}  // namespace

std::string extensionMismatch(const edenet::MapMetadata& existing, int existing_dim, const edenet::MapMetadata& build,
                              int dim) {
  std::ostringstream s;
  s.precision(10);  // enough to tell settings apart, short enough to read
  if (existing.weights_fingerprint != build.weights_fingerprint) {
    s << "weights fingerprint: the map was built with " << existing.weights_fingerprint << ", these weights are "
      << build.weights_fingerprint;
  } else if (existing.preprocessing != build.preprocessing) {
    s << "preprocessing: the map has '" << existing.preprocessing << "', this build '" << build.preprocessing << "'";
  } else if (existing.window_length != build.window_length) {
    s << "window_length: the map has " << existing.window_length << ", this build " << build.window_length;
  } else if (existing.window_spacing_m != build.window_spacing_m) {
    s << "window_spacing_m: the map has " << existing.window_spacing_m << ", this build " << build.window_spacing_m;
  } else if (existing_dim != dim) {
    s << "descriptor dimension: the map has " << existing_dim << ", the engine produces " << dim;
  } else if (build.utm_zone != 0 && (existing.utm_zone != build.utm_zone || existing.northern != build.northern)) {
    s << "UTM zone: the map is in zone " << zoneText(existing.utm_zone, existing.northern) << ", --utm-zone says "
      << zoneText(build.utm_zone, build.northern);
  }
  return s.str();
}

std::string sourceWithChecksum(const edenet::MapMetadata& meta, const std::string& sha256_hex) {
  for (const std::string& line : meta.sources) {
    if (line.compare(0, sha256_hex.size(), sha256_hex) == 0 && line.size() > sha256_hex.size() &&
        line[sha256_hex.size()] == ' ') {
      return line;
    }
  }
  return "";
}

}  // namespace edenet::offline
