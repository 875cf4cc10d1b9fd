// build_map: mapping-run bags -> a descriptor map file (edenet::offline::buildMap).
//
// Every bag is validated first (one pass over its topics; a fatal problem in any bag
// stops the build before anything is computed). Each bag is then read directly (no
// master, no playback); its sweeps go through the scan core (the same validation,
// preprocessing and distance-resampled window as the localizer) and the C++ EDENet
// engine's incremental forward; every --stride of travel (measured on the poses) the
// window's descriptor becomes a map entry labelled with the ground-truth / GPS pose of its
// newest column. GPS fixes are projected into the map's one UTM zone (--utm-zone, else the
// zone of the first GPS bag; with --extend the map's own). --extend appends the bags as new
// runs to an existing map, keeping its entries as they are. The map is written atomically
// with its FLANN index.
//
// Usage: see kBuildMapUsage (build_map_args.hpp) or `build_map --help`.
#include "edenet_localization/offline/map_build.hpp"

int main(int argc, char** argv) {
  const edenet::offline::BuildMapArgs args = edenet::offline::parseBuildMapArgs(argc, argv);
  return edenet::offline::runTool("build_map", [&] { return edenet::offline::buildMap(args); });
}
