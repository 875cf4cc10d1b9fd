#include "edenet_localization/ros/localizer_ros.hpp"

#include <cmath>
#include <sstream>

#include "edenet_localization/ros/conversions.hpp"
#include "edenet_localization/ros/fault_counts.hpp"
#include "edenet_localization/ros/mounting_lookup.hpp"
#include "edenet_localization/ros/param_reader.hpp"

namespace edenet::node {
namespace {

// A sweep stamped this far from the node's clock is not a late sweep but a clock setup
// problem (a bag played without use_sim_time, an array with an unset clock): outputs and
// tf then carry stamps no tf consumer can use.
constexpr double kStampFarFromNowS = 10.0;
// A missing mounting transform is looked up again this often (a tf lookup per sweep at
// 126 Hz would cost more than the sweep).
constexpr double kMountLookupPeriodS = 1.0;
// The first sweep of a new array frame waits this long (wall) for its static transform: the
// tf listener's thread may not have handled a /tf_static published a moment before the
// first sweep (a bag replay's latched one). 0.5 s of sweeps fits the subscriber's queue.
constexpr double kMountFirstWaitS = 0.5;

std::unique_ptr<edenet::Localizer> makeLocalizer(const edenet::LocalizerConfig& params, std::string* weights_id) {
  edenet::LocalizerModel model = edenet::loadLocalizerModel(params);
  *weights_id = edenet::toHex(model.weights.fingerprint);
  return std::make_unique<edenet::Localizer>(params, model.weights, std::move(model.map));
}

}  // namespace

edenet::LocalizerConfig readLocalizerParams(const ros::NodeHandle& private_nh) {
  edenet::LocalizerConfig c = readNodeParams(private_nh, edenet::readLocalizerConfig);
  resolvePackageUrls(&c);
  return c;
}

LocalizerRos::LocalizerRos(ros::NodeHandle nh, ros::NodeHandle private_nh, const std::string& name)
    : name_(name),
      params_(readLocalizerParams(private_nh)),
      localizer_(makeLocalizer(params_, &weights_id_)),
      input_(localizer_.get()),
      sink_([this](const edenet::LocalizerInput::Pushed& p) {
        countPush(p.sweep, p.result);
        if (p.output) publish(*p.output);
        addBusy(p.push_ms);
      }),
      updater_(nh, private_nh, name) {
  updater_.setHardwareID("gpr");
  updater_.add("GPR input", this, &LocalizerRos::diagnoseInput);
  updater_.add("Rolling window", this, &LocalizerRos::diagnoseWindow);
  updater_.add("Localization", this, &LocalizerRos::diagnoseLocalization);
  input_rate_.last_wall = output_rate_.last_wall = ros::WallTime::now().toSec();

  localization_pub_ = nh.advertise<edenet_localization::Localization>("localization", 20);
  pose_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("localization/pose", 20);
  fix_pub_ = nh.advertise<sensor_msgs::NavSatFix>("localization/fix", 20);
  scan_sub_ = nh.subscribe("gpr/scan", 200, &LocalizerRos::scanCallback, this);
  odom_sub_ = nh.subscribe("odom", 200, &LocalizerRos::odomCallback, this);
  if (params_.gps_prior.enabled) fix_sub_ = nh.subscribe("gps/fix", 20, &LocalizerRos::fixCallback, this);
  advertiseAmclInterfaces(nh, private_nh);
  // The timer fires even when no scan arrives, so silence shows up as an error.
  diagnostics_timer_ = private_nh.createTimer(ros::Duration(params_.diagnostics_period_s), [this](const ros::TimerEvent&) {
    flushWhenInputStopped();
    updater_.force_update();
  });
  const edenet::DescriptorMap& map = localizer_->map();
  ROS_INFO_STREAM(name_ << ": map " << params_.map << " (" << map.size() << " entries, " << map.meta.runs.size()
                        << " runs, UTM zone " << map.meta.utm_zone << (map.meta.northern ? "N" : "S")
                        << "), weights " << params_.weights << "; listening on " << scan_sub_.getTopic()
                        << (localizer_->pipeline().distanceMode() ? " and " + odom_sub_.getTopic() : std::string()));
}

void LocalizerRos::scanCallback(const edenet_localization::GprScanConstPtr& msg) {
  ++received_;
  last_receipt_wall_ = ros::WallTime::now().toSec();
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    updateMounting(msg->header.frame_id);
    fromMsg(*msg, &sweep_);
    input_.addSweep(sweep_, sink_);
  }
}

