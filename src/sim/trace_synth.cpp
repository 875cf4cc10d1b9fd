#include "edenet_localization/sim/trace_synth.hpp"

#include <algorithm>
#include <cmath>

namespace edenet::sim {

namespace {
constexpr double kDeg = 3.141592653589793 / 180.0;

double segmentDistance(const geo::Point2& p, const geo::Point2& a, const geo::Point2& b) {
  const double vx = b.x - a.x, vy = b.y - a.y, wx = p.x - a.x, wy = p.y - a.y;
  const double vv = vx * vx + vy * vy;
  const double u = vv > 0 ? std::clamp((wx * vx + wy * vy) / vv, 0.0, 1.0) : 0.0;
  return std::hypot(wx - u * vx, wy - u * vy);
}
}  // namespace

double refractedPath(double h, double d, double x, double n, double* x_surface) {
  x = std::fabs(x);
  if (h < 1e-6) {  // ground-coupled: a straight ray in the ground
    *x_surface = 0.0;
    return n * std::sqrt(d * d + x * x);
  }
  if (x < 1e-9) {  // straight down
    *x_surface = 0.0;
    return h + n * d;
  }
  // f(u) = sqrt(h^2+u^2) + n sqrt(d^2+(x-u)^2) is convex on [0, x]; f'(0) < 0 < f'(x).
  // Newton from the straight-ray crossing, kept inside the bracket.
  double lo = 0.0, hi = x, u = x * h / (h + n * d);
  for (int it = 0; it < 20; ++it) {
    const double ra = std::sqrt(h * h + u * u), rs = std::sqrt(d * d + (x - u) * (x - u));
    const double g = u / ra - n * (x - u) / rs;
    if (std::fabs(g) < 1e-12) break;
    if (g > 0) hi = u; else lo = u;
    const double g2 = h * h / (ra * ra * ra) + n * d * d / (rs * rs * rs);
    double next = u - g / g2;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - u) < 1e-10) { u = next; break; }
    u = next;
  }
  *x_surface = u;
  return std::sqrt(h * h + u * u) + n * std::sqrt(d * d + (x - u) * (x - u));
}

TraceSynth::TraceSynth(const World& world, const SensorConfig& sensor, const Condition& condition,
                       std::vector<double> channel_delay_ns, SynthParts parts)
    : world_(world),
      sensor_(sensor),
      medium_(world.soil(), condition),
      wavelet_(sensor.centre_freq_mhz, sensor.sample_interval_ns),
      delay_(std::move(channel_delay_ns)),
      parts_(parts) {
  delay_.resize(sensor_.channels, 0.0);
  for (int i = 0; i < kBank; ++i)
    bank_.emplace_back(sensor_.centre_freq_mhz * bankRatio(i), sensor_.sample_interval_ns);
  if (condition.snow_depth_m > 0)
    snow_field_ = RandomField(world.config().seed, 200, condition.snow_depth_sigma_m, condition.snow_corr_m, 4.0);
  n_snow_ = std::sqrt(condition.snow_eps);
  cut_rad_ = sensor_.beam_cutoff_deg * kDeg;
  tan_cut_ = std::tan(cut_rad_);
  const double b = sensor_.beam_halfwidth_deg * kDeg;
  inv_beam2_ = 1.0 / (b * b);
  // Direct coupling and the antenna's ringing tail: the same every sweep for a channel
  // (horizontal bands in a B-scan), so built once.
  const double dt = sensor_.sample_interval_ns, f = sensor_.centre_freq_mhz / 1000.0;
  for (int c = 0; c < sensor_.channels; ++c) {
    std::vector<float> d(sensor_.samples, 0.0f);
    const double td = sensor_.direct_time_ns + delay_[c];
    wavelet_.add(d.data(), sensor_.samples, td, sensor_.direct_amplitude);
    const double ring = sensor_.ringing_amplitude * sensor_.direct_amplitude;
    for (int k = 0; k < sensor_.samples; ++k) {
      const double t = k * dt - td - 1.0 / f;  // starts as the direct wavelet ends
      if (t > 0) d[k] += static_cast<float>(ring * std::sin(2 * 3.141592653589793 * 0.85 * f * t) * std::exp(-t / 4.0));
    }
    direct_.push_back(std::move(d));
  }
}

double TraceSynth::bankRatio(int i) { return 1.0 - (1.0 - kBankMinRatio) * i / (kBank - 1); }

double TraceSynth::peakFrequencyRatio(double two_way_db) {
  // Constant-Q loss: the spectrum f^2 exp(-f^2/fp^2) of a Ricker is multiplied by
  // exp(-A f / fp) (A: two-way loss at fp in nepers); its new peak solves
  // f^2 + (A fp / 2) f - fp^2 = 0, i.e. f / fp = (sqrt(x^2 + 4) - x) / 2 with x = A / 2.
  const double x = 0.5 * std::max(0.0, two_way_db) / 8.685889638;
  return 0.5 * (std::sqrt(x * x + 4.0) - x);
}

const WaveletTable& TraceSynth::waveletFor(double two_way_db) const {
  const double r = peakFrequencyRatio(two_way_db);
  const int i = static_cast<int>(std::lround((1.0 - r) / (1.0 - kBankMinRatio) * (kBank - 1)));
  return bank_[std::clamp(i, 0, kBank - 1)];
}

double TraceSynth::snowDepth(double s, double l) const {
  const Condition& c = medium_.condition();
  if (c.snow_depth_m <= 0) return 0.0;
  return std::clamp(c.snow_depth_m + snow_field_(s, l), 0.0, sensor_.antenna_height_m - 0.02);
}

