#include "edenet_localization/ros/localizer_ros.hpp"

#include <cmath>
#include <sstream>

#include "edenet_localization/ros/conversions.hpp"
#include "edenet_localization/ros/param_reader.hpp"

namespace edenet_ros {

edenet::LocalizerConfig readLocalizerParams(const ros::NodeHandle& private_nh) {
  const RosParamSource source(private_nh);
  edenet::ParamReader p(source);
  const edenet::LocalizerConfig c = edenet::readLocalizerConfig(p);
  p.accept("diagnostic_period");  // read by diagnostic_updater itself
  p.rejectUnknownKeys();
  return c;
}

LocalizerRos::LocalizerRos(ros::NodeHandle nh, ros::NodeHandle private_nh, const std::string& name)
    : name_(name),
      params_(readLocalizerParams(private_nh)),
      pipeline_(params_.preprocess, params_.window),
      travelled_(5.0, params_.odom_max_extrapolation_s),
      updater_(nh, private_nh, name) {
  updater_.setHardwareID("gpr");
  updater_.add("GPR input", this, &LocalizerRos::diagnoseInput);
  updater_.add("Rolling window", this, &LocalizerRos::diagnoseWindow);
  last_diag_wall_ = ros::WallTime::now().toSec();

  scan_sub_ = nh.subscribe("gpr/scan", 200, &LocalizerRos::scanCallback, this);
  if (pipeline_.distanceMode()) {
    odom_sub_ = nh.subscribe("odom", 200, &LocalizerRos::odomCallback, this);
  }
  // The timer fires even when no scan arrives, so silence shows up as an error.
  diagnostics_timer_ = private_nh.createTimer(ros::Duration(params_.diagnostics_period_s),
                                              [this](const ros::TimerEvent&) { updater_.force_update(); });
  ROS_INFO_STREAM(name_ << ": listening on " << scan_sub_.getTopic() << ", window "
                        << params_.window.length << " sweeps x " << params_.preprocess.depth_bins
                        << " depth bins");
}

void LocalizerRos::scanCallback(const edenet_localization::GprScanConstPtr& msg) {
  ++received_;
  last_receipt_wall_ = ros::WallTime::now().toSec();
  fromMsg(*msg, &sweep_);
  double distance = edenet::ScanPipeline::kNoDistance;
  if (pipeline_.distanceMode()) {
    std::lock_guard<std::mutex> lock(odom_mutex_);
    if (!travelled_.at(sweep_.stamp, &distance)) distance = edenet::ScanPipeline::kNoDistance;
  }
  const edenet::PushResult result = pipeline_.push(sweep_, distance);
  if (!result.accepted) {
    ++rejected_[static_cast<size_t>(result.fault)];
    ROS_WARN_STREAM_THROTTLE(2.0, name_ << ": rejected GprScan (" << edenet::faultName(result.fault)
                                        << "): " << result.message);
    std::lock_guard<std::mutex> lock(messages_mutex_);
    last_reject_message_ = result.message;
    return;
  }
  ++accepted_;
  last_stamp_ = sweep_.stamp;
  if (result.reset != edenet::ResetReason::kNone) {
    ++resets_[static_cast<size_t>(result.reset)];
    ROS_WARN_STREAM_THROTTLE(2.0, name_ << ": window reset (" << edenet::resetReasonName(result.reset)
                                        << "): " << result.message);
    std::lock_guard<std::mutex> lock(messages_mutex_);
    last_reset_message_ = result.message;
  }
  window_fill_ = pipeline_.window().fill();
}

void LocalizerRos::odomCallback(const nav_msgs::OdometryConstPtr& msg) {
  ++odom_received_;
  std::lock_guard<std::mutex> lock(odom_mutex_);
  if (!travelled_.add(msg->header.stamp.toSec(), msg->pose.pose.position.x, msg->pose.pose.position.y)) {
    ROS_WARN_STREAM_THROTTLE(2.0, name_ << ": odometry stamp went backwards; travelled distance restarts");
  }
}

void LocalizerRos::diagnoseInput(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const double now = ros::WallTime::now().toSec();
  const uint64_t received = received_;
  const double elapsed = now - last_diag_wall_;
  const double rate = elapsed > 0 ? (received - received_at_last_diag_) / elapsed : 0.0;
  received_at_last_diag_ = received;
  last_diag_wall_ = now;

  uint64_t rejected_total = 0;
  for (size_t f = 1; f < rejected_.size(); ++f) {
    const uint64_t n = rejected_[f];
    rejected_total += n;
    status.add(std::string("rejected ") + edenet::faultName(static_cast<edenet::SweepFault>(f)), n);
  }
  status.add("received", received);
  status.add("accepted", static_cast<uint64_t>(accepted_));
  status.add("rejected", rejected_total);
  status.add("input rate (Hz)", rate);
  status.add("expected rate (Hz)", params_.expected_rate_hz);
  if (pipeline_.distanceMode()) status.add("odometry messages", static_cast<uint64_t>(odom_received_));
  const double silence = received > 0 ? now - last_receipt_wall_ : INFINITY;
  status.add("seconds since last sweep", silence);
  if (received > 0) status.add("last sweep age (s)", ros::Time::now().toSec() - last_stamp_);
  {
    std::lock_guard<std::mutex> lock(messages_mutex_);
    if (!last_reject_message_.empty()) status.add("last rejection", last_reject_message_);
  }

  const double low = params_.expected_rate_hz * (1.0 - params_.rate_tolerance);
  const double high = params_.expected_rate_hz * (1.0 + params_.rate_tolerance);
  if (silence > params_.input_timeout_s) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "no GprScan on %s for %.1f s",
                    scan_sub_.getTopic().c_str(), silence);
  } else if (rate < low || rate > high) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "input rate %.1f Hz, expected %.1f Hz",
                    rate, params_.expected_rate_hz);
  } else if (rejected_total > 0) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%lu sweeps rejected",
                    static_cast<unsigned long>(rejected_total));
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "receiving sweeps");
  }
}

void LocalizerRos::diagnoseWindow(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const double fill = window_fill_;
  status.add("window fill (%)", 100.0 * fill);
  status.add("window length", params_.window.length);
  status.add("depth bins", params_.preprocess.depth_bins);
  uint64_t resets_total = 0;
  for (size_t r = 1; r < resets_.size(); ++r) {
    const uint64_t n = resets_[r];
    resets_total += n;
    status.add(std::string("resets ") + edenet::resetReasonName(static_cast<edenet::ResetReason>(r)), n);
  }
  status.add("resets", resets_total);
  {
    std::lock_guard<std::mutex> lock(messages_mutex_);
    if (!last_reset_message_.empty()) status.add("last reset", last_reset_message_);
  }
  if (fill >= 1.0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "window full");
  } else {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "window filling (%.0f%%)", 100.0 * fill);
  }
}

}  // namespace edenet_ros
