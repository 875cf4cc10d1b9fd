// One survey run over a world: sensor preset, weather condition, motion, GPS and
// odometry, receiver noise. Steps sweep by sweep (time-triggered at the sensor rate) and
// hands out everything a bag holds, all stamped from the simulation clock.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "edenet_localization/core/mounting.hpp"
#include "edenet_localization/core/sweep.hpp"
#include "edenet_localization/sim/kinematics.hpp"
#include "edenet_localization/sim/receiver.hpp"
#include "edenet_localization/sim/trace_synth.hpp"

namespace edenet::sim {

struct RunConfig {
  std::string sensor = "grounded";   ///< sensorPreset()
  std::string condition = "sunny";   ///< conditionPreset()
  std::string gps = "rtk";           ///< gpsPreset()
  uint64_t run_seed = 1;
  MotionConfig motion;               ///< speed_mps <= 0: the sensor's default speed
  NoiseRates noise;
  double gps_rate_hz = 10.0;
  double odom_rate_hz = 50.0;
  double epoch_s = 1700000000.0;     ///< stamp of the run's start (simulation clock)
  /// Suspension: antenna height bounce (std, correlation time) and roll (std in rad),
  /// both slow random fields of time; ground-coupled sensors (height < 0.1 m) skip them.
  double bounce_sigma_m = 0.01, bounce_corr_s = 0.25;
  double roll_sigma_rad = 0.005, roll_corr_s = 0.5;
  /// Where the array sits on the vehicle. The simulation moves the array; the truth, GPS
  /// and odometry a bag holds are the vehicle's (base frame), as on a real vehicle.
  edenet::Mounting mount;
  SynthParts parts;
};

struct GpsFix {
  double stamp = 0;
  double easting = 0, northing = 0, altitude = 0;
  geo::LatLon ll;
  double sigma_m = 0;
  bool rtk = true;
};

struct OdomSample {
  double stamp = 0;
  double x = 0, y = 0, yaw = 0, speed = 0, yaw_rate = 0;
};

struct SimStep {
  int index = 0;              ///< sweep trigger number
  bool dropped = false;       ///< the sweep was lost (no GprScan), the pose still holds
  edenet::Sweep sweep;        ///< valid unless dropped
  VehicleState truth;         ///< exact array-centre pose at the sweep's stamp
  edenet::PlanarPose base;    ///< the vehicle's pose then: truth with the mounting undone
  double stamp = 0;
  std::vector<GpsFix> gps;    ///< the vehicle's fixes stamped in [stamp, next sweep)
  std::vector<OdomSample> odom;  ///< the vehicle's odometry
};

class RunSimulator {
 public:
  /// Throws std::invalid_argument naming an unknown preset.
  RunSimulator(const World& world, const RunConfig& config);
  /// The next sweep trigger; false when the run has ended.
  bool next(SimStep* out);
  const SensorConfig& sensor() const { return sensor_; }
  const Condition& condition() const { return condition_; }
  const GpsModel& gpsModel() const { return gps_.model(); }
  const RunConfig& config() const { return cfg_; }
  const VehicleMotion& motion() const { return motion_; }
  const TraceSynth& synth() const { return *synth_; }
  /// Lateral offset of channel c in the array frame (left +), GprScan convention.
  double channelOffset(int c) const;

 private:
  void fillSweep(const VehicleState& v, edenet::Sweep* sweep);
  const World& world_;
  RunConfig cfg_;
  SensorConfig sensor_;
  Condition condition_;
  VehicleMotion motion_;
  Receiver receiver_;
  std::unique_ptr<TraceSynth> synth_;
  GpsSimulator gps_;
  RandomField bounce_, roll_;
  OdometrySimulator odom_;
  int index_ = 0;
  long gps_count_ = 0, odom_count_ = 0;
  double next_gps_ = 0, next_odom_ = 0, last_gps_ = 0;
  bool done_ = false;
};

/// Parses presets into (sensor, condition, gps); empty string when fine, else the error.
std::string resolvePresets(const RunConfig& config, SensorConfig* sensor, Condition* condition, GpsModel* gps);

}  // namespace edenet::sim
