// Known-answer physics of the trace synthesis: a flat interface at the computed two-way
// time and amplitude, a point scatterer's hyperbola (apex and curvature give back v),
// Snell's law at the surface, rain shifting an interface by the documented amount.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "edenet_localization/sim/trace_synth.hpp"
#include "sim_fixtures.hpp"

using namespace edenet::sim;

namespace {

constexpr double kDeg = 3.141592653589793 / 180.0;

SensorConfig grounded() {
  SensorConfig s;
  EXPECT_TRUE(sensorPreset("grounded", &s));
  return s;
}

std::vector<float> synth(const TraceSynth& ts, const SensorConfig& s, double x, double l = 0.0) {
  std::vector<float> tr(s.samples, 0.0f);
  ts.channel(0, x, x, l, {330000.0 + x, 4690000.0 + l}, tr.data());
  return tr;
}

SynthParts only(bool surface, bool layers, bool scatterers) {
  SynthParts p;
  p.direct = false;
  p.surface = surface;
  p.layers = layers;
  p.scatterers = scatterers;
  return p;
}

Condition preset(const char* name) {
  Condition c;
  EXPECT_TRUE(conditionPreset(name, &c));
  return c;
}

}  // namespace

TEST(Physics, FlatInterfaceAtComputedTwoWayTimeAndAmplitude) {
  // eps 4 (v = c/2) for 0.8 m over eps 9: R = (2 - 3) / (2 + 3) = -0.2.
  const World w = edenet::test::straightWorld({edenet::test::flatLayer(4.0, 5.0, 0.8), edenet::test::flatLayer(9.0, 10.0, 0)}, {});
  const SensorConfig s = grounded();
  const TraceSynth ts(w, s, preset("sunny"), {0.0}, only(false, true, false));
  const std::vector<float> tr = synth(ts, s, 100.0);
  const double expected_t = s.direct_time_ns + 2 * 0.32 / kC + 2 * 0.8 * std::sqrt(4.0) / kC;
  double amp = 0;
  const double t = edenet::test::pickPeak(tr, s.sample_interval_ns, expected_t - 1.5, expected_t + 1.5, -1, &amp);
  EXPECT_NEAR(t, expected_t, 0.01);
  // Amplitude: A0 (1 - Rg^2) R 10^(-2 * 0.8 * 5 / 20) / (2 (h + z / n)), Rg = (1-2)/(1+2).
  const double rg = -1.0 / 3.0;
  const double expected_a = s.amplitude_scale * (1 - rg * rg) * -0.2 * std::pow(10.0, -0.4) / (2 * (0.32 + 0.8 / 2.0));
  EXPECT_NEAR(amp, expected_a, 0.01 * std::fabs(expected_a));
}

TEST(Physics, GroundSurfaceEchoAtTheAntennaHeight) {
  const World w = edenet::test::straightWorld({edenet::test::flatLayer(5.0, 2.0, 0)}, {});
  const SensorConfig s = grounded();
  const TraceSynth ts(w, s, preset("sunny"), {0.0}, only(true, false, false));
  const std::vector<float> tr = synth(ts, s, 50.0);
  const double expected_t = s.direct_time_ns + 2 * s.antenna_height_m / kC;
  EXPECT_NEAR(edenet::test::pickPeak(tr, s.sample_interval_ns, 0, 10, -1), expected_t, 0.01);
}