void LocalizerRos::updateMounting(const std::string& frame) {
  if (frame == mount_frame_ && (mount_known_ || ros::WallTime::now().toSec() < next_mount_lookup_wall_)) return;
  next_mount_lookup_wall_ = ros::WallTime::now().toSec() + kMountLookupPeriodS;
  const bool new_frame = frame != mount_frame_;
  mount_frame_ = frame;
  edenet::Mounting m;
  std::string why = lookupMounting(tf_buffer_, params_.output.base_frame, frame, &m);
  for (const double until = ros::WallTime::now().toSec() + kMountFirstWaitS;
       new_frame && !why.empty() && ros::WallTime::now().toSec() < until;) {
    ros::WallDuration(0.005).sleep();
    why = lookupMounting(tf_buffer_, params_.output.base_frame, frame, &m);
  }
  mount_known_ = why.empty();
  mount_missing_ = !mount_known_;
  if (!mount_known_) {
    if (new_frame) {
      localizer_->setMounting({});
      ROS_WARN_STREAM(name_ << ": " << why << ": until it arrives the array is taken to be at " << params_.output.base_frame
                            << "'s origin (the poses are the array's)");
    }
    std::lock_guard<std::mutex> lock(messages_mutex_);
    mount_text_ = why;
    return;
  }
  localizer_->setMounting(m);
  std::ostringstream text;
  text << "'" << (frame.empty() ? params_.output.base_frame : frame) << "' at x " << m.x << " y " << m.y << " m, yaw " << m.yaw
       << " rad in '" << params_.output.base_frame << "'";
  ROS_INFO_STREAM(name_ << ": array " << text.str() << ": poses are of " << params_.output.base_frame);
  std::lock_guard<std::mutex> lock(messages_mutex_);
  mount_text_ = text.str();
}

void LocalizerRos::flushWhenInputStopped() {
  // Sweeps still waiting for odometry when no more sweeps come (the end of a bag, a
  // stopped array) go out with the distance there is, as localize_bag flushes at the end.
  if (ros::WallTime::now().toSec() - last_receipt_wall_ <= params_.odom_max_extrapolation_s) return;
  std::lock_guard<std::mutex> lock(input_mutex_);
  if (input_.waitingSweeps() > 0) input_.flush(sink_);
}

void LocalizerRos::addBusy(double ms) {
  std::lock_guard<std::mutex> lock(messages_mutex_);
  busy_max_ms_ = std::max(busy_max_ms_, ms);
  busy_sum_ms_ += ms;
  ++busy_count_;
}

void LocalizerRos::countPush(const edenet::Sweep& sweep, const edenet::PushResult& result) {
  if (!result.accepted) {
    ++rejected_[static_cast<size_t>(result.fault)];
    ROS_WARN_STREAM_THROTTLE(2.0, name_ << ": rejected GprScan (" << edenet::faultName(result.fault)
                                        << "): " << result.message);
    std::lock_guard<std::mutex> lock(messages_mutex_);
    last_reject_message_ = result.message;
    return;
  }
  if (accepted_++ == 0) first_accept_wall_ = ros::WallTime::now().toSec();
  last_stamp_ = sweep.stamp;
  window_fill_ = localizer_->pipeline().window().fill();
  if (window_fill_ >= 1.0) last_window_full_wall_ = ros::WallTime::now().toSec();
  if (result.reset != edenet::ResetReason::kNone) {
    ++resets_[static_cast<size_t>(result.reset)];
    ROS_WARN_STREAM_THROTTLE(2.0, name_ << ": window reset (" << edenet::resetReasonName(result.reset)
                                        << "): " << result.message);
    std::lock_guard<std::mutex> lock(messages_mutex_);
    last_reset_message_ = result.message;
  }
}

void LocalizerRos::publish(const edenet::LocalizerOutput& out) {
  ++outputs_;
  last_output_wall_ = ros::WallTime::now().toSec();
  confidence_ = out.estimate.confidence;
  status_ = static_cast<int>(out.estimate.status);
  const edenet::DescriptorMap& map = localizer_->map();
  const edenet::OutputConfig& o = params_.output;
  localization_pub_.publish(toLocalizationMsg(out, map, o.map_frame));
  publishParticlesThrottled(out.stamp);  // whatever the status: a lost filter is worth seeing
  const edenet::FilterStatus s = out.estimate.status;
  if (s != edenet::FilterStatus::kTracking && s != edenet::FilterStatus::kRelocalizing) return;
  pose_pub_.publish(toPoseMsg(out, o.map_frame));
  fix_pub_.publish(toNavSatFix(out, map.meta.utm_zone, map.meta.northern, o.base_frame));
  if (!o.publish_tf) return;
  edenet::PlanarPose odom;
  const bool have_odom = input_.odometryPoseAt(out.stamp, &odom);  // called with input_mutex_ held
  tf_.sendTransform(have_odom ? mapToOdom(out, odom, o.map_frame, o.odom_frame)
                              : mapToBase(out, o.map_frame, o.base_frame));
}

