// The map builder (build_map): mapping-run bags -> a map file. See src/tools/build_map.cpp
// for what it does; this is its body, a function so that tools and tests can call it.
#pragma once

#include "edenet_localization/offline/build_map_args.hpp"

namespace edenet::offline {

/// Validates every bag, builds (or extends) the map and writes it atomically; with
/// --validate-only only prints the reports. Returns the exit code (0, or 1 when a
/// validation found a fatal problem); throws naming the bag and the fault otherwise.
int buildMap(const BuildMapArgs& args);

}  // namespace edenet::offline