TEST(Physics, PointScattererHyperbolaGivesBackTheWaveSpeed) {
  // Ground-coupled antenna (no air gap), homogeneous eps 9: t(x) = 2 n (sqrt(d^2+x^2) - a) / c.
  const double d = 1.0, a = 0.02, x0 = 100.0, n = 3.0, v = kC / n;
  Scatterer sc;
  sc.kind = ScattererKind::kPoint;
  sc.a = sc.b = {330000.0 + x0, 4690000.0};
  sc.depth_m = d;
  sc.radius_m = a;
  sc.metal = true;
  const World w = edenet::test::straightWorld({edenet::test::flatLayer(9.0, 3.0, 0)}, {sc});
  SensorConfig s = grounded();
  s.antenna_height_m = 0.0;
  s.beam_halfwidth_deg = 60;
  s.beam_cutoff_deg = 45;
  const TraceSynth ts(w, s, preset("sunny"), {0.0}, only(false, false, true));
  // Regression of t'^2 = (2d/v)^2 + (2/v)^2 (x - xa)^2 on picks over +-0.9 m.
  double sx = 0, sy = 0, sxx = 0, sxy = 0, t_apex = 1e9, x_apex = 0;
  int m = 0;
  std::vector<double> xs, ts_;
  for (double x = x0 - 0.9; x <= x0 + 0.9 + 1e-9; x += 0.05) {
    const std::vector<float> tr = synth(ts, s, x);
    const double t = edenet::test::pickPeak(tr, s.sample_interval_ns, 0, 36.9, -1);
    xs.push_back(x);
    ts_.push_back(t);
    if (t < t_apex) t_apex = t, x_apex = x;
  }
  EXPECT_NEAR(x_apex, x0, 0.026);
  EXPECT_NEAR(t_apex, s.direct_time_ns + 2 * n * (d - a) / kC, 0.01);
  for (size_t i = 0; i < xs.size(); ++i) {
    const double tp = ts_[i] - s.direct_time_ns + 2 * n * a / kC;  // back to the centre
    const double X = (xs[i] - x0) * (xs[i] - x0), Y = tp * tp;
    sx += X, sy += Y, sxx += X * X, sxy += X * Y, ++m;
  }
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx), icpt = (sy - slope * sx) / m;
  EXPECT_NEAR(2.0 / std::sqrt(slope), v, 0.005 * v);         // curvature -> v
  EXPECT_NEAR(std::sqrt(icpt) * v / 2.0, d, 0.005);          // apex -> depth
  // Beyond the beam cut-off (45 deg: |x| > d) nothing is received.
  const std::vector<float> outside = synth(ts, s, x0 + 1.2);
  for (float y : outside) ASSERT_EQ(y, 0.0f);
  // The beam weight falls off with angle.
  double a_apex = 0, a_side = 0;
  edenet::test::pickPeak(synth(ts, s, x0), s.sample_interval_ns, 0, 36.9, -1, &a_apex);
  edenet::test::pickPeak(synth(ts, s, x0 + 0.8), s.sample_interval_ns, 0, 36.9, -1, &a_side);
  EXPECT_LT(std::fabs(a_side), 0.7 * std::fabs(a_apex));
}

TEST(Physics, RefractionObeysSnell) {
  const double h = 0.32, d = 1.0, n = 2.5;
  for (double x : {0.1, 0.5, 1.5, 3.0}) {
    double u;
    const double opt = refractedPath(h, d, x, n, &u);
    const double sin_air = u / std::hypot(h, u), sin_soil = (x - u) / std::hypot(d, x - u);
    EXPECT_NEAR(sin_air, n * sin_soil, 1e-9) << "x = " << x;
    // Fermat: the refracted path is the shortest optical path (vs crossing anywhere else).
    for (double w = 0.0; w <= x; w += x / 50)
      EXPECT_LE(opt, std::hypot(h, w) + n * std::hypot(d, x - w) + 1e-12);
  }
}

TEST(Physics, RainShiftsAnInterfaceLaterByTheDocumentedAmount) {
  const double z = 1.0, eps = 6.0;
  const World w = edenet::test::straightWorld({edenet::test::flatLayer(eps, 5.0, z), edenet::test::flatLayer(12.0, 10.0, 0)}, {});
  const SensorConfig s = grounded();
  const Condition rain = preset("rainy");
  const TraceSynth dry(w, s, preset("sunny"), {0.0}, only(false, true, false));
  const TraceSynth wet(w, s, rain, {0.0}, only(false, true, false));
  // Predicted: (2/c) int_0^z (sqrt(eps + d exp(-z'/zw)) - sqrt(eps)) dz' (Simpson).
  const int N = 10000;
  double integral = 0;
  for (int i = 0; i <= N; ++i) {
    const double zz = z * i / N, f = std::sqrt(eps + rain.wet_delta_eps * std::exp(-zz / rain.wet_decay_m)) - std::sqrt(eps);
    integral += f * (i == 0 || i == N ? 1 : (i % 2 ? 4 : 2));
  }
  integral *= z / N / 3;
  const double predicted = 2 * integral / kC;
  ASSERT_GT(predicted, 1.0);  // the numbers make the shift clearly measurable (> 10 samples)
  const double t_dry_expected = s.direct_time_ns + 2 * 0.32 / kC + 2 * z * std::sqrt(eps) / kC;
  double a_dry = 0, a_wet = 0;
  const double t_dry = edenet::test::pickPeak(synth(dry, s, 80.0), s.sample_interval_ns, t_dry_expected - 1, t_dry_expected + 1, -1, &a_dry);
  const double t_wet = edenet::test::pickPeak(synth(wet, s, 80.0), s.sample_interval_ns, t_dry_expected + predicted - 1, t_dry_expected + predicted + 1, -1, &a_wet);
  EXPECT_NEAR(t_dry, t_dry_expected, 0.01);
  EXPECT_NEAR(t_wet - t_dry, predicted, 0.02);
  EXPECT_LT(std::fabs(a_wet), std::fabs(a_dry));  // wetter soil attenuates more
}

