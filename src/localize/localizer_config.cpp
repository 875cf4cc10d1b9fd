#include "edenet_localization/localize/localizer_config.hpp"

#include <utility>

namespace edenet {
namespace {

// The widest channel shift a list may hold; the weights' channel count bounds it further
// when the localizer is built (PlaceDescriber).
constexpr int kMaxChannelShift = 8;

// crop_ns: the preprocessing's depth range; a shift is at most a quarter of it.
SearchConfig readSearchConfig(ParamReader& p, double crop_ns) {
  SearchConfig c;
  c.k = p.get("search_k", c.k);
  c.prior_radius_m = p.get("search_prior_radius_m", c.prior_radius_m);
  c.global_interval = p.get("search_global_interval", c.global_interval);
  c.checks = p.get("search_checks", c.checks);
  p.requireRange("search_k", c.k, 1, 1000);
  p.requireRange("search_prior_radius_m", c.prior_radius_m, 1.0, 1e6);
  p.requireRange("search_global_interval", c.global_interval, 1, 1000000);
  p.requireRange("search_checks", c.checks, 0, 1e7);
  const std::string shifts = p.getNumberList("search_depth_shifts_ns", kDefaultDepthShifts);
  try {
    c.depth_shifts_ns = parseDepthShifts(shifts, 0.25 * crop_ns);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("parameter " + p.name("search_depth_shifts_ns") + " = '" + shifts + "': " + e.what());
  }
  const std::string channels = p.getNumberList("search_channel_shifts", kDefaultChannelShifts);
  try {
    c.channel_shifts = parseChannelShifts(channels, kMaxChannelShift);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("parameter " + p.name("search_channel_shifts") + " = '" + channels + "': " + e.what());
  }
  return c;
}

FilterConfig readFilterConfig(ParamReader& p) {
  FilterConfig c;  // member initialisers are the defaults; validate() names a bad key
  c.particles = p.get("filter_particles", c.particles);
  c.likelihood_sigma = p.get("filter_likelihood_sigma", c.likelihood_sigma);
  c.outlier_distance = p.get("filter_outlier_distance", c.outlier_distance);
  c.evidence_length_m = p.get("filter_evidence_length_m", c.evidence_length_m);
  c.null_distance = p.get("filter_null_distance", c.null_distance);
  c.null_alternative_weight = p.get("filter_null_alternative_weight", c.null_alternative_weight);
  c.null_alternative_radius_m = p.get("filter_null_alternative_radius_m", c.null_alternative_radius_m);
  c.null_transition = p.get("filter_null_transition", c.null_transition);
  c.motion_noise = p.get("filter_motion_noise", c.motion_noise);
  c.motion_noise_floor_m = p.get("filter_motion_noise_floor_m", c.motion_noise_floor_m);
  c.injection_fraction = p.get("filter_injection_fraction", c.injection_fraction);
  c.injection_weight = p.get("filter_injection_weight", c.injection_weight);
  c.cluster_radius_m = p.get("filter_cluster_radius_m", c.cluster_radius_m);
  c.confidence_radius_m = p.get("filter_confidence_radius_m", c.confidence_radius_m);
  c.confidence_given_on_map = p.get("filter_confidence_given_on_map", c.confidence_given_on_map);
  const std::string knots = p.get("filter_confidence_calibration", std::string(kDefaultConfidenceCalibration));
  try {
    c.calibration = parseCalibration(knots);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("parameter " + p.name("filter_confidence_calibration") + " = '" + knots + "': " + e.what());
  }
  const std::string model = p.get("filter_confidence_model", std::string(kDefaultConfidenceModel));
  try {
    c.confidence_model = parseConfidenceModel(model);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("parameter " + p.name("filter_confidence_model") + " = '" + model + "': " + e.what());
  }
  c.match_prior_m = p.get("filter_match_prior_m", c.match_prior_m);
  c.tracking_confidence = p.get("filter_tracking_confidence", c.tracking_confidence);
  c.lost_confidence = p.get("filter_lost_confidence", c.lost_confidence);
  c.verify_length_m = p.get("filter_verify_length_m", c.verify_length_m);
  c.hold_baseline_m = p.get("filter_hold_baseline_m", c.hold_baseline_m);
  c.gap_sample_entries = p.get("filter_gap_sample_entries", c.gap_sample_entries);
  c.seed = static_cast<unsigned>(p.get("filter_seed", static_cast<int>(c.seed)));
  const std::string error = c.validate();
  if (!error.empty()) throw ConfigError("parameter " + p.name(error));
  return c;
}

GpsPriorConfig readGpsPriorConfig(ParamReader& p) {
  GpsPriorConfig c;
  c.enabled = p.get("gps_prior", c.enabled);
  c.sigma_m = p.get("gps_prior_sigma_m", c.sigma_m);
  c.max_age_s = p.get("gps_prior_max_age_s", c.max_age_s);
  p.requireRange("gps_prior_sigma_m", c.sigma_m, 0.1, 1e4);
  p.requireRange("gps_prior_max_age_s", c.max_age_s, 0.01, 3600.0);
  return c;
}

OutputConfig readOutputConfig(ParamReader& p) {
  OutputConfig c;
  c.map_frame = p.get("map_frame", c.map_frame);
  c.odom_frame = p.get("odom_frame", c.odom_frame);
  c.base_frame = p.get("base_frame", c.base_frame);
  c.publish_tf = p.get("publish_tf", c.publish_tf);
  c.confidence_warn = p.get("confidence_warn", c.confidence_warn);
  c.confidence_error = p.get("confidence_error", c.confidence_error);
  for (const auto& [key, value] : {std::pair<const char*, const std::string&>{"map_frame", c.map_frame},
                                    {"odom_frame", c.odom_frame}, {"base_frame", c.base_frame}}) {
    if (value.empty()) throw ConfigError("parameter " + p.name(key) + " = '': must name a frame");
  }
  p.requireRange("confidence_error", c.confidence_error, 0.0, 1.0);
  p.requireRange("confidence_warn", c.confidence_warn, c.confidence_error, 1.0);
  return c;
}

}  // namespace

LocalizerConfig readLocalizerConfig(ParamReader& p) {
  LocalizerConfig c;
  c.preprocess = readPreprocessConfig(p);
  c.window = readWindowConfig(p);
  c.descriptor.dec_weight = p.get("descriptor_dec_weight", c.descriptor.dec_weight);
  const std::string descriptor_error = c.descriptor.validate();
  if (!descriptor_error.empty()) throw ConfigError("parameter " + p.name(descriptor_error));
  c.search = readSearchConfig(p, c.preprocess.crop_end_ns - c.preprocess.crop_start_ns);
  c.filter = readFilterConfig(p);
  c.gps_prior = readGpsPriorConfig(p);
  c.output = readOutputConfig(p);
  c.weights = p.get("weights", c.weights);
  c.map = p.get("map", c.map);
  c.expected_rate_hz = p.get("expected_rate_hz", c.expected_rate_hz);
  c.rate_tolerance = p.get("rate_tolerance", c.rate_tolerance);
  c.input_timeout_s = p.get("input_timeout_s", c.input_timeout_s);
  c.output_timeout_s = p.get("output_timeout_s", c.output_timeout_s);
  c.odom_timeout_s = p.get("odom_timeout_s", c.odom_timeout_s);
  c.diagnostics_period_s = p.get("diagnostics_period_s", c.diagnostics_period_s);
  c.odom_max_extrapolation_s = p.get("odom_max_extrapolation_s", c.odom_max_extrapolation_s);
  p.requireRange("expected_rate_hz", c.expected_rate_hz, 0.1, 10000.0);
  p.requireRange("rate_tolerance", c.rate_tolerance, 0.0, 1.0);
  p.requireRange("input_timeout_s", c.input_timeout_s, 0.01, 3600.0);
  p.requireRange("output_timeout_s", c.output_timeout_s, 0.01, 3600.0);
  p.requireRange("odom_timeout_s", c.odom_timeout_s, 0.01, 3600.0);
  p.requireRange("diagnostics_period_s", c.diagnostics_period_s, 0.01, 60.0);
  p.requireRange("odom_max_extrapolation_s", c.odom_max_extrapolation_s, 0.0, 5.0);
  return c;
}

}  // namespace edenet
