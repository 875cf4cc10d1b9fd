#include "edenet_localization/sim/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace edenet::sim {

VehicleMotion::VehicleMotion(const geo::Polyline& route, const MotionConfig& c, uint64_t run_seed)
    : route_(route),
      cfg_(c),
      speed_field_(run_seed, 300, c.speed_variation, c.speed_corr_s, 1.0),
      wander_field_(run_seed, 301, c.lane_wander_sigma_m, c.lane_wander_corr_m, 1.0) {
  Rng rng(run_seed, 302);
  s_start_ = std::clamp(c.start_m + rng.uniform(-c.start_jitter_m, c.start_jitter_m), 0.0, route.length() - 1.0);
  s_end_ = std::min(route.length() - 1.0, s_start_ + c.length_m);
  state_ = make(0.0, c.reverse ? s_end_ : s_start_);
}

VehicleState VehicleMotion::make(double t, double s) const {
  VehicleState v;
  v.t = t;
  v.s = s;
  v.l = cfg_.lane_offset_m + wander_field_(s, 0.0);
  v.p = route_.toWorld(s, v.l);
  const double dl = (wander_field_(s + 0.5, 0.0) - wander_field_(s - 0.5, 0.0));  // per metre
  v.heading = route_.at(s).heading + std::atan(dl);
  if (cfg_.reverse) v.heading = std::atan2(-std::sin(v.heading), -std::cos(v.heading));  // + pi
  // Slow speed changes, never below 30 % of the mean (no stops: a stop would repeat sweeps).
  v.speed = cfg_.speed_mps * std::max(0.3, 1.0 + speed_field_(t, 0.0));
  return v;
}

void VehicleMotion::step(double dt) {
  const double s = cfg_.reverse ? std::max(s_start_, state_.s - state_.speed * dt)
                                 : std::min(s_end_, state_.s + state_.speed * dt);
  VehicleState next = make(state_.t + dt, s);
  double dh = next.heading - state_.heading;
  dh = std::atan2(std::sin(dh), std::cos(dh));
  next.yaw_rate = dh / dt;
  state_ = next;
}

bool VehicleMotion::finished() const { return cfg_.reverse ? state_.s <= s_start_ : state_.s >= s_end_; }

bool gpsPreset(const std::string& name, GpsModel* out) {
  GpsModel m;
  m.name = name;
  if (name == "rtk") {
    // RTK fixed solution: ~1.5 cm white, ~1 cm slowly wandering bias.
    m.white_sigma_m = 0.015;
    m.bias_sigma_m = 0.01;
    m.bias_tau_s = 30.0;
    m.rtk = true;
  } else if (name == "consumer") {
    // Single-frequency consumer receiver: ~0.7 m white, 1.5 m multipath/ionosphere bias
    // correlated over a minute (CEP ~2-3 m).
    m.white_sigma_m = 0.7;
    m.bias_sigma_m = 1.5;
    m.bias_tau_s = 60.0;
    m.rtk = false;
  } else {
    return false;
  }
  *out = m;
  return true;
}

GpsSimulator::GpsSimulator(const GpsModel& model, uint64_t run_seed) : m_(model), rng_(run_seed, 400) {}

double GpsSimulator::sigma() const { return std::hypot(m_.white_sigma_m, m_.bias_sigma_m); }

void GpsSimulator::measure(const geo::Point2& truth, double dt, double* e, double* n, double* alt) {
  if (first_) {  // start from the stationary distribution of the bias
    bx_ = m_.bias_sigma_m * rng_.normal();
    by_ = m_.bias_sigma_m * rng_.normal();
    bz_ = 1.5 * m_.bias_sigma_m * rng_.normal();
    first_ = false;
  } else {
    const double a = std::exp(-dt / m_.bias_tau_s), q = m_.bias_sigma_m * std::sqrt(1 - a * a);
    bx_ = a * bx_ + q * rng_.normal();
    by_ = a * by_ + q * rng_.normal();
    bz_ = a * bz_ + 1.5 * q * rng_.normal();
  }
  *e = truth.x + bx_ + m_.white_sigma_m * rng_.normal();
  *n = truth.y + by_ + m_.white_sigma_m * rng_.normal();
  *alt = m_.altitude_m + bz_ + 1.5 * m_.white_sigma_m * rng_.normal();  // vertical ~1.5x worse
}

OdometrySimulator::OdometrySimulator(uint64_t run_seed, double scale_sigma, double gyro_bias_sigma_deg_s) {
  Rng rng(run_seed, 500);
  scale_ = 1.0 + scale_sigma * rng.normal();  // tyre radius / pressure error
  bias_ = gyro_bias_sigma_deg_s * 3.141592653589793 / 180.0 * rng.normal();
}

void OdometrySimulator::integrate(const VehicleState& truth, double dt) {
  v_ = truth.speed * scale_;
  w_ = truth.yaw_rate + bias_;
  // Midpoint integration of the unicycle model.
  const double ym = yaw_ + 0.5 * w_ * dt;
  x_ += v_ * dt * std::cos(ym);
  y_ += v_ * dt * std::sin(ym);
  yaw_ += w_ * dt;
}

}  // namespace edenet::sim