TEST(Physics, SnowMovesTheSurfaceEchoUpAndAddsASnowSurfaceEcho) {
  const World w = edenet::test::straightWorld({edenet::test::flatLayer(6.0, 2.0, 0)}, {});
  const SensorConfig s = grounded();
  Condition snow = preset("snowy");
  snow.snow_depth_sigma_m = 0.0;  // exactly snow_depth_m everywhere ...
  snow.snow_depth_m = 0.25;       // ... and deep enough that the two echoes separate
  const TraceSynth ts(w, s, snow, {0.0}, only(true, false, false));
  const std::vector<float> tr = synth(ts, s, 60.0);
  const double hs = snow.snow_depth_m, ns = std::sqrt(snow.snow_eps);
  const double t_snow = s.direct_time_ns + 2 * (0.32 - hs) / kC;
  const double t_ground = t_snow + 2 * hs * ns / kC;
  EXPECT_NEAR(edenet::test::pickPeak(tr, s.sample_interval_ns, t_snow - 0.4, t_snow + 0.4, -1), t_snow, 0.03);
  EXPECT_GT(t_ground - t_snow, 2.0);
  EXPECT_NEAR(edenet::test::pickPeak(tr, s.sample_interval_ns, t_ground - 0.4, t_ground + 0.4, -1), t_ground, 0.03);
}

TEST(Physics, LossLowersTheEchoFrequencyAsConstantQPredicts) {
  // 20 dB/m for 0.5 m: 20 dB two-way at 400 MHz. The Ricker's main lobe (zero crossing
  // to zero crossing, sqrt(2) / (pi f)) widens by 1 / peakFrequencyRatio(20 dB).
  const World w = edenet::test::straightWorld({edenet::test::flatLayer(4.0, 20.0, 0.5), edenet::test::flatLayer(16.0, 20.0, 0)}, {});
  const SensorConfig s = grounded();
  const TraceSynth ts(w, s, preset("sunny"), {0.0}, only(false, true, false));
  const std::vector<float> tr = synth(ts, s, 30.0);
  const double dt = s.sample_interval_ns;
  const double te = s.direct_time_ns + 2 * 0.32 / kC + 2 * 0.5 * 2.0 / kC;
  const int kp = static_cast<int>(std::lround(edenet::test::pickPeak(tr, dt, te - 1, te + 1, -1) / dt));
  auto crossing = [&](int dir) {  // first sign change from the peak outward, interpolated
    int k = kp;
    while (tr[k + dir] < 0) k += dir;
    return (k + dir * tr[k] / (tr[k] - tr[k + dir])) * dt;
  };
  const double width = crossing(1) - crossing(-1);
  const double ratio = TraceSynth::peakFrequencyRatio(20.0);
  EXPECT_NEAR(ratio, 0.5 * (std::sqrt(std::pow(10 / 8.685889638, 2) + 4) - 10 / 8.685889638), 1e-12);
  EXPECT_NEAR(width, std::sqrt(2.0) / (M_PI * 0.4 * ratio), 0.04 * width);
  EXPECT_GT(width, 1.5 * std::sqrt(2.0) / (M_PI * 0.4));  // clearly wider than at 400 MHz
}
