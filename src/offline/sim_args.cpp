#include "edenet_localization/offline/sim_args.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "edenet_localization/offline/tool_options.hpp"

namespace edenet::offline {

namespace {

// Each valid range, checked after parsing: "--speed 50: must be in [0, 40)".
void check(const ToolOptions& options, const char* flag, double v, bool ok, const char* allowed) {
  if (!ok) {
    std::ostringstream o;
    o << flag << " " << v << ": must be " << allowed;
    options.fail(o.str());
  }
}

}  // namespace

SimArgs parseSimArgs(int argc, char** argv) {
  SimArgs a;
  edenet::sim::MotionConfig& m = a.run.motion;
  // Seeds are read signed so that a negative one is refused, not wrapped around.
  long long world_seed = static_cast<long long>(a.world.seed), run_seed = static_cast<long long>(a.run.run_seed);
  std::string lane, mount;
  bool no_noise = false;
  ToolOptions options("gpr_simulate", "--out FILE.bag [options]   (or --live instead of --out)",
                      "one survey run over a simulated world -> a rosbag (same flags: the same bytes), or live topics");
  options.add()
      ("out", po::value(&a.out)->value_name("FILE.bag"), "the bag to write (atomically)")
      ("live", po::bool_switch(&a.live), "publish at the real rate instead of writing a bag")
      ("world-seed", withDefault(&world_seed, "N"), "the world: route, soil, scatterers")
      ("route-length", withDefault(&a.world.route_length_m, "M"), "route length of the world, m (>= 200)")
      ("run-seed", withDefault(&run_seed, "N"), "per-run variation: noise, speed, wander")
      ("sensor", withDefault(&a.run.sensor, "NAME"), "grounded | cmu")
      ("condition", withDefault(&a.run.condition, "NAME"), "sunny | rainy | snowy")
      ("gps", withDefault(&a.run.gps, "NAME"), "rtk | consumer")
      ("lane-offset", withDefault(&m.lane_offset_m, "M"), "mean lateral offset from the lane centre, left +")
      ("lane", po::value(&lane)->value_name("PRESET"), "the lane offset by name: centre (0) | offset (0.3 m) | multilane (3.5 m)")
      ("speed", withDefault(&m.speed_mps, "MPS"), "mean speed, m/s; 0: the sensor's default (8 / 0.8)")
      ("speed-variation", withDefault(&m.speed_variation, "F"), "relative std of the speed changes")
      ("start", withDefault(&m.start_m, "M"), "arc length of the start (+-5 m jitter)")
      ("length", withDefault(&m.length_m, "M"), "distance driven, m")
      ("reverse", po::bool_switch(&m.reverse), "drive the stretch [start, start + length] the other way (from its end back to its start; same lane offset)")
      ("epoch", withDefault(&a.run.epoch_s, "S"), "stamp of the first sweep, s")
      ("mount", po::value(&mount)->value_name("X,Y[,YAW]"), "the array's place on the vehicle (m, m, rad; x forward, y left): truth, GPS and odometry are the vehicle's, /tf_static says where the array is")
      ("no-noise", po::bool_switch(&no_noise), "no thermal noise, interference, ringing, drops, spikes")
      ("world-csv", po::value(&a.world_csv)->value_name("FILE"), "also write the world (route vertices, scatterers; UTM + lat/lon)");
  options.addQuiet(&a.quiet);
  const po::variables_map given = options.parse(argc, argv);

  if (!a.live && a.out.empty()) options.fail("--out is required (or --live)");
  check(options, "--world-seed", static_cast<double>(world_seed), world_seed >= 0, ">= 0");
  check(options, "--run-seed", static_cast<double>(run_seed), run_seed >= 0, ">= 0");
  a.world.seed = static_cast<uint64_t>(world_seed);
  a.run.run_seed = static_cast<uint64_t>(run_seed);
  check(options, "--route-length", a.world.route_length_m, a.world.route_length_m >= 200, ">= 200");
  check(options, "--lane-offset", m.lane_offset_m, m.lane_offset_m > -6 && m.lane_offset_m < 6, "in (-6, 6)");
  check(options, "--speed", m.speed_mps, m.speed_mps >= 0 && m.speed_mps < 40, "in [0, 40)");
  check(options, "--speed-variation", m.speed_variation, m.speed_variation >= 0 && m.speed_variation < 0.7, "in [0, 0.7)");
  check(options, "--start", m.start_m, m.start_m >= 0, ">= 0");
  check(options, "--length", m.length_m, m.length_m > 0, "> 0");
  check(options, "--epoch", a.run.epoch_s, a.run.epoch_s > 0, "> 0");
  if (!lane.empty()) {
    static const std::map<std::string, double> kLanes{{"centre", 0.0}, {"center", 0.0}, {"offset", 0.3}, {"multilane", 3.5}};
    if (kLanes.count(lane) == 0) options.fail("--lane '" + lane + "': allowed centre | offset | multilane");
    if (!given["lane-offset"].defaulted()) options.fail("--lane and --lane-offset both set the lane offset: give one");
    m.lane_offset_m = kLanes.at(lane);
  }
  if (!mount.empty()) {
    std::istringstream in(mount);
    double v[3] = {0.0, 0.0, 0.0};
    char comma = ',';
    int n = 0;
    while (n < 3 && in >> v[n]) {
      ++n;
      if (!(in >> comma)) break;
      if (comma != ',') n = 0;
    }
    const bool ended = (in >> std::ws).eof();
    if (n < 2 || !ended || comma != ',' || !(std::fabs(v[0]) <= 10 && std::fabs(v[1]) <= 10 && std::fabs(v[2]) <= M_PI)) {
      options.fail("--mount '" + mount + "': expected X,Y or X,Y,YAW (|x|, |y| <= 10 m, |yaw| <= pi)");
    }
    a.run.mount = {v[0], v[1], v[2]};
  }
  if (no_noise) a.run.noise = edenet::sim::NoiseRates::none();
  edenet::sim::SensorConfig s;
  edenet::sim::Condition c;
  edenet::sim::GpsModel g;
  const std::string err = edenet::sim::resolvePresets(a.run, &s, &c, &g);  // "sensor = 'x': allowed ..."
  if (!err.empty()) options.fail("--" + err);
  return a;
}

std::string describe(const SimArgs& a, int zone, bool north, double speed_mps) {
  std::ostringstream o;
  o.precision(17);
  o << "simulator: edenet gpr_simulate v1\n"
    << "world_seed: " << a.world.seed << "\nroute_length_m: " << a.world.route_length_m
    << "\nutm_zone: " << zone << "\nutm_hemisphere: " << (north ? "N" : "S")
    << "\nrun_seed: " << a.run.run_seed << "\nsensor: " << a.run.sensor << "\ncondition: " << a.run.condition
    << "\ngps: " << a.run.gps << "\nlane_offset_m: " << a.run.motion.lane_offset_m
    << "\nspeed_mps: " << speed_mps << "\nspeed_variation: " << a.run.motion.speed_variation
    << "\nstart_m: " << a.run.motion.start_m << "\nlength_m: " << a.run.motion.length_m
    << (a.run.motion.reverse ? "\ndirection: reverse" : "")
    << "\nepoch_s: " << a.run.epoch_s << "\nnoise: " << (a.run.noise.thermal ? "on" : "off")
    << "\nframe_gpr: " << a.frame_id << "\nframe_ground_truth: utm"
    << "\nmount: [" << a.run.mount.x << ", " << a.run.mount.y << ", " << a.run.mount.yaw << "]\n";
  return o.str();
}

}  // namespace edenet::offline
