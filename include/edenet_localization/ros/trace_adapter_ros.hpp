// The one ROS wrapper behind the trace adapter nodelet and node: turns a GPR driver's
// trace messages into GprScan for the localizer. The conversion itself is ROS-free
// (core/trace_layout.hpp, core/header_trace.hpp).
//
// In:  traces, any type, recognised per publisher at run time (topic_tools::ShapeShifter):
//      std_msgs/Float32MultiArray, std_msgs/Int16MultiArray (one sweep each, stamped at
//      receipt), or any message whose definition starts with `Header` + `float32[]` (e.g.
//      the Noggin driver's GPRTrace; read from its bytes, no dependency on its package).
// Out: gpr/scan (GprScan), /diagnostics (input rate, rejections by reason).
// Parameters: core/trace_config.hpp (docs/trace_adapter.md).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <topic_tools/shape_shifter.h>

#include <array>
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "edenet_localization/core/header_trace.hpp"
#include "edenet_localization/core/rate_meter.hpp"
#include "edenet_localization/core/trace_config.hpp"
#include "edenet_localization/core/trace_layout.hpp"

namespace edenet::node {

/// Reads and validates the private namespace; throws ConfigError naming the parameter.
edenet::TraceConfig readTraceAdapterParams(const ros::NodeHandle& private_nh);

class TraceAdapterRos {
 public:
  /// Throws ConfigError on a bad or missing parameter.
  TraceAdapterRos(ros::NodeHandle nh, ros::NodeHandle private_nh, const std::string& name);

 private:
  enum class Kind { kFloat32Array, kInt16Array, kHeaderTrace, kUnsupported };
  struct InputType {
    Kind kind = Kind::kUnsupported;
    bool extra_fields = false;  // kHeaderTrace: fields after the trace
  };

  void traceCallback(const topic_tools::ShapeShifter::ConstPtr& msg);
  // What a publisher's type is, decided (and an unsupported one reported) once per type.
  const InputType& inputType(const topic_tools::ShapeShifter& msg);
  edenet::TraceResult convert(const topic_tools::ShapeShifter& msg, Kind kind, bool extra_fields,
                              ros::Time* stamp, std::string* frame_id);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  std::string name_;
  edenet::TraceConfig config_;
  ros::Subscriber trace_sub_;
  ros::Publisher scan_pub_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> mount_tf_;  // with base_frame set
  diagnostic_updater::Updater updater_;
  ros::Timer diagnostics_timer_;

  // Only the trace callback uses these (roscpp never runs one subscription's callback
  // concurrently with itself).
  std::map<std::string, InputType> types_;  // by "datatype md5sum"
  edenet::Sweep sweep_;
  edenet::HeaderTrace header_trace_;
  std::vector<uint8_t> bytes_;

  // Shared with the diagnostics timer, which may run on another thread of a manager.
  std::atomic<uint64_t> received_{0}, published_{0}, unsupported_{0};
  std::array<std::atomic<uint64_t>, static_cast<size_t>(edenet::TraceFault::kCount)> rejected_{};
  std::atomic<double> last_receipt_wall_{0.0};
  std::mutex messages_mutex_;  // guards the strings below
  std::string input_types_, last_reject_message_, last_unsupported_;

  // Diagnostics timer only: totals at the previous update, so a fault is reported for the
  // update after it and not for the rest of the run.
  edenet::RateMeter input_rate_;
  uint64_t reported_received_ = 0, reported_published_ = 0, reported_rejected_ = 0, reported_unsupported_ = 0;
};

}  // namespace edenet::node
