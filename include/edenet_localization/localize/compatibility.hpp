// Whether weights, a configuration and a map belong together: one check for the localizer
// (node and localize_bag), the map builder (a new map and one it extends) and the window
// export. A map is only comparable with a query when both went through the same weights,
// preprocessing and window; each mismatch is named with both values.
#pragma once

#include <string>

#include "edenet_localization/localize/localizer_config.hpp"
#include "edenet_localization/map/descriptor_map.hpp"
#include "edenet_localization/model/edenet.hpp"
#include "edenet_localization/model/weights_file.hpp"

namespace edenet {

/// The engine request for `weights` under `config`. Throws WeightsFileError when the
/// weights were trained with another window spacing; the engine itself refuses other
/// preprocessing, naming the key.
EngineRequest engineRequest(const LocalizerConfig& config, const WeightsFile& weights);

/// What a map built from `weights` under `config` records: the weights' fingerprint, the
/// preprocessing and the window (the UTM zone is the caller's).
MapMetadata mapSettings(const LocalizerConfig& config, const WeightsFile& weights);

/// Why a map with `map` settings and `map_dim`-dimensional descriptors cannot be used
/// with `expected` and `dim` (`user`: who expects them, e.g. "this build"); empty when it
/// can. expected.utm_zone 0: any zone (otherwise the build's --utm-zone).
std::string mapMismatch(const MapMetadata& map, int map_dim, const MapMetadata& expected, int dim,
                        const std::string& user);

}  // namespace edenet
