// Worlds and runs: determinism, repeated passes over the same ground, sweep format,
// GPS/odometry rates, dropped-sweep rate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "edenet_localization/core/preprocess.hpp"
#include "edenet_localization/core/sweep.hpp"
#include "edenet_localization/sim/run.hpp"
#include "sim_fixtures.hpp"

using namespace edenet::sim;

namespace {

uint64_t hashSweeps(const World& w, RunConfig c, int n) {
  RunSimulator sim(w, c);
  SimStep st;
  uint64_t h = 1469598103934665603ull;
  for (int i = 0; i < n && sim.next(&st); ++i) {
    if (st.dropped) continue;
    for (float v : st.sweep.data) {
      uint32_t b;
      std::memcpy(&b, &v, 4);
      h = (h ^ b) * 1099511628211ull;
    }
  }
  return h;
}

RunConfig shortRun(uint64_t run_seed, double lane = 0.0, double speed = 8.0) {
  RunConfig c;
  c.run_seed = run_seed;
  c.motion.lane_offset_m = lane;
  c.motion.speed_mps = speed;
  c.motion.start_m = 100.0;
  c.motion.length_m = 150.0;
  return c;
}

double distanceToPath(const edenet::geo::Point2& q, const std::vector<edenet::geo::Point2>& path) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double vx = path[i + 1].x - path[i].x, vy = path[i + 1].y - path[i].y;
    const double vv = vx * vx + vy * vy;
    const double u = vv > 0 ? std::max(0.0, std::min(1.0, ((q.x - path[i].x) * vx + (q.y - path[i].y) * vy) / vv)) : 0.0;
    best = std::min(best, std::hypot(q.x - path[i].x - u * vx, q.y - path[i].y - u * vy));
  }
  return best;
}

}  // namespace

TEST(World, SameSeedSameWorldDifferentSeedDifferent) {
  WorldConfig c;
  c.seed = 11;
  const World a(c), b(c);
  c.seed = 12;
  const World other(c);
  ASSERT_EQ(a.scatterers().size(), b.scatterers().size());
  for (size_t i = 0; i < a.scatterers().size(); ++i) {
    EXPECT_EQ(a.scatterers()[i].a.x, b.scatterers()[i].a.x);
    EXPECT_EQ(a.scatterers()[i].depth_m, b.scatterers()[i].depth_m);
  }
  EXPECT_EQ(a.route().length(), b.route().length());
  EXPECT_NE(a.route().vertices()[0].x, other.route().vertices()[0].x);
  // Several km, in one UTM zone (19 N), with curves.
  EXPECT_GE(a.route().length(), c.route_length_m);
  EXPECT_EQ(a.utmZone(), 19);
  double turned = 0;
  for (double s = 10; s < a.route().length(); s += 10)
    turned += std::fabs(std::remainder(a.route().at(s).heading - a.route().at(s - 10).heading, 2 * M_PI));
  EXPECT_GT(turned, 2.0);  // more than ~115 deg of curves in total
  // Densities: ~150 rocks per km of route within a factor of 1.5.
  int rocks = 0;
  for (const Scatterer& s : a.scatterers()) rocks += s.type == "rock";
  EXPECT_NEAR(rocks / (a.route().length() / 1000.0), c.density.rocks_per_km, 0.33 * c.density.rocks_per_km);
}

TEST(Run, DeterministicInSeedsAndSensitiveToThem) {
  WorldConfig wc;
  wc.seed = 3;
  wc.route_length_m = 800;
  const World w(wc);
  const uint64_t h1 = hashSweeps(w, shortRun(1), 300);
  EXPECT_EQ(h1, hashSweeps(w, shortRun(1), 300));
  EXPECT_NE(h1, hashSweeps(w, shortRun(2), 300));
  wc.seed = 4;
  const World w2(wc);
  EXPECT_NE(h1, hashSweeps(w2, shortRun(1), 300));
}

