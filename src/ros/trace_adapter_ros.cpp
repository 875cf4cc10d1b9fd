#include "edenet_localization/ros/trace_adapter_ros.hpp"

#include <ros/serialization.h>
#include <std_msgs/Float32MultiArray.h>
#include <std_msgs/Int16MultiArray.h>

#include <cmath>

#include "edenet_localization/GprScan.h"
#include "edenet_localization/ros/conversions.hpp"
#include "edenet_localization/ros/fault_counts.hpp"
#include "edenet_localization/ros/mounting_lookup.hpp"
#include "edenet_localization/ros/param_reader.hpp"

namespace edenet::node {
namespace {

// A driver that stops for this long is reported as silent (GPR drivers send tens to
// hundreds of traces a second).
constexpr double kInputTimeoutS = 2.0;

edenet::TraceLayout layoutOf(const std_msgs::MultiArrayLayout& layout) {
  edenet::TraceLayout out;
  out.data_offset = layout.data_offset;
  for (const std_msgs::MultiArrayDimension& d : layout.dim) out.dims.push_back({d.size, d.stride});
  return out;
}

template <typename M>
bool isType(const topic_tools::ShapeShifter& msg) {
  return msg.getDataType() == ros::message_traits::datatype<M>() && msg.getMD5Sum() == ros::message_traits::md5sum<M>();
}

}  // namespace

edenet::TraceConfig readTraceAdapterParams(const ros::NodeHandle& private_nh) {
  return readNodeParams(private_nh, edenet::readTraceConfig);
}

TraceAdapterRos::TraceAdapterRos(ros::NodeHandle nh, ros::NodeHandle private_nh, const std::string& name)
    : name_(name), config_(readTraceAdapterParams(private_nh)), updater_(nh, private_nh, name) {
  updater_.setHardwareID("gpr");
  updater_.add("GPR driver input", this, &TraceAdapterRos::diagnose);
  input_rate_.last_wall = ros::WallTime::now().toSec();
  scan_pub_ = nh.advertise<edenet_localization::GprScan>("gpr/scan", 200);
  trace_sub_ = nh.subscribe("traces", 200, &TraceAdapterRos::traceCallback, this);
  if (!config_.base_frame.empty()) {
    mount_tf_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
    mount_tf_->sendTransform(
        mountingTransform(config_.mount, config_.base_frame, config_.frame_id, ros::Time::now()));
  }
  double period = 1.0;
  private_nh.param("diagnostic_period", period, period);
  // The timer fires even when no trace arrives, so silence shows up as an error.
  diagnostics_timer_ = private_nh.createTimer(ros::Duration(period > 0 ? period : 1.0),
                                              [this](const ros::TimerEvent&) { updater_.force_update(); });
  ROS_INFO_STREAM(name_ << ": " << trace_sub_.getTopic() << " -> " << scan_pub_.getTopic() << " ("
                        << config_.channels << " channel(s), " << config_.sample_interval_ns << " ns/sample, scale "
                        << config_.scale << ")");
}

const TraceAdapterRos::InputType& TraceAdapterRos::inputType(const topic_tools::ShapeShifter& msg) {
  const std::string key = msg.getDataType() + " " + msg.getMD5Sum();
  auto known = types_.find(key);
  if (known != types_.end()) return known->second;
  InputType type;
  std::string why;
  if (isType<std_msgs::Float32MultiArray>(msg)) {
    type.kind = Kind::kFloat32Array;
  } else if (isType<std_msgs::Int16MultiArray>(msg)) {
    type.kind = Kind::kInt16Array;
  } else {
    const edenet::HeaderTraceShape shape = edenet::headerTraceShape(msg.getMessageDefinition());
    type.kind = shape.matches ? Kind::kHeaderTrace : Kind::kUnsupported;
    type.extra_fields = shape.extra_fields;
    why = shape.why;
  }
  std::lock_guard<std::mutex> lock(messages_mutex_);
  if (type.kind == Kind::kUnsupported) {
    // Once per type: every message of it would say the same.
    ROS_ERROR_STREAM(name_ << ": " << trace_sub_.getTopic() << " carries " << msg.getDataType()
                           << ", which cannot be read as GPR traces (" << why
                           << "); supported: std_msgs/Float32MultiArray, std_msgs/Int16MultiArray, "
                              "Header + float32[] (e.g. GPRTrace). Its messages are dropped.");
    last_unsupported_ = msg.getDataType();
  } else {
    ROS_INFO_STREAM(name_ << ": reading " << msg.getDataType() << " from " << trace_sub_.getTopic());
    input_types_ += (input_types_.empty() ? "" : ", ") + msg.getDataType();
  }
  return types_.emplace(key, type).first->second;
}

void TraceAdapterRos::traceCallback(const topic_tools::ShapeShifter::ConstPtr& msg) {
  ++received_;
  last_receipt_wall_ = ros::WallTime::now().toSec();
  const InputType& type = inputType(*msg);
  if (type.kind == Kind::kUnsupported) {
    ++unsupported_;
    return;
  }
  ros::Time stamp;
  std::string frame_id = config_.frame_id;
  edenet::TraceResult result;
  try {
    result = convert(*msg, type.kind, type.extra_fields, &stamp, &frame_id);
  } catch (const std::exception& e) {  // bytes that do not deserialise as their type says
    result = {edenet::TraceFault::kMalformed, e.what()};
  }
  if (!result.ok()) {
    ++rejected_[static_cast<size_t>(result.fault)];
    ROS_WARN_STREAM_THROTTLE(2.0, name_ << ": dropped " << msg->getDataType() << " ("
                                        << edenet::traceFaultName(result.fault) << "): " << result.message);
    std::lock_guard<std::mutex> lock(messages_mutex_);
    last_reject_message_ = std::string(edenet::traceFaultName(result.fault)) + ": " + result.message;
    return;
  }
  edenet_localization::GprScanPtr scan = toMsg(sweep_, frame_id);
  scan->header.stamp = stamp;  // exact: the sweep's double stamp rounds the nanoseconds
  scan_pub_.publish(scan);
  ++published_;
}

edenet::TraceResult TraceAdapterRos::convert(const topic_tools::ShapeShifter& msg, Kind kind, bool extra_fields,
                                             ros::Time* stamp, std::string* frame_id) {
  switch (kind) {
    case Kind::kFloat32Array: {
      // MultiArrays have no header: the sweep is stamped when it arrives.
      *stamp = ros::Time::now();
      const auto array = msg.instantiate<std_msgs::Float32MultiArray>();
      return edenet::traceToSweep(array->data.data(), array->data.size(), layoutOf(array->layout), config_,
                                  stamp->toSec(), &sweep_);
    }
    case Kind::kInt16Array: {
      *stamp = ros::Time::now();
      const auto array = msg.instantiate<std_msgs::Int16MultiArray>();
      return edenet::traceToSweep(array->data.data(), array->data.size(), layoutOf(array->layout), config_,
                                  stamp->toSec(), &sweep_);
    }
    case Kind::kHeaderTrace: {
      bytes_.resize(msg.size());
      ros::serialization::OStream out(bytes_.data(), static_cast<uint32_t>(bytes_.size()));
      msg.write(out);
      edenet::TraceResult decoded =
          edenet::decodeHeaderTrace(bytes_.data(), bytes_.size(), extra_fields, &header_trace_);
      if (!decoded.ok()) return decoded;
      stamp->sec = header_trace_.stamp_sec;  // as the driver stamped it (a subscriber of its type sees the same)
      stamp->nsec = header_trace_.stamp_nsec;
      if (!header_trace_.frame_id.empty()) *frame_id = header_trace_.frame_id;
      const std::vector<float>& t = header_trace_.trace;
      return edenet::traceToSweep(t.data(), t.size(), edenet::TraceLayout{}, config_, stamp->toSec(), &sweep_);
    }
    case Kind::kUnsupported: break;
  }
  return {edenet::TraceFault::kMalformed, "unsupported type"};
}

void TraceAdapterRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const double now = ros::WallTime::now().toSec();
  const uint64_t received = received_, published = published_, unsupported = unsupported_;
  const uint64_t rejected = addFaultCounts(status, "rejected ", rejected_, edenet::traceFaultName);
  status.add("received", received);
  status.add("published", published);
  status.add("rejected", rejected);
  status.add("unsupported type messages", unsupported);
  status.add("input rate (Hz)", input_rate_.update(received, now));
  const double silence = received > 0 ? now - last_receipt_wall_ : INFINITY;
  status.add("seconds since last message", silence);
  std::string unsupported_type;
  {
    std::lock_guard<std::mutex> lock(messages_mutex_);
    status.add("input types", input_types_.empty() ? std::string("none yet") : input_types_);
    if (!last_reject_message_.empty()) status.add("last rejection", last_reject_message_);
    unsupported_type = last_unsupported_;
  }

