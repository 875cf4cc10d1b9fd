// The one ROS wrapper behind both the localizer nodelet and the standalone node: holds
// every subscription, publisher, parameter and diagnostic; the algorithm is the ROS-free
// edenet::Localizer (scan core -> EDENet -> map search -> place filter).
//
// In:  gpr/scan (GprScan), odom (nav_msgs/Odometry; distance resampling, motion, tf),
//      gps/fix (sensor_msgs/NavSatFix; only with gps_prior: true, a weak prior).
// Out: localization (Localization), localization/pose (PoseWithCovarianceStamped in
//      map_frame), localization/fix (NavSatFix), tf map_frame -> odom_frame (with
//      odometry) or map_frame -> base_frame (without), /diagnostics.
// amcl's interfaces: initialpose (PoseWithCovarianceStamped in map_frame) seeds the
//      filter; services ~reset (forget everything) and ~global_localization (forget the
//      hypotheses, keep the window); ~particlecloud (PoseArray, at most 5 Hz, only while
//      someone listens) and ~map_entries (PoseArray, latched) for rviz.
// The array's mounting (GprScan frame_id -> base_frame) comes from tf, looked up for each
// new scan frame and retried once a second while missing (diagnostics WARN meanwhile:
// the poses are then the array's, not the vehicle's).
// Pose, fix and tf are published while the filter is TRACKING or RELOCALIZING; the
// Localization message for every estimate (LOST included). A sweep that arrives before
// the odometry covering its stamp waits for it (edenet::LocalizerInput), so the estimate
// may be published from the odometry callback.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/NavSatFix.h>
#include <std_srvs/Empty.h>

#include "edenet_localization/GprScan.h"
#include "edenet_localization/core/odometry_check.hpp"
#include "edenet_localization/core/rate_meter.hpp"
#include "edenet_localization/localize/localizer_input.hpp"
#include "edenet_localization/localize/localizer.hpp"
#include "edenet_localization/localize/localizer_config.hpp"
#include "edenet_localization/ros/localization_outputs.hpp"

namespace edenet::node {

/// Reads and validates the private namespace (keys of config/localizer.yaml); throws
/// ConfigError naming the parameter.
edenet::LocalizerConfig readLocalizerParams(const ros::NodeHandle& private_nh);

class LocalizerRos {
 public:
  /// Throws ConfigError (bad parameter) or std::exception on a weights/map problem.
  LocalizerRos(ros::NodeHandle nh, ros::NodeHandle private_nh, const std::string& name);

 private:
  void scanCallback(const edenet_localization::GprScanConstPtr& msg);
  void odomCallback(const nav_msgs::OdometryConstPtr& msg);
  void fixCallback(const sensor_msgs::NavSatFixConstPtr& msg);
  void publish(const edenet::LocalizerOutput& out);
  // amcl's interfaces (localizer_ros_amcl.cpp).
  void advertiseAmclInterfaces(ros::NodeHandle& nh, ros::NodeHandle& private_nh);
  void initialPoseCallback(const geometry_msgs::PoseWithCovarianceStampedConstPtr& msg);
  bool resetService(std_srvs::Empty::Request& request, std_srvs::Empty::Response& response);
  bool globalLocalizationService(std_srvs::Empty::Request& request, std_srvs::Empty::Response& response);
  void publishParticles(double stamp);  // with input_mutex_ held
  void publishParticlesThrottled(double stamp);  // with input_mutex_ held
  void showChange();  // after a seed or a service, with input_mutex_ held
  void countPush(const edenet::Sweep& sweep, const edenet::PushResult& result);
  void addBusy(double ms);
  void flushWhenInputStopped();
  void updateMounting(const std::string& frame);  // with input_mutex_ held
  void diagnoseInput(diagnostic_updater::DiagnosticStatusWrapper& status);
  void diagnoseWindow(diagnostic_updater::DiagnosticStatusWrapper& status);
  void diagnoseLocalization(diagnostic_updater::DiagnosticStatusWrapper& status);

