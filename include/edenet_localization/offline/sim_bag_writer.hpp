// Where a simulated run goes: a rosbag (written atomically: a temporary file beside the
// target, renamed when complete) or live topics at the real rate. Everything is stamped
// from the simulation clock; a bag never sees wall time, so the same run gives the same
// bytes.
#pragma once

#include <memory>
#include <string>

#include "edenet_localization/core/mounting.hpp"
#include "edenet_localization/sim/run.hpp"
#include "edenet_localization/sim/world.hpp"

namespace edenet::offline {

/// Topic names and frames of the simulator's output (one source for bag and live).
struct SimTopics {
  std::string scan = "/gpr/scan", fix = "/gps/fix", odom = "/odom", truth = "/ground_truth/pose", info = "/sim/info",
              tf_static = "/tf_static";  ///< base_frame -> gpr_frame: the array's mounting
  std::string gpr_frame = "gpr_array", gps_frame = "gps", odom_frame = "odom", base_frame = "base_link",
              utm_frame = "utm";
  edenet::Mounting mount;  ///< published on tf_static (the run's RunConfig::mount)
};

class SimSink {
 public:
  virtual ~SimSink() = default;
  /// Writes the run description and the array's mounting once, before the first step.
  virtual void info(double stamp, const std::string& yaml) = 0;
  /// Writes one step: ground truth, the sweep unless dropped, GPS fixes, odometry.
  virtual void step(const edenet::sim::SimStep& step) = 0;
  /// Completes the output (bag: close and rename). Throws on failure.
  virtual void finish() = 0;
};

/// Bag at `path` (temporary `path.tmp-XXXXXX` until finish()).
std::unique_ptr<SimSink> makeBagSink(const std::string& path, const SimTopics& topics);
/// Live publishers; each step is published when the wall clock reaches its time.
std::unique_ptr<SimSink> makeLiveSink(const SimTopics& topics);

/// The world as CSV (one row per route vertex and per scatterer, lat/lon beside UTM), for
/// maps and checks; written atomically.
void writeWorldCsv(const edenet::sim::World& world, const std::string& path);

}  // namespace edenet::offline