  // Judged on what happened since the previous update: the state now, not the run's history.
  const uint64_t recent_received = received - reported_received_;
  const uint64_t recent_published = published - reported_published_;
  const uint64_t recent_rejected = rejected - reported_rejected_;
  const uint64_t recent_unsupported = unsupported - reported_unsupported_;
  reported_received_ = received;
  reported_published_ = published;
  reported_rejected_ = rejected;
  reported_unsupported_ = unsupported;

  using diagnostic_msgs::DiagnosticStatus;
  if (recent_unsupported > 0) {
    status.summaryf(DiagnosticStatus::ERROR, "%lu messages of unsupported type %s on %s dropped",
                    static_cast<unsigned long>(recent_unsupported), unsupported_type.c_str(),
                    trace_sub_.getTopic().c_str());
  } else if (silence > kInputTimeoutS) {
    status.summaryf(DiagnosticStatus::ERROR, "no trace message on %s for %.1f s", trace_sub_.getTopic().c_str(),
                    silence);
  } else if (recent_received > 0 && recent_published == 0) {
    status.summaryf(DiagnosticStatus::ERROR, "every message rejected (%lu)",
                    static_cast<unsigned long>(recent_rejected));
  } else if (recent_rejected > 0) {
    status.summaryf(DiagnosticStatus::WARN, "%lu messages rejected", static_cast<unsigned long>(recent_rejected));
  } else {
    status.summary(DiagnosticStatus::OK, "publishing sweeps");
  }
}

}  // namespace edenet::node
