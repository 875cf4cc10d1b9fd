#include "edenet_localization/sim/run.hpp"

#include <cmath>
#include <stdexcept>

namespace edenet::sim {

std::string resolvePresets(const RunConfig& c, SensorConfig* sensor, Condition* condition, GpsModel* gps) {
  if (!sensorPreset(c.sensor, sensor)) return "sensor = '" + c.sensor + "': allowed grounded | cmu";
  if (!conditionPreset(c.condition, condition))
    return "condition = '" + c.condition + "': allowed sunny | rainy | snowy";
  if (!gpsPreset(c.gps, gps)) return "gps = '" + c.gps + "': allowed rtk | consumer";
  return "";
}

namespace {
RunConfig checked(const RunConfig& c) {
  SensorConfig s;
  Condition k;
  GpsModel g;
  const std::string err = resolvePresets(c, &s, &k, &g);
  if (!err.empty()) throw std::invalid_argument(err);
  RunConfig out = c;
  if (out.motion.speed_mps <= 0) out.motion.speed_mps = s.default_speed_mps;
  return out;
}
SensorConfig sensorOf(const RunConfig& c) {
  SensorConfig s;
  sensorPreset(c.sensor, &s);
  return s;
}
Condition conditionOf(const RunConfig& c) {
  Condition k;
  conditionPreset(c.condition, &k);
  return k;
}
GpsModel gpsOf(const RunConfig& c) {
  GpsModel g;
  gpsPreset(c.gps, &g);
  return g;
}
}  // namespace

RunSimulator::RunSimulator(const World& world, const RunConfig& config)
    : world_(world),
      cfg_(checked(config)),
      sensor_(sensorOf(cfg_)),
      condition_(conditionOf(cfg_)),
      motion_(world.route(), cfg_.motion, cfg_.run_seed),
      receiver_(sensor_, cfg_.noise, cfg_.run_seed),
      gps_(gpsOf(cfg_), cfg_.run_seed),
      bounce_(cfg_.run_seed, 305, cfg_.bounce_sigma_m, cfg_.bounce_corr_s, 1.0),
      roll_(cfg_.run_seed, 306, cfg_.roll_sigma_rad, cfg_.roll_corr_s, 1.0),
      odom_(cfg_.run_seed) {
  synth_ = std::make_unique<TraceSynth>(world_, sensor_, condition_, receiver_.channelDelays(), cfg_.parts);
}

double RunSimulator::channelOffset(int c) const {
  return (0.5 * (sensor_.channels - 1) - c) * sensor_.channel_spacing_m;
}

void RunSimulator::fillSweep(const VehicleState& v, edenet::Sweep* sw) {
  const int C = sensor_.channels, D = sensor_.samples;
  sw->stamp = cfg_.epoch_s + v.t;
  sw->channels = C;
  sw->samples = D;
  sw->sample_interval_ns = sensor_.sample_interval_ns;
  sw->channel_spacing_m = sensor_.channel_spacing_m;
  sw->data.assign(static_cast<size_t>(C) * D, 0.0f);
  const double lx = -std::sin(v.heading), ly = std::cos(v.heading);  // array's left axis
  const double dpsi = v.heading - world_.route().at(v.s).heading;
  const bool sprung = sensor_.antenna_height_m >= 0.1;  // a cart-borne sled rides the ground
  const double bounce = sprung ? bounce_(v.t, 0.0) : 0.0, roll = sprung ? roll_(v.t, 0.0) : 0.0;
  for (int c = 0; c < C; ++c) {
    const double y = channelOffset(c);
    const geo::Point2 p{v.p.x + lx * y, v.p.y + ly * y};
    synth_->channel(c, v.s, v.s - y * std::sin(dpsi), v.l + y * std::cos(dpsi), p,
                    sw->data.data() + static_cast<size_t>(c) * D, bounce + roll * y);
  }
  receiver_.process(v.t, sw->data.data());
}

bool RunSimulator::next(SimStep* out) {
  if (done_) return false;
  const double dt = 1.0 / sensor_.sweep_rate_hz;
  if (index_ > 0) motion_.step(dt);
  const VehicleState v = motion_.state();
  out->index = index_;
  out->truth = v;
  out->stamp = cfg_.epoch_s + v.t;
  out->base = edenet::basePose({out->stamp, v.p.x, v.p.y, v.heading}, cfg_.mount);
  out->dropped = receiver_.dropped(v.t);
  if (!out->dropped) fillSweep(v, &out->sweep);
  // GPS fixes and odometry samples due before the next trigger, at their own exact
  // times, extrapolated from this sweep's state (the next step is not computed yet).
  out->gps.clear();
  out->odom.clear();
  while (next_gps_ < v.t + dt - 1e-12) {
    VehicleState g = v;  // within one sweep period (8 ms) the motion is taken as constant
    const double tau = next_gps_ - v.t;
    g.p.x += v.speed * tau * std::cos(v.heading);
    g.p.y += v.speed * tau * std::sin(v.heading);
    const edenet::PlanarPose antenna = edenet::basePose({0.0, g.p.x, g.p.y, v.heading}, cfg_.mount);  // on the vehicle
    GpsFix f;
    f.stamp = cfg_.epoch_s + next_gps_;
    gps_.measure({antenna.x, antenna.y}, next_gps_ - last_gps_, &f.easting, &f.northing, &f.altitude);
    f.ll = geo::toLatLon({world_.utmZone(), world_.utmNorth(), f.easting, f.northing});
    f.sigma_m = gps_.sigma();
    f.rtk = gps_.model().rtk;
    out->gps.push_back(f);
    last_gps_ = next_gps_;
    next_gps_ = ++gps_count_ / cfg_.gps_rate_hz;  // n / rate: no accumulated rounding
  }
  while (next_odom_ < v.t + dt - 1e-12) {
    odom_.integrate(v, 1.0 / cfg_.odom_rate_hz);
    OdomSample o;
    o.stamp = cfg_.epoch_s + next_odom_;
    // Dead reckoning of the array's motion, reported for the vehicle that carries it.
    const edenet::PlanarPose base = edenet::basePose({0.0, odom_.x(), odom_.y(), odom_.yaw()}, cfg_.mount);
    o.x = base.x;
    o.y = base.y;
    o.yaw = base.yaw;
    o.speed = odom_.speed();
    o.yaw_rate = odom_.yawRate();
    out->odom.push_back(o);
    next_odom_ = ++odom_count_ / cfg_.odom_rate_hz;
  }
  ++index_;
  if (motion_.finished()) done_ = true;
  return true;
}

}  // namespace edenet::sim
