// The one ROS wrapper behind both the localizer nodelet and the standalone node: holds
// every subscription, parameter and diagnostic; the algorithms live in the core library.
//
// This release runs the front end of the localizer: each GprScan is validated,
// preprocessed and pushed into the rolling window (resampled by the travelled distance
// from `odom` when window_spacing_m > 0), and window fill, resets and rejected sweeps are
// reported on /diagnostics. EDENet retrieval, the pose filter and the pose
// outputs are added by later releases (see README, "Status").
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <array>
#include <atomic>
#include <mutex>
#include <memory>
#include <string>

#include <nav_msgs/Odometry.h>

#include "edenet_localization/GprScan.h"
#include "edenet_localization/core/localizer_config.hpp"
#include "edenet_localization/core/scan_pipeline.hpp"
#include "edenet_localization/core/travelled_distance.hpp"

namespace edenet_ros {

/// Reads and validates the private namespace (keys of config/localizer.yaml); throws
/// ConfigError naming the parameter.
edenet::LocalizerConfig readLocalizerParams(const ros::NodeHandle& private_nh);

class LocalizerRos {
 public:
  /// Throws ConfigError (bad parameter) or std::exception on a structural problem.
  LocalizerRos(ros::NodeHandle nh, ros::NodeHandle private_nh, const std::string& name);

 private:
  void scanCallback(const edenet_localization::GprScanConstPtr& msg);
  void odomCallback(const nav_msgs::OdometryConstPtr& msg);
  void diagnoseInput(diagnostic_updater::DiagnosticStatusWrapper& status);
  void diagnoseWindow(diagnostic_updater::DiagnosticStatusWrapper& status);

  std::string name_;
  edenet::LocalizerConfig params_;
  edenet::ScanPipeline pipeline_;
  edenet::Sweep sweep_;  // reused per callback

  ros::Subscriber scan_sub_, odom_sub_;
  edenet::TravelledDistance travelled_;  // guarded by odom_mutex_
  std::mutex odom_mutex_;
  std::atomic<uint64_t> odom_received_{0};
  diagnostic_updater::Updater updater_;
  ros::Timer diagnostics_timer_;

  // Counters (callbacks and the diagnostics timer share one spinner thread in both the
  // node and a single-threaded manager; atomics keep a multi-threaded manager safe).
  std::atomic<uint64_t> received_{0}, accepted_{0};
  std::array<std::atomic<uint64_t>, static_cast<size_t>(edenet::SweepFault::kCount)> rejected_{};
  std::array<std::atomic<uint64_t>, static_cast<size_t>(edenet::ResetReason::kCount)> resets_{};
  std::atomic<double> last_receipt_wall_{0.0};
  std::atomic<double> last_stamp_{0.0};
  std::atomic<double> window_fill_{0.0};
  uint64_t received_at_last_diag_ = 0;
  double last_diag_wall_ = 0.0;
  std::string last_reset_message_, last_reject_message_;
  std::mutex messages_mutex_;
};

}  // namespace edenet_ros
