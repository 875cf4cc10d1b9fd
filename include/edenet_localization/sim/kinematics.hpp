// How one run drives over the world: speed profile, lane offset with wander, start and
// end, and what the vehicle's GPS receiver and wheel odometry report.
#pragma once

#include <cstdint>
#include <string>

#include "edenet_localization/geo/polyline.hpp"
#include "edenet_localization/sim/random_field.hpp"
#include "edenet_localization/sim/rng.hpp"

namespace edenet::sim {

struct MotionConfig {
  double speed_mps = 0.0;          ///< mean speed; <= 0: the sensor preset's default
  double speed_variation = 0.15;   ///< relative std of the slow speed changes
  double speed_corr_s = 20.0;      ///< their correlation time
  double lane_offset_m = 0.0;      ///< mean lateral offset from the centre line (left +)
  double lane_wander_sigma_m = 0.05;
  double lane_wander_corr_m = 40.0;
  double start_m = 50.0;           ///< arc length where the run starts ...
  double start_jitter_m = 5.0;     ///< ... +- uniform jitter
  double length_m = 2000.0;        ///< distance driven
  /// Drive the stretch [start, start + length] the other way, from its far end back to its
  /// start (a road mapped eastbound driven westbound). The lane offset stays in the route's
  /// frame (left of the route's direction +), so the same lane is the same offset.
  bool reverse = false;
};

/// True state of the array centre at one instant.
struct VehicleState {
  double t = 0.0;       ///< s since the run's start
  double s = 0.0, l = 0.0;
  geo::Point2 p;        ///< UTM easting / northing
  double heading = 0.0; ///< rad, ENU yaw (0 = east, counter-clockwise)
  double speed = 0.0;   ///< m/s
  double yaw_rate = 0.0;
};

class VehicleMotion {
 public:
  VehicleMotion(const geo::Polyline& route, const MotionConfig& config, uint64_t run_seed);
  /// Advances by dt (forward Euler on s; the speed field is smooth on this scale).
  void step(double dt);
  const VehicleState& state() const { return state_; }
  bool finished() const;
  double startS() const { return s_start_; }
  double endS() const { return s_end_; }

 private:
  VehicleState make(double t, double s) const;
  const geo::Polyline& route_;
  MotionConfig cfg_;
  RandomField speed_field_, wander_field_;
  double s_start_ = 0.0, s_end_ = 0.0;
  VehicleState state_;
};

/// GNSS receiver errors: white noise plus a first-order Gauss-Markov bias per axis.
struct GpsModel {
  std::string name = "rtk";
  double white_sigma_m = 0.015, bias_sigma_m = 0.01, bias_tau_s = 30.0;
  double altitude_m = 20.0;
  bool rtk = true;
};
/// "rtk" | "consumer"; false if unknown.
bool gpsPreset(const std::string& name, GpsModel* out);

class GpsSimulator {
 public:
  GpsSimulator(const GpsModel& model, uint64_t run_seed);
  /// Measured easting/northing/altitude for the true position after dt seconds.
  void measure(const geo::Point2& truth, double dt, double* e, double* n, double* alt);
  const GpsModel& model() const { return m_; }
  double sigma() const;

 private:
  GpsModel m_;
  Rng rng_;
  double bx_ = 0, by_ = 0, bz_ = 0;
  bool first_ = true;
};

/// Wheel odometry: speed with a per-run scale error, yaw rate with a per-run gyro bias,
/// integrated in the odom frame that starts at the run's first pose (x forward).
class OdometrySimulator {
 public:
  OdometrySimulator(uint64_t run_seed, double scale_sigma = 0.01, double gyro_bias_sigma_deg_s = 0.02);
  void integrate(const VehicleState& truth, double dt);
  double x() const { return x_; }
  double y() const { return y_; }
  double yaw() const { return yaw_; }
  double speed() const { return v_; }
  double yawRate() const { return w_; }

 private:
  double scale_ = 1.0, bias_ = 0.0;
  double x_ = 0, y_ = 0, yaw_ = 0, v_ = 0, w_ = 0;
};

}  // namespace edenet::sim
