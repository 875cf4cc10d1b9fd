// Command line of gpr_simulate: flags -> world and run configuration (no ROS).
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

/// Parses argv; on error or --help returns false with the message / usage in *message.
bool parseSimArgs(int argc, char** argv, SimArgs* out, std::string* message);
/// Every setting as "key: value" lines (written to /sim/info, yaml-readable).
std::string describe(const SimArgs& args, int utm_zone, bool north, double speed_mps);

}  // namespace edenet::offline
