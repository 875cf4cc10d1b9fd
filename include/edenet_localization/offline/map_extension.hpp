// Extending a map with new runs: the new entries must be comparable with the old ones
// (same weights, preprocessing, window, descriptor size, UTM zone), so the map's
// settings are checked against the build's before any bag is read, and a bag already in
// the map (same SHA-256) is refused rather than entered twice.
#pragma once

#include <string>

#include "edenet_localization/map/descriptor_map.hpp"

namespace edenet::offline {

/// Why `existing` (`existing_dim`-dimensional) cannot take entries built with `build`
/// (`dim`-dimensional); empty when it can. build.utm_zone 0 means "not fixed by the
/// build" (then the existing zone is taken). Names the setting and both values.
std::string extensionMismatch(const edenet::MapMetadata& existing, int existing_dim, const edenet::MapMetadata& build,
                              int dim);

/// The existing source line ("<sha256> <path>") with the checksum `sha256_hex`, or empty.
std::string sourceWithChecksum(const edenet::MapMetadata& meta, const std::string& sha256_hex);

}  // namespace edenet::offline
