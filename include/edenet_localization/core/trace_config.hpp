// The trace adapter's parameters: what a driver's trace message does not say about itself
// (sample interval, array geometry, units), read once and validated.
#pragma once

#include <string>

#include "edenet_localization/core/mounting.hpp"
#include "edenet_localization/core/params.hpp"

namespace edenet {

/// Most channels one array message may carry: far above any GPR array (tens of channels),
/// low enough that a corrupted layout cannot ask for a huge sweep.
constexpr int kMaxTraceChannels = 1024;
/// Most samples per channel: far above any radar's trace length (a few thousand samples),
/// and every count stays an int.
constexpr int kMaxTraceSamples = 1 << 24;

struct TraceConfig {
  int channels = 1;                 ///< channels of a message without a 2-D layout
  int samples = 0;                  ///< samples per channel every message must have; 0: any
  double sample_interval_ns = 0.0;  ///< required: no default could be right for every driver
  double channel_spacing_m = 0.0;   ///< lateral spacing; > 0 when channels > 1
  double scale = 1.0;               ///< multiplies every sample (e.g. int16 counts -> mV)
  std::string frame_id = "gpr_array";
  /// Non-empty: the adapter publishes the array's mounting on /tf_static, base_frame ->
  /// frame_id at `mount` (for a vehicle without a URDF; Debian's ROS has no
  /// static_transform_publisher). Empty: the vehicle's tf says it.
  std::string base_frame;
  Mounting mount;  ///< mount_x, mount_y (m), mount_yaw (rad)
};

/// Reads and validates channels, samples, sample_interval_ns (required), channel_spacing_m,
/// scale, frame_id, base_frame and mount_x/y/yaw; throws ConfigError naming the parameter.
TraceConfig readTraceConfig(ParamReader& params);

}  // namespace edenet
