#include "edenet_localization/offline/map_extension.hpp"

namespace edenet::offline {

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
