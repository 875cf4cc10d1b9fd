// Everything config/localizer.yaml holds, as one validated struct. The localizer node
// reads it from its private namespace; offline tools (window export, map builder,
// replay, evaluation) read the same file, so every path uses the same preprocessing,
// window, search and filter.
#pragma once

#include <string>
#include <vector>

#include "edenet_localization/core/channel_shift.hpp"
#include "edenet_localization/core/depth_shift.hpp"
#include "edenet_localization/core/params.hpp"
#include "edenet_localization/localize/place_filter.hpp"
#include "edenet_localization/model/dec_curves.hpp"

namespace edenet {

/// search_depth_shifts_ns of config/localizer.yaml: the window as it is, its echoes 1 ns
/// earlier (a rained-on revisit of a dry map) and 0.5 ns later (frozen ground), chosen on
/// validation worlds 301-304 (docs/localizer.md, "Depth shift search").
constexpr char kDefaultDepthShifts[] = "0 -1 0.5";
/// search_channel_shifts: none (measured on the validation worlds, docs/localizer.md,
/// "Channel shift search").
constexpr char kDefaultChannelShifts[] = "";

/// How the map is searched for each new window.
struct SearchConfig {
  int k = 10;                     ///< neighbours per query (top-k, filter re-seeding)
  double prior_radius_m = 30.0;   ///< tracking: search only entries this close (along the
                                  ///< map's runs) to the filter's hypotheses
  int global_interval = 20;       ///< tracking: a whole-map search every n-th update, so a
                                  ///< kidnapped vehicle is found again; 1 = always global
  int checks = 0;                 ///< FLANN leaves visited per query; 0 = as stored in the map
  /// Depth shifts (ns, + = later) each window is also described at, one incremental
  /// engine each; every map entry is matched by the closest of them (core/depth_shift.hpp).
  std::vector<double> depth_shifts_ns = parseDepthShifts(kDefaultDepthShifts, 1e9);
  /// Channel shifts each window is also described at (at depth shift 0), one engine each,
  /// matched as the depth shifts are: a revisit beside the map's lane (core/channel_shift.hpp).
  std::vector<int> channel_shifts = parseChannelShifts(kDefaultChannelShifts, 1000);
};

/// A GPS fix as a weak prior (sensor_msgs/NavSatFix on `gps/fix`).
struct GpsPriorConfig {
  bool enabled = false;
  double sigma_m = 10.0;   ///< 1-sigma of the prior at least (the fix's covariance if larger)
  double max_age_s = 2.0;  ///< older fixes are ignored
};

/// Frames and topics of the outputs (REP-105).
struct OutputConfig {
  std::string map_frame = "utm";        ///< frame of the pose output (UTM of the map)
  std::string odom_frame = "odom";      ///< odometry's frame (map_frame -> odom_frame on tf)
  std::string base_frame = "base_link"; ///< the vehicle; the array (GprScan frame_id) is placed on it by tf
  bool publish_tf = true;
  double confidence_warn = 0.5;         ///< diagnostics: WARN below
  double confidence_error = 0.2;        ///< diagnostics: ERROR below
};

struct LocalizerConfig {
  PreprocessConfig preprocess;
  WindowConfig window;
  DescriptorConfig descriptor;  ///< EDENet alone, or fused with DEC (the map must say the same)
  SearchConfig search;
  FilterConfig filter;
  GpsPriorConfig gps_prior;
  OutputConfig output;
  /// EDENet weights file; package://<pkg>/<path> is resolved by the ROS layer and the tools.
  std::string weights = "package://edenet_localization/config/weights/edenet_grounded_v2.edenet";
  std::string map;                        ///< map file from build_map (required by the localizer)
  double expected_rate_hz = 126.0;        ///< input rate diagnostics compare against
  double rate_tolerance = 0.5;            ///< accepted fraction below/above expected_rate_hz
  double input_timeout_s = 1.0;           ///< no sweep for this long is an error
  double output_timeout_s = 5.0;          ///< sweeps arriving and no estimate for this long is an error
  double odom_timeout_s = 1.0;            ///< distance mode: no usable odometry for this long is an error
  double diagnostics_period_s = 1.0;
  double odom_max_extrapolation_s = 0.1;  ///< distance mode: lookups past the newest odometry
};

/// Reads and validates every key; the caller then calls params.rejectUnknownKeys().
LocalizerConfig readLocalizerConfig(ParamReader& params);

}  // namespace edenet
