// Extending a map with new runs: the new entries must be comparable with the old ones
// (edenet::mapMismatch, checked before any bag is read), and a bag already in the map
// (same SHA-256) is refused rather than entered twice.
#pragma once

#include <string>

#include "edenet_localization/map/descriptor_map.hpp"

namespace edenet::offline {

/// The existing source line ("<sha256> <path>") with the checksum `sha256_hex`, or empty.
std::string sourceWithChecksum(const edenet::MapMetadata& meta, const std::string& sha256_hex);

}  // namespace edenet::offline