void LocalizerRos::odomCallback(const nav_msgs::OdometryConstPtr& msg) {
  ++odom_received_;
  const edenet::PlanarPose pose = fromMsg(*msg);
  edenet::OdometryFault fault;
  bool restarted = false;
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    fault = input_.addOdometry(pose, sink_, &restarted);
  }
  if (fault != edenet::OdometryFault::kNone) {
    ++odom_rejected_[static_cast<size_t>(fault)];
    ROS_WARN_STREAM_THROTTLE(2.0, name_ << ": rejected odometry (" << edenet::odometryFaultName(fault) << "): stamp "
                                        << pose.stamp << ", x " << pose.x << ", y " << pose.y << ", yaw " << pose.yaw);
    return;
  }
  last_odom_wall_ = ros::WallTime::now().toSec();
  if (restarted) ROS_WARN_STREAM_THROTTLE(2.0, name_ << ": odometry stamp went backwards; travelled distance restarts");
}

void LocalizerRos::fixCallback(const sensor_msgs::NavSatFixConstPtr& msg) {
  ++fixes_received_;
  edenet::FixUse use;
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    use = input_.addFix(fromMsg(*msg));
  }
  if (use != edenet::FixUse::kUsed) {
    ++fixes_ignored_;  // no fix, or outside UTM / too far from the map's zone
    return;
  }
  last_fix_wall_ = ros::WallTime::now().toSec();
}

void LocalizerRos::diagnoseInput(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const double now = ros::WallTime::now().toSec();
  const uint64_t received = received_;
  const double rate = input_rate_.update(received, now);

  const uint64_t rejected_total = addFaultCounts(status, "rejected ", rejected_, edenet::faultName);
  status.add("received", received);
  status.add("accepted", static_cast<uint64_t>(accepted_));
  status.add("rejected", rejected_total);
  status.add("input rate (Hz)", rate);
  status.add("expected rate (Hz)", params_.expected_rate_hz);
  status.add("odometry messages", static_cast<uint64_t>(odom_received_));
  const uint64_t odom_rejected_total =
      addFaultCounts(status, "odometry rejected ", odom_rejected_, edenet::odometryFaultName);
  const double odom_age = last_odom_wall_ > 0 ? now - last_odom_wall_ : INFINITY;
  if (localizer_->pipeline().distanceMode()) status.add("seconds since usable odometry", odom_age);
  const double fix_age = last_fix_wall_ > 0 ? now - last_fix_wall_ : INFINITY;
  if (params_.gps_prior.enabled) {
    status.add("gps fixes", static_cast<uint64_t>(fixes_received_));
    status.add("gps fixes ignored (no fix)", static_cast<uint64_t>(fixes_ignored_));
    status.add("seconds since usable gps fix", fix_age);
  }
  const double silence = received > 0 ? now - last_receipt_wall_ : INFINITY;
  status.add("seconds since last sweep", silence);
  const double stamp_age = ros::Time::now().toSec() - last_stamp_;
  if (received > 0) status.add("last sweep age (s)", stamp_age);
  std::string mounting;
  {
    std::lock_guard<std::mutex> lock(messages_mutex_);
    mounting = mount_text_;
    if (!last_reject_message_.empty()) status.add("last rejection", last_reject_message_);
    if (!mounting.empty()) status.add("array mounting", mounting);
  }

  // Faults since the previous update: the state now, not the history of the run.
  const uint64_t recent_rejected = rejected_total - reported_rejected_;
  const uint64_t recent_odom_rejected = odom_rejected_total - reported_odom_rejected_;
  reported_rejected_ = rejected_total;
  reported_odom_rejected_ = odom_rejected_total;

  const double low = params_.expected_rate_hz * (1.0 - params_.rate_tolerance);
  const double high = params_.expected_rate_hz * (1.0 + params_.rate_tolerance);
  if (silence > params_.input_timeout_s) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "no GprScan on %s for %.1f s",
                    scan_sub_.getTopic().c_str(), silence);
  } else if (localizer_->pipeline().distanceMode() && odom_received_ == 0) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "no odometry on %s (window_spacing_m > 0 needs it)",
                    odom_sub_.getTopic().c_str());
  } else if (localizer_->pipeline().distanceMode() && odom_age > params_.odom_timeout_s) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "no usable odometry on %s for %.1f s (%lu rejected)",
                    odom_sub_.getTopic().c_str(), odom_age, static_cast<unsigned long>(odom_rejected_total));
  } else if (mount_missing_) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%s: the poses are the array's, not the vehicle's",
                    mounting.c_str());
  } else if (recent_odom_rejected > 0) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%lu odometry messages rejected",
                    static_cast<unsigned long>(recent_odom_rejected));
  } else if (rate < low || rate > high) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "input rate %.1f Hz, expected %.1f Hz",
                    rate, params_.expected_rate_hz);
  } else if (recent_rejected > 0) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%lu sweeps rejected",
                    static_cast<unsigned long>(recent_rejected));
  } else if (accepted_ > 0 && std::fabs(stamp_age) > kStampFarFromNowS) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "sweep stamps are %.0f s from %s%s", stamp_age,
                    ros::Time::isSimTime() ? "the simulated clock" : "now",
                    ros::Time::isSimTime() ? "" : " (a bag replay? set use_sim_time and play it with --clock)");
  } else if (params_.gps_prior.enabled && fix_age > params_.gps_prior.max_age_s) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "no usable GPS fix for %.1f s (the prior is off)",
                    fix_age);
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
  const double now = ros::WallTime::now().toSec();
  const bool input_flowing = received_ > 0 && now - last_receipt_wall_ <= params_.input_timeout_s;
  const double filling_since = std::max(last_window_full_wall_.load(), first_accept_wall_.load());
  if (fill >= 1.0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "window full");
  } else if (input_flowing && filling_since > 0 && now - filling_since > params_.output_timeout_s) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR,
                    "window not full for %.1f s while sweeps arrive (%.0f%%; vehicle stationary, or sweeps rejected?)",
                    now - filling_since, 100.0 * fill);
  } else {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "window filling (%.0f%%)", 100.0 * fill);
  }
}