TEST(Run, SweepFormatStampsAndSensorRates) {
  WorldConfig wc;
  wc.route_length_m = 800;
  const World w(wc);
  for (const char* name : {"grounded", "cmu"}) {
    RunConfig c = shortRun(5, 0.0, 0.0);  // the sensor's default speed
    c.sensor = name;
    c.motion.length_m = std::string(name) == "cmu" ? 10.0 : 60.0;
    RunSimulator sim(w, c);
    SimStep st;
    int n = 0, gps = 0, odom = 0;
    double last = 0;
    while (sim.next(&st)) {
      ++n;
      gps += st.gps.size();
      odom += st.odom.size();
      last = st.stamp;
      if (st.dropped) continue;
      ASSERT_TRUE(edenet::validateSweep(st.sweep).ok()) << edenet::validateSweep(st.sweep).message;
      ASSERT_EQ(st.sweep.channels, sim.sensor().channels);
      ASSERT_EQ(st.sweep.samples, sim.sensor().samples);
      for (float v : st.sweep.data) ASSERT_EQ(v, std::nearbyint(v));  // digitiser integers
    }
    const double duration = last - c.epoch_s;
    EXPECT_NEAR(n / duration, sim.sensor().sweep_rate_hz, 0.02 * sim.sensor().sweep_rate_hz) << name;
    EXPECT_NEAR(gps / duration, 10.0, 0.5) << name;
    EXPECT_NEAR(odom / duration, 50.0, 1.0) << name;
  }
  SensorConfig g, m;
  ASSERT_TRUE(sensorPreset("grounded", &g));
  ASSERT_TRUE(sensorPreset("cmu", &m));
  EXPECT_EQ(g.channels * g.samples, 11 * 369);
  EXPECT_EQ(m.channels * m.samples, 201);
}

TEST(Run, DroppedSweepRateMatchesTheDocumentedRate) {
  WorldConfig wc;
  wc.route_length_m = 3000;
  const World w(wc);
  RunConfig c = shortRun(9);
  c.motion.length_m = 2500;
  c.noise.drop_bursts_per_s = 0;  // single drops only: binomial, p = 0.002
  c.parts.scatterers = false;
  RunSimulator sim(w, c);
  SimStep st;
  int n = 0, dropped = 0;
  while (sim.next(&st)) n++, dropped += st.dropped;
  const double p = c.noise.drop_probability, sd = std::sqrt(n * p * (1 - p));
  EXPECT_NEAR(dropped, n * p, 4 * sd);
}

TEST(Run, MapAndQueryPassesOverlapAndSeeAScattererAtTheSameUtmPlace) {
  // A generated, curving route; one metal pipe crossing it at 70 deg.
  WorldConfig wc;
  wc.seed = 21;
  wc.route_length_m = 1200;
  int zone;
  bool north;
  const edenet::geo::Polyline route = generateRoute(wc, &zone, &north);
  const double s_pipe = 300.0, angle = 70.0 * M_PI / 180.0;
  const edenet::geo::LinePose lp = route.at(s_pipe);
  Scatterer pipe;
  pipe.kind = ScattererKind::kSegment;
  const double h = lp.heading + angle;
  pipe.a = {lp.p.x - 10 * std::cos(h), lp.p.y - 10 * std::sin(h)};
  pipe.b = {lp.p.x + 10 * std::cos(h), lp.p.y + 10 * std::sin(h)};
  pipe.depth_m = 0.8;
  pipe.radius_m = 0.1;
  pipe.metal = true;
  const World w(wc, route, {pipe});
  const double lane = 0.3;
  std::vector<edenet::geo::Point2> map_path;
  double s_lo = 1e9, s_hi = -1e9;  // the map run's extent (start and end jitter)
  edenet::geo::Point2 apex[2];
  for (int run = 0; run < 2; ++run) {
    RunConfig c = shortRun(run == 0 ? 1 : 2, run == 0 ? 0.0 : lane, run == 0 ? 8.0 : 10.5);
    c.motion.start_m = 200;
    c.motion.length_m = 200;
    c.noise = NoiseRates::none();
    c.parts.direct = c.parts.surface = c.parts.layers = false;  // the pipe's echo alone
    RunSimulator sim(w, c);
    SimStep st;
    double best_t = 1e9, max_sep = 0;
    const int centre = 5;
    while (sim.next(&st)) {
      if (run == 0) map_path.push_back(st.truth.p), s_lo = std::min(s_lo, st.truth.s), s_hi = std::max(s_hi, st.truth.s);
      else if (st.truth.s > s_lo + 1 && st.truth.s < s_hi - 1) max_sep = std::max(max_sep, distanceToPath(st.truth.p, map_path));
      std::vector<float> tr(st.sweep.data.begin() + centre * st.sweep.samples,
                            st.sweep.data.begin() + (centre + 1) * st.sweep.samples);
      double amp = 0;
      for (float& v : tr) v -= 128.0f;  // 8-bit offset binary
      const double t = edenet::test::pickPeak(tr, 1.0, 0, st.sweep.samples, -1, &amp);
      if (amp < -3 && t < best_t) {  // earliest arrival = apex of the hyperbola
        best_t = t;
        apex[run] = st.truth.p;  // centre channel = array centre
      }
    }
    if (run == 1) {
      // Trajectories overlap within the lane offset plus the lane wander (5 cm rms each).
      EXPECT_LT(max_sep, lane + 0.25);
      EXPECT_GT(max_sep, lane - 0.25);
    }
    ASSERT_LT(best_t, 1e9) << "run " << run << " never saw the pipe";
  }
  // Both apices lie on the pipe's axis (in plan view), within one sweep spacing + wander.
  for (const auto& p : apex) {
    const double vx = pipe.b.x - pipe.a.x, vy = pipe.b.y - pipe.a.y;
    const double dist = std::fabs((p.x - pipe.a.x) * vy - (p.y - pipe.a.y) * vx) / std::hypot(vx, vy);
    EXPECT_LT(dist, 0.12);
  }
  EXPECT_LT(std::hypot(apex[0].x - apex[1].x, apex[0].y - apex[1].y), lane / std::sin(angle) + 0.3);
}

