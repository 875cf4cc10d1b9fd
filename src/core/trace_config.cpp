#include "edenet_localization/core/trace_config.hpp"

#include <cmath>

#include "edenet_localization/core/sweep.hpp"

namespace edenet {

TraceConfig readTraceConfig(ParamReader& p) {
  TraceConfig c;  // its member initialisers are the one source of defaults
  c.channels = p.get("channels", c.channels);
  p.requireRange("channels", c.channels, 1, kMaxTraceChannels);
  c.samples = p.get("samples", c.samples);
  if (c.samples != 0) p.requireRange("samples", c.samples, 2, kMaxTraceSamples);
  // Traces carry no time axis: a default here would silently stretch or squash every
  // depth, so the parameter must be given (NaN marks "not set").
  c.sample_interval_ns = p.get("sample_interval_ns", NAN);
  if (std::isnan(c.sample_interval_ns)) {
    throw ConfigError("parameter " + p.name("sample_interval_ns") +
                      " is required: the time between two samples of the driver's traces, in ns "
                      "(the driver's or the radar's settings say it; e.g. 0.1 for 100 ps)");
  }
  p.requireRange("sample_interval_ns", c.sample_interval_ns, kMinSampleIntervalNs, kMaxSampleIntervalNs);
  c.channel_spacing_m = p.get("channel_spacing_m", c.channel_spacing_m);
  p.requireRange("channel_spacing_m", c.channel_spacing_m, 0.0, kMaxChannelSpacingM);
  if (c.channels > 1 && c.channel_spacing_m == 0.0) {
    throw ConfigError("parameter " + p.name("channel_spacing_m") + " = 0 with channels = " +
                      std::to_string(c.channels) + ": an array of several channels needs their spacing (> 0)");
  }
  c.scale = p.get("scale", c.scale);
  if (!std::isfinite(c.scale) || c.scale == 0.0) {
    throw ConfigError("parameter " + p.name("scale") + " must be a finite non-zero number");
  }
  c.frame_id = p.get("frame_id", c.frame_id);
  if (c.frame_id.empty()) throw ConfigError("parameter " + p.name("frame_id") + " must not be empty");
  c.base_frame = p.get("base_frame", c.base_frame);
  if (c.base_frame == c.frame_id) {
    throw ConfigError("parameter " + p.name("base_frame") + " = '" + c.base_frame +
                      "' is the array frame itself: leave it empty when the array is the vehicle's origin");
  }
  c.mount.x = p.get("mount_x", c.mount.x);
  c.mount.y = p.get("mount_y", c.mount.y);
  c.mount.yaw = p.get("mount_yaw", c.mount.yaw);
  p.requireRange("mount_x", c.mount.x, -100.0, 100.0);
  p.requireRange("mount_y", c.mount.y, -100.0, 100.0);
  p.requireRange("mount_yaw", c.mount.yaw, -M_PI, M_PI);
  if (c.base_frame.empty() && !c.mount.identity()) {
    throw ConfigError("parameters " + p.name("mount_x") + "/_y/_yaw are set but " + p.name("base_frame") +
                      " is empty: name the frame the array is mounted on");
  }
  return c;
}

}  // namespace edenet