TraceSynth::Overburden TraceSynth::overburden(double s, double l, double dh) const {
  const double hs = snowDepth(s, l);
  return {std::max(0.0, sensor_.antenna_height_m + dh - hs), hs};
}

void TraceSynth::channel(int c, double s_centre, double s, double l, const geo::Point2& p, float* trace,
                         double dh) const {
  const int D = sensor_.samples;
  if (parts_.direct) {
    const float* d = direct_[c].data();
    for (int k = 0; k < D; ++k) trace[k] += d[k];
  }
  const Overburden ob = overburden(s, l, dh);
  const double t0 = sensor_.direct_time_ns + delay_[c];
  const double A0 = sensor_.amplitude_scale;
  // Snow surface, ground surface: normal-incidence echoes; their transmission losses
  // weigh every deeper echo.
  double trans = 1.0;
  double n_above = 1.0;
  if (ob.h_snow > 0) {
    const double r = (1.0 - n_snow_) / (1.0 + n_snow_);
    if (parts_.surface) wavelet_.add(trace, D, t0 + 2 * ob.h_air / kC, A0 * r / (2 * std::max(ob.h_air, 0.05)));
    trans *= 1 - r * r;
    n_above = n_snow_;
  }
  Column col;
  col.build(medium_, s, l);
  const double n_ground = col.n(medium_, 0, 0.0);
  const double r_ground = (n_above - n_ground) / (n_above + n_ground);
  const double air_opt = ob.h_air + n_snow_ * ob.h_snow;    // optical path above ground
  const double air_len = ob.h_air + ob.h_snow / n_snow_;    // Newman length above ground
  if (parts_.surface)
    wavelet_.add(trace, D, t0 + 2 * air_opt / kC, A0 * trans * r_ground / (2 * std::max(air_len, 0.05)));
  trans *= 1 - r_ground * r_ground;
  if (parts_.layers) {
    for (int b = 0; b < col.n_breaks; ++b) {
      const Break& br = col.breaks[b];
      double t, a, sl;
      col.integrals(medium_, br.z, &t, &a, &sl);
      const double amp = A0 * trans * col.transmission(br.z) * br.r() * std::pow(10.0, -a / 10.0) /
                         (2 * (air_len + sl));
      waveletFor(2 * a).add(trace, D, t0 + 2 * (air_opt + t) / kC, amp);
    }
  }
  if (parts_.scatterers) {
    const auto& sc = world_.scatterers();
    for (int id : world_.index().near(s_centre)) addScatterer(sc[id], col, ob, p, t0, trans, trace);
  }
}

void TraceSynth::addScatterer(const Scatterer& sc, const Column& col, const Overburden& ob,
                              const geo::Point2& p, double t0, double surface_trans, float* trace) const {
  const double x = sc.kind == ScattererKind::kPoint ? std::hypot(p.x - sc.a.x, p.y - sc.a.y)
                                                      : segmentDistance(p, sc.a, sc.b);
  const double d = sc.depth_m;
  if (x > (ob.h_air + d) * tan_cut_) return;  // outside any ray the beam can send
  double t, a, sl;
  col.integrals(medium_, d, &t, &a, &sl);
  const double n_e = t / d;  // effective index of the column above the object
  double u;
  const double opt = refractedPath(ob.h_air, d, x, n_e, &u);
  const double soil_len = std::sqrt(d * d + (x - u) * (x - u));
  // Beam weight on the launch angle: in air for an air-launched antenna, in the ground
  // for a ground-coupled one.
  const bool air_launched = sensor_.antenna_height_m > 0.1;
  const double ang = air_launched ? std::atan2(u, ob.h_air) : std::atan2(x - u, d);
  if (ang > cut_rad_) return;
  const double w = std::exp(-ang * ang * inv_beam2_);
  const int k = col.layerAt(d);
  const double n_host = col.n(medium_, k, d);
  const double r = sc.metal ? -1.0 : (n_host - std::sqrt(sc.eps_r)) / (n_host + std::sqrt(sc.eps_r));
  const double L = std::sqrt(ob.h_air * ob.h_air + u * u) + ob.h_snow / n_snow_ + sl * soil_len / d;
  const double two_way_db = 2 * a * soil_len / d;
  // Geometric optics: sphere a / (2 L^2), cylinder sqrt(a / 2) / L^1.5; dielectric
  // objects smaller than a wavelength scatter less (Rayleigh side): x min(1, k a).
  double geo_amp = sc.kind == ScattererKind::kPoint ? sc.radius_m / (2 * L * L) : std::sqrt(0.5 * sc.radius_m) / (L * std::sqrt(L));
  if (!sc.metal) {
    const double ka = 2 * 3.141592653589793 * sensor_.centre_freq_mhz / 1000.0 * n_host * sc.radius_m / kC;
    geo_amp *= std::min(1.0, ka);
  }
  const double amp = sensor_.amplitude_scale * surface_trans * col.transmission(d) * r * geo_amp * w *
                     std::pow(10.0, -two_way_db / 20.0);
  const double time = t0 + 2 * (opt + n_snow_ * ob.h_snow - n_host * sc.radius_m) / kC;
  waveletFor(two_way_db).add(trace, sensor_.samples, time, amp);
}

double TraceSynth::pointTravelTime(double s, double l, double depth, double offset, double* angle_rad) const {
  const Overburden ob = overburden(s, l);
  Column col;
  col.build(medium_, s, l);
  double t, a, sl;
  col.integrals(medium_, depth, &t, &a, &sl);
  double u;
  const double opt = refractedPath(ob.h_air, depth, offset, t / depth, &u);
  if (angle_rad) *angle_rad = std::atan2(std::fabs(offset) - u, depth);
  return 2 * (opt + n_snow_ * ob.h_snow) / kC;
}

}  // namespace edenet::sim