  std::string name_;
  edenet::LocalizerConfig params_;
  std::string weights_id_;  // before localizer_: makeLocalizer() fills it while localizer_ is built
  std::unique_ptr<edenet::Localizer> localizer_;
  edenet::Sweep sweep_;  // reused per callback

  ros::Subscriber scan_sub_, odom_sub_, fix_sub_;
  ros::Publisher localization_pub_, pose_pub_, fix_pub_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_{tf_buffer_};
  std::string mount_frame_;             // guarded by input_mutex_: the scan frame last looked up
  bool mount_known_ = false;            // guarded by input_mutex_
  double next_mount_lookup_wall_ = 0.0; // guarded by input_mutex_
  std::string mount_text_;              // guarded by messages_mutex_: the mounting, or why it is missing
  std::atomic<bool> mount_missing_{false};
  // Every input goes through the ROS-free adapter that localize_bag feeds too; the
  // callbacks may run on several threads of a manager, so one mutex serialises it.
  edenet::LocalizerInput input_;  // guarded by input_mutex_
  edenet::LocalizerInput::Sink sink_;
  std::mutex input_mutex_;
  ros::Subscriber initial_pose_sub_;
  ros::ServiceServer reset_srv_, global_localization_srv_;
  ros::Publisher particles_pub_, map_entries_pub_;
  std::vector<edenet::PlaceFilter::ParticlePose> particles_;  // guarded by input_mutex_ (scratch)
  double last_particles_stamp_ = -INFINITY;                    // guarded by input_mutex_
  std::atomic<uint64_t> initial_poses_applied_{0}, initial_poses_refused_{0};
  std::atomic<uint64_t> reset_requests_{0}, global_localization_requests_{0};
  std::atomic<uint64_t> fixes_received_{0}, fixes_ignored_{0};
  std::atomic<uint64_t> odom_received_{0};
  std::array<std::atomic<uint64_t>, static_cast<size_t>(edenet::OdometryFault::kCount)> odom_rejected_{};
  // Wall clock of the last usable odometry sample, GPS fix and estimate (0: none yet): the
  // watchdogs compare them with now, so a source that stops shows up while it is silent.
  std::atomic<double> last_odom_wall_{0.0}, last_fix_wall_{0.0}, last_output_wall_{0.0};
  std::atomic<double> first_accept_wall_{0.0}, last_window_full_wall_{0.0};
  diagnostic_updater::Updater updater_;
  ros::Timer diagnostics_timer_;

  // Counters (the scan callback is never concurrent with itself; the diagnostics timer
  // and odometry may run on other threads of a multi-threaded manager).
  std::atomic<uint64_t> received_{0}, accepted_{0}, outputs_{0};
  std::array<std::atomic<uint64_t>, static_cast<size_t>(edenet::SweepFault::kCount)> rejected_{};
  std::array<std::atomic<uint64_t>, static_cast<size_t>(edenet::ResetReason::kCount)> resets_{};
  std::atomic<double> last_receipt_wall_{0.0};
  std::atomic<double> last_stamp_{0.0};
  std::atomic<double> window_fill_{0.0};
  std::atomic<double> confidence_{0.0};
  std::atomic<int> status_{0};
  edenet::RateMeter input_rate_, output_rate_;  // only the diagnostics timer uses them
  // Totals at the previous diagnostics update (diagnostics timer only): faults are judged
  // on what happened since then, so one rejected sweep at start does not WARN for good.
  uint64_t reported_rejected_ = 0, reported_odom_rejected_ = 0;
  // Guarded by messages_mutex_: the last fault texts, per-sweep processing time since the
  // last diagnostics.
  std::string last_reset_message_, last_reject_message_, last_initial_pose_refusal_;
  double busy_max_ms_ = 0.0, busy_sum_ms_ = 0.0;
  double reported_busy_mean_ms_ = 0.0, reported_busy_max_ms_ = 0.0;
  uint64_t busy_count_ = 0;
  std::mutex messages_mutex_;
};

}  // namespace edenet::node