void LocalizerRos::diagnoseLocalization(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const double now = ros::WallTime::now().toSec();
  const uint64_t outputs = outputs_;
  const double rate = output_rate_.update(outputs, now);
  const auto filter_status = static_cast<edenet::FilterStatus>(status_.load());
  const double confidence = confidence_;
  const edenet::DescriptorMap& map = localizer_->map();
  status.add("status", outputs > 0 ? edenet::filterStatusName(filter_status) : "initializing");
  status.add("confidence", confidence);
  status.add("outputs", outputs);
  status.add("output rate (Hz)", rate);
  status.add("global searches", localizer_->globalSearches());
  status.add("initial poses applied", static_cast<uint64_t>(initial_poses_applied_));
  status.add("initial poses refused", static_cast<uint64_t>(initial_poses_refused_));
  status.add("reset requests", static_cast<uint64_t>(reset_requests_));
  status.add("global localization requests", static_cast<uint64_t>(global_localization_requests_));
  {
    std::lock_guard<std::mutex> lock(messages_mutex_);
    if (busy_count_ > 0) {  // otherwise keep reporting the last period that had sweeps
      reported_busy_mean_ms_ = busy_sum_ms_ / busy_count_;
      reported_busy_max_ms_ = busy_max_ms_;
    }
    if (!last_initial_pose_refusal_.empty()) status.add("last initial pose refusal", last_initial_pose_refusal_);
    status.add("processing mean (ms)", reported_busy_mean_ms_);
    status.add("processing max (ms)", reported_busy_max_ms_);
    busy_sum_ms_ = busy_max_ms_ = 0.0;
    busy_count_ = 0;
  }
  status.add("map", params_.map);
  status.add("map checksum", map.checksum);
  status.add("map entries", map.size());
  status.add("map runs", map.meta.runs.size());
  status.add("weights", params_.weights);
  status.add("weights fingerprint", weights_id_);
  const edenet::OutputConfig& o = params_.output;
  // Sweeps arriving and no estimate for output_timeout_s: the node is alive but silent
  // (a window that cannot fill, input it rejects). The last status would be stale.
  const bool input_flowing = received_ > 0 && now - last_receipt_wall_ <= params_.input_timeout_s;
  const double since_output = outputs > 0 ? now - last_output_wall_ : (first_accept_wall_ > 0 ? now - first_accept_wall_ : 0.0);
  status.add("seconds since last estimate", since_output);
  if (input_flowing && since_output > params_.output_timeout_s) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "no estimate for %.1f s while sweeps arrive%s",
                    since_output, outputs > 0 ? "" : " (window never filled)");
  } else if (outputs > 0 && !input_flowing) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "no input: last estimate (%s) is %.1f s old",
                    edenet::filterStatusName(filter_status), now - last_output_wall_.load());
  } else if (outputs == 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no estimate yet (window filling)");
  } else if (confidence < o.confidence_error) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "%s, confidence %.2f < %.2f",
                    edenet::filterStatusName(filter_status), confidence, o.confidence_error);
  } else if (confidence < o.confidence_warn) {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%s, confidence %.2f < %.2f",
                    edenet::filterStatusName(filter_status), confidence, o.confidence_warn);
  } else {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%s, confidence %.2f",
                    edenet::filterStatusName(filter_status), confidence);
  }
}

}  // namespace edenet::node
