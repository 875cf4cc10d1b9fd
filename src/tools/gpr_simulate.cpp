// gpr_simulate: one survey run over a simulated world, written as a rosbag (default) or
// published live at the real rate (--live). Same flags -> byte-identical bag.
// Flags: gpr_simulate --help; physics and presets: docs/simulator.md.
#include <ros/ros.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "edenet_localization/util/progress.hpp"
#include "edenet_localization/sim/run.hpp"
#include "edenet_localization/offline/sim_args.hpp"
#include "edenet_localization/offline/sim_bag_writer.hpp"

int main(int argc, char** argv) {
  // roslaunch appends __name:= / __log:= (and remaps): parsing skips them, ros::init takes them.
  const edenet::offline::SimArgs args = edenet::offline::parseSimArgs(argc, argv);
  try {
    if (args.live) ros::init(argc, argv, "gpr_simulate");
    else ros::Time::init();  // bags are stamped from the simulation clock only
    const edenet::sim::World world(args.world);
    if (!args.world_csv.empty()) edenet::offline::writeWorldCsv(world, args.world_csv);
    edenet::sim::RunSimulator sim(world, args.run);
    edenet::offline::SimTopics topics;
    topics.gpr_frame = args.frame_id;
    topics.mount = args.run.mount;
    auto sink = args.live ? edenet::offline::makeLiveSink(topics) : edenet::offline::makeBagSink(args.out, topics);
    sink->info(args.run.epoch_s, edenet::offline::describe(args, world.utmZone(), world.utmNorth(), sim.config().motion.speed_mps));
    edenet::ProgressBar progress("gpr_simulate", "m", !args.quiet);
    const double s0 = sim.motion().startS(), span = std::max(1e-9, sim.motion().endS() - s0);
    edenet::sim::SimStep step;
    int n = 0, dropped = 0;
    while (sim.next(&step)) {
      sink->step(step);
      dropped += step.dropped;
      ++n;
      progress.update(static_cast<size_t>(step.truth.s - s0), static_cast<size_t>(span));
      if (args.live && !ros::ok()) break;
    }
    sink->finish();
    progress.finish(static_cast<size_t>(span));
    if (!args.quiet)
      std::fprintf(stderr, "%d sweeps (%d dropped), %.1f m, UTM zone %d%s%s%s\n", n, dropped,
                   sim.motion().endS() - sim.motion().startS(), world.utmZone(), world.utmNorth() ? "N" : "S",
                   args.live ? "" : " -> ", args.live ? "" : args.out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gpr_simulate: %s\n", e.what());
    return 1;
  }
  return 0;
}