TEST(Run, ScanCorePreprocessingFindsAStableTimeZeroOnSimulatedSweeps) {
  // The shipped preprocessing (config/localizer.yaml) on simulated sweeps: the common
  // first-break pick locks onto the direct coupling, the same in every sweep and run.
  WorldConfig wc;
  wc.route_length_m = 800;
  const World w(wc);
  edenet::PreprocessConfig pc;
  pc.dewow_window_ns = 5.0;
  pc.time_zero_mode = edenet::TimeZeroMode::kFirstBreakCommon;
  pc.first_break_offset_ns = 1.0;
  pc.crop_end_ns = 32.0;
  edenet::Preprocessor pre(pc);
  std::vector<float> out(11 * pc.depth_bins);
  std::vector<double> t0;
  for (uint64_t seed : {1, 2}) {
    RunSimulator sim(w, shortRun(seed));
    SimStep st;
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < 200 && sim.next(&st); ++i) {
      if (st.dropped) continue;
      pre.apply(st.sweep, out.data(), &t0);
      lo = std::min(lo, t0[0]), hi = std::max(hi, t0[0]);
    }
    EXPECT_LT(hi - lo, 0.25) << "run " << seed;  // within a few samples over 200 sweeps
    EXPECT_GT(lo, sim.sensor().direct_time_ns - 2.5);
    EXPECT_LT(hi, sim.sensor().direct_time_ns);
  }
}

TEST(Run, GpsNoiseMatchesItsPresetAndOdometryDriftsSlowly) {
  WorldConfig wc;
  wc.route_length_m = 2000;
  const World w(wc);
  for (const char* gps : {"rtk", "consumer"}) {
    RunConfig c = shortRun(13);
    c.gps = gps;
    c.motion.length_m = 1200;
    c.parts.scatterers = false;
    c.noise = NoiseRates::none();
    GpsModel m;
    ASSERT_TRUE(gpsPreset(gps, &m));
    RunSimulator sim(w, c);
    SimStep st;
    std::vector<double> de, dn;  // error differences between consecutive fixes
    double prev_e = 0, prev_n = 0, odom_d = 0, true_d = 0, last_x = 0, last_y = 0;
    edenet::geo::Point2 prev_truth{0, 0};
    bool first = true, first_truth = true;
    while (sim.next(&st)) {
      if (!first_truth) true_d += std::hypot(st.truth.p.x - prev_truth.x, st.truth.p.y - prev_truth.y);
      prev_truth = st.truth.p, first_truth = false;
      for (const GpsFix& f : st.gps) {
        // The fix's position is the same place in lat/lon and in UTM.
        const edenet::geo::Utm u = edenet::geo::toUtm(f.ll, w.utmZone());
        ASSERT_NEAR(u.easting, f.easting, 1e-3);
        ASSERT_NEAR(u.northing, f.northing, 1e-3);
        // Error against the truth at the fix's own instant (the sweep pose moved on by
        // speed x the time since the sweep); differences of errors cancel the slow bias.
        const double tau = f.stamp - st.stamp;
        const double ee = f.easting - st.truth.p.x - st.truth.speed * tau * std::cos(st.truth.heading);
        const double en = f.northing - st.truth.p.y - st.truth.speed * tau * std::sin(st.truth.heading);
        if (!first) de.push_back(ee - prev_e), dn.push_back(en - prev_n);
        prev_e = ee, prev_n = en, first = false;
      }
      for (const OdomSample& o : st.odom) odom_d += std::hypot(o.x - last_x, o.y - last_y), last_x = o.x, last_y = o.y;
    }
    double var = 0;
    for (size_t i = 0; i < de.size(); ++i) var += de[i] * de[i] + dn[i] * dn[i];
    const double sd = std::sqrt(var / (2.0 * de.size()));
    // White part: consecutive differences have std sqrt(2) sigma_white (the bias moves
    // by sigma_b sqrt(2 dt / tau) per fix: 0.4 % of that for RTK).
    const double expect = std::sqrt(2.0) * m.white_sigma_m;
    EXPECT_NEAR(sd, expect, 0.1 * expect) << gps;
    // Odometry: scale error ~1 %: the odometer's distance is within 4 % of the truth.
    EXPECT_NEAR(odom_d / true_d, 1.0, 0.04) << gps;
  }
}

