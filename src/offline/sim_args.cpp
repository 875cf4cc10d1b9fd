#include "edenet_localization/offline/sim_args.hpp"

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <map>
#include <sstream>

namespace edenet::offline {

namespace {

const char* kUsage =
    "usage: gpr_simulate --out FILE.bag [options]   (or --live to publish at the real rate)\n"
    "  --world-seed N       world (route, soil, scatterers)            [1]\n"
    "  --route-length M     route length of the world, m               [6000]\n"
    "  --run-seed N         per-run variation (noise, speed, wander)   [1]\n"
    "  --sensor NAME        grounded | cmu                             [grounded]\n"
    "  --condition NAME     sunny | rainy | snowy                      [sunny]\n"
    "  --gps NAME           rtk | consumer                             [rtk]\n"
    "  --lane-offset M      mean lateral offset from the lane centre, left + [0]\n"
    "  --lane PRESET        centre (0) | offset (0.3 m) | multilane (3.5 m)\n"
    "  --speed MPS          mean speed, 0 = sensor default (8 / 0.8)   [0]\n"
    "  --speed-variation F  relative std of speed changes             [0.15]\n"
    "  --start M            arc length of the start (+-5 m jitter)     [50]\n"
    "  --length M           distance driven, m                         [2000]\n"
    "  --epoch S            stamp of the first sweep, s                [1700000000]\n"
    "  --no-noise           no thermal noise, interference, ringing, drops, spikes\n"
    "  --world-csv FILE     also write the world (route vertices, scatterers; UTM + lat/lon)\n"
    "  --quiet              no progress bar\n";

bool toDouble(const std::string& s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

}  // namespace

bool parseSimArgs(int argc, char** argv, SimArgs* a, std::string* msg) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--help" || k == "-h") return *msg = kUsage, false;
    if (k == "--live") { a->live = true; continue; }
    if (k == "--quiet") { a->quiet = true; continue; }
    if (k == "--no-noise") { a->run.noise = edenet::sim::NoiseRates::none(); continue; }
    static const char* kValued[] = {"--out", "--world-csv", "--sensor", "--condition", "--gps", "--lane",
                                    "--world-seed", "--run-seed", "--route-length", "--lane-offset", "--speed",
                                    "--speed-variation", "--start", "--length", "--epoch"};
    if (std::find(std::begin(kValued), std::end(kValued), k) == std::end(kValued))
      return *msg = "unknown option " + k + "\n" + kUsage, false;
    if (i + 1 >= argc) return *msg = k + ": missing value\n" + kUsage, false;
    const std::string v = argv[++i];
    double d = 0;
    const bool num = toDouble(v, &d);
    auto need = [&](bool ok) {
      if (!ok) *msg = k + " = '" + v + "': not a valid value\n" + kUsage;
      return ok;
    };
    if (k == "--out") a->out = v;
    else if (k == "--world-csv") a->world_csv = v;
    else if (k == "--sensor") a->run.sensor = v;
    else if (k == "--condition") a->run.condition = v;
    else if (k == "--gps") a->run.gps = v;
    else if (k == "--lane") {
      static const std::map<std::string, double> lanes{{"centre", 0.0}, {"center", 0.0}, {"offset", 0.3}, {"multilane", 3.5}};
      if (!need(lanes.count(v) > 0)) return false;
      a->run.motion.lane_offset_m = lanes.at(v);
    } else if (k == "--world-seed") { if (!need(num && d >= 0)) return false; a->world.seed = static_cast<uint64_t>(d); }
    else if (k == "--run-seed") { if (!need(num && d >= 0)) return false; a->run.run_seed = static_cast<uint64_t>(d); }
    else if (k == "--route-length") { if (!need(num && d >= 200)) return false; a->world.route_length_m = d; }
    else if (k == "--lane-offset") { if (!need(num && d > -6 && d < 6)) return false; a->run.motion.lane_offset_m = d; }
    else if (k == "--speed") { if (!need(num && d >= 0 && d < 40)) return false; a->run.motion.speed_mps = d; }
    else if (k == "--speed-variation") { if (!need(num && d >= 0 && d < 0.7)) return false; a->run.motion.speed_variation = d; }
    else if (k == "--start") { if (!need(num && d >= 0)) return false; a->run.motion.start_m = d; }
    else if (k == "--length") { if (!need(num && d > 0)) return false; a->run.motion.length_m = d; }
    else if (k == "--epoch") { if (!need(num && d > 0)) return false; a->run.epoch_s = d; }
    else return *msg = "unknown option " + k + "\n" + kUsage, false;
  }
  if (!a->live && a->out.empty()) return *msg = std::string("--out is required (or --live)\n") + kUsage, false;
  edenet::sim::SensorConfig s;
  edenet::sim::Condition c;
  edenet::sim::GpsModel g;
  const std::string err = edenet::sim::resolvePresets(a->run, &s, &c, &g);
  if (!err.empty()) return *msg = err + "\n", false;
  return true;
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
    << "\nepoch_s: " << a.run.epoch_s << "\nnoise: " << (a.run.noise.thermal ? "on" : "off")
    << "\nframe_gpr: " << a.frame_id << "\nframe_ground_truth: utm\n";
  return o.str();
}

}  // namespace edenet::offline
