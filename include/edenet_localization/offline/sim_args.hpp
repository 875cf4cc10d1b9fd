// Command line of gpr_simulate: flags -> world and run configuration.
#pragma once

#include <string>

#include "edenet_localization/sim/run.hpp"
#include "edenet_localization/sim/world.hpp"

namespace edenet::offline {

struct SimArgs {
  edenet::sim::WorldConfig world;
  edenet::sim::RunConfig run;
  std::string out;            ///< bag path (bag mode)
  std::string world_csv;      ///< if set: the world's route and scatterers as CSV
  bool live = false;          ///< publish at the real rate instead of writing a bag
  bool quiet = false;         ///< no progress bar
  std::string frame_id = "gpr_array";
};

/// Parses argv (ToolOptions: --help prints the usage and exits 0, a bad or missing argument
/// prints it with the usage and exits 2).
SimArgs parseSimArgs(int argc, char** argv);
/// Every setting as "key: value" lines (written to /sim/info, yaml-readable).
std::string describe(const SimArgs& args, int utm_zone, bool north, double speed_mps);

}  // namespace edenet::offline