TEST(Run, SpikeRateMatchesTheDocumentedRate) {
  // cmu (int16, nothing else reaches full scale): a spike sets 1-3 samples of one sweep
  // to +-full scale with probability 0.004 per sweep.
  WorldConfig wc;
  wc.route_length_m = 1500;
  const World w(wc);
  RunConfig c = shortRun(17, 0.0, 1.0);
  c.sensor = "cmu";
  c.motion.length_m = 1000;  // 1000 s at 1 m/s: ~20 000 sweeps
  c.noise = NoiseRates::none();
  c.noise.spike_probability = 0.004;
  RunSimulator sim(w, c);
  SimStep st;
  int n = 0, spiked = 0;
  while (sim.next(&st)) {
    ++n;
    for (float v : st.sweep.data)
      if (v == 32767.0f || v == -32768.0f) { ++spiked; break; }
  }
  const double p = 0.004, sd = std::sqrt(n * p * (1 - p));
  EXPECT_GT(n, 15000);
  EXPECT_NEAR(spiked, n * p, 4 * sd);
}

TEST(World, ScattererIndexMissesNothingWithinTheLanes) {
  // The bucket index must give exactly the traces a brute-force search (every object in
  // every bucket) gives, anywhere a channel can be: lane offsets up to 3.5 m + half array.
  WorldConfig wc;
  wc.seed = 5;
  wc.route_length_m = 1200;
  int zone;
  bool north;
  const edenet::geo::Polyline route = generateRoute(wc, &zone, &north);
  const std::vector<Scatterer> objects = generateScatterers(route, wc.density, wc.seed);
  const World indexed(wc, route, objects);
  WorldConfig brute_cfg = wc;
  brute_cfg.index_reach_m = 5000.0;
  const World brute(brute_cfg, route, objects);
  SensorConfig s;
  ASSERT_TRUE(sensorPreset("grounded", &s));
  SynthParts only_objects;
  only_objects.direct = only_objects.surface = only_objects.layers = false;
  Condition sunny;
  const TraceSynth a(indexed, s, sunny, {0.0}, only_objects), b(brute, s, sunny, {0.0}, only_objects);
  Rng rng(99);
  int non_zero = 0;
  for (int i = 0; i < 3000; ++i) {
    const double sc = rng.uniform(20, route.length() - 20), l = rng.uniform(-4.3, 4.3);
    const edenet::geo::Point2 p = route.toWorld(sc, l);
    std::vector<float> ta(s.samples, 0.0f), tb(s.samples, 0.0f);
    a.channel(0, sc, sc, l, p, ta.data());
    b.channel(0, sc, sc, l, p, tb.data());
    ASSERT_EQ(ta, tb) << "s = " << sc << " l = " << l;
    for (float v : ta) if (v != 0.0f) { ++non_zero; break; }
  }
  EXPECT_GT(non_zero, 100);  // the comparison saw many echoes
}
