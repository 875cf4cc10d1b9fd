# Localizer parameters (private namespace of the localizer nodelet / node).
# Read once at start into a validated struct: a bad value stops the node with a message
# naming the key, the value and the allowed range; a key not listed here is an error.
# Values below suit a GROUNDED-style 11 x 369 array at ~400 MHz (see README).

# --- Preprocessing (one implementation: src/core/preprocess.cpp) ----------------------
remove_dc: true              # subtract each trace's mean (receiver / ADC offset)
dewow_window_ns: 5.0         # running-mean high-pass against the low-frequency "wow"; 0 = off
time_zero_mode: first_break_common  # fixed | first_break | first_break_common
time_zero_ns: 0.0            # fixed mode: time zero in the unit's time base (ns)
first_break_threshold: 0.5   # first break = first |a| >= threshold * trace max, (0, 1]
first_break_offset_ns: 1.0   # time zero = first break - offset (keeps the wavelet onset)
crop_start_ns: 0.0           # depth range kept, in ns after time zero ...
crop_end_ns: 32.0            # ... [crop_start_ns, crop_end_ns)
depth_bins: 64               # D': bins the crop is averaged into (model input height)
gain_linear_per_ns: 0.1      # g(t) = (1 + a t) * 10^(b t / 20): spreading ...
gain_exp_db_per_ns: 0.3      # ... and attenuation compensation
gain_max: 100.0              # cap on g(t), >= 1
agc_window_ns: 0.0           # automatic gain control: each bin scaled by its trace's RMS over the RMS
                             #   within this window around it (ns); 0 = off
agc_max_gain: 10.0           # cap on that scale: a noise floor stays below the echoes, >= 1
background_window: 0         # causal mean-trace removal: each column minus the mean of the
                             #   last N columns (N x window_spacing_m metres in distance mode); 0 = off
normalization: zscore        # per-window: none | zscore

# --- Rolling window (src/core/scan_pipeline.cpp) ---------------------------------------
window_length: 100           # L: columns per window (the paper's 100-sweep sequence)
window_spacing_m: 0.05       # > 0: a column every window_spacing_m of travelled distance,
                             #   from nav_msgs/Odometry on `odom`; 0: one column per sweep.
                             #   Must equal what the weights were trained with (checked)
window_sweep_stride: 1       # time mode: keep every n-th sweep
window_max_gap_s: 0.5        # longer silence between sweeps empties the window
window_max_distance_jump_m: 2.0  # larger travelled-distance step empties the window

# --- Model and map (the launch file sets both; checked against each other at start) ---
weights: "package://edenet_localization/config/weights/edenet_grounded_v2.edenet"  # EDENet weights:
                             #   package://<pkg>/<path> (resolved by ROS) or a file path
map: ""                      # map file from build_map (launch arg `map`, required)
descriptor_dec_weight: 0.0   # 0: the EDENet descriptor alone; w in (0, 1): fused with DEC's
                             #   energy curves (8 depth bands x 25 segments), similarity =
                             #   (1 - w) EDENet's + w DEC's; the map must be built with the same

# --- Map search (src/localize/localizer.cpp) -------------------------------------------
search_k: 10                 # neighbours per window: the top-k output and the filter's seeds
search_prior_radius_m: 30.0  # tracking: search only map entries this close (along the runs)
                             #   to the filter's hypotheses (exact search among them)
search_global_interval: 20   # tracking: every n-th window searches the whole map anyway, so
                             #   a kidnapped vehicle is found again; 1 = always global
search_checks: 0             # FLANN leaves visited per whole-map query; 0 = as stored in the map
search_depth_shifts_ns: "0 -1 0.5"  # the window is also described with its echoes moved by
                             #   these (ns, + = later: rain delays a revisit's echoes, frost
                             #   advances them); a map entry counts at the closest descriptor;
                             #   one incremental engine per shift; "0" = the window as it is
search_channel_shifts: ""     # and with its channels moved by these (whole channels, + = to
                             #   higher channel numbers: a revisit beside the map's lane);
                             #   one more engine each; "" = none

# --- Place filter (src/localize/place_filter.cpp): particles on the map's runs ---------
# The three descriptor-distance scales belong to the weights: the default weights' right
# matches sit 1.37x farther apart than grounded_v1's (validation worlds 301-304), so their
# values are v1's x 1.37 (config/localizer_grounded_v1.yaml restores v1's; docs/localizer.md).
filter_particles: 400
filter_likelihood_sigma: 0.34      # descriptor-distance scale of a good match
filter_outlier_distance: 1.03      # matches worse than this carry no information (floor)
filter_evidence_length_m: 1.0     # travel (m) that makes one independent observation: the
                                   #   likelihood is tempered by moved / this (windows overlap)
filter_null_distance: 0.49         # off-map hypothesis: as likely as a match this far; the
                                   #   filter only trusts places that match better (0 = none)
filter_null_alternative_weight: 0.5  # off-map distance = (1 - w) null_distance + w x the best
                                   #   retrieval farther than the radius below from the leading
                                   #   place: 0 = the fixed distance; 0.5 trades tracking for
                                   #   fewer false fixes (chosen on validation worlds:
                                   #   unmapped-lane false TRACKING 7.8 -> 3.9 %, docs/localizer.md)
filter_null_alternative_radius_m: 10.0
filter_null_transition: 0.05       # per observation: chance of driving onto / off the map
filter_motion_noise: 0.05          # 1-sigma odometry scale error (fraction of distance)
filter_motion_noise_floor_m: 0.02  # 1-sigma diffusion per update (m)
filter_injection_fraction: 0.05    # particles re-seeded at the retrievals per update
filter_injection_weight: 0.1       # their weight, relative to the mean weight
filter_cluster_radius_m: 3.0       # particles this close form one place
filter_confidence_radius_m: 2.0    # raw confidence = posterior mass this close to the estimate
# true: the raw confidence is that mass as a share of the particles' (the off-map hypothesis's
# share left out): the confidence given that the vehicle is on mapped ground; the filter is
# the same (localize_bag logs the off-map weight: its off_map column). Measured on the real
# grids, where that weight holds most of the posterior on mapped lines, and not adopted: the
# status follows the confidence, and outputs the off-map weight kept LOST then track wrong
# places (docs/localizer.md, "The confidence given the map").
filter_confidence_given_on_map: false
# Raw -> calibrated confidence (the probability of being within 2 m), "raw:calibrated"
# knots fitted by scripts/calibrate_confidence.py on the default weights' replays of
# validation worlds 301-302 (sunny, rainy, snowy, unmapped-lane queries against a sunny map;
# docs/localizer.md, "Decisions the paper does not make"). The raw value is over-confident on
# the weather queries, under-confident on clear ones. '' = raw.
filter_confidence_calibration: "0.030:0.035 0.083:0.170 0.189:0.384 0.353:0.536 0.527:0.690 0.647:0.785 0.726:0.801 0.776:0.814 0.815:0.903 0.845:0.938 0.869:0.947 0.901:0.995"
# The published confidence: a logistic model over the calibrated one, the estimate's match
# distance averaged over the last 40 m of travel (starting from filter_null_distance worth
# filter_match_prior_m of travel), how far its place has held (up to 100 m; see
# filter_hold_baseline_m) and the match gap (how much better the best retrieval more than
# filter_null_alternative_radius_m away matched than the estimate's entry, over 40 m):
# "bias w_confidence w_match w_held w_gap", scripts/fit_confidence_model.py --false-weight 3
# on the same weights' replays of validation worlds 301-316 (every condition, the unmapped
# lane and the kidnaps included). Off the map the filter still gathers on the least-bad
# place; its matches have been poor for tens of metres and the ground elsewhere matches
# better, and this says so (docs/localizer.md, "The confidence model", "The match gap").
# '' = the calibrated confidence as it is.
filter_confidence_model: "2.3702 0.6428 -10.1267 2.8006 7.6313"
filter_match_prior_m: 10.0         # a start-up's match history: a match no better than off-map
                                   #   worth this much travel, so one good window is no
                                   #   evidence (docs/localizer.md); 0: the first window's
filter_tracking_confidence: 0.6    # status TRACKING at or above this (calibrated) confidence:
                                   #   the trade of tracking against false TRACKING measured
                                   #   on the validation worlds with the model above
                                   #   (docs/localizer.md, "The match gap")
filter_lost_confidence: 0.3        # status LOST below (RELOCALIZING in between)
filter_verify_length_m: 3.0        # TRACKING only after the winning place held over this much
                                   #   travel, moving as the odometry says (RELOCALIZING before);
                                   #   chosen on validation worlds (docs/localizer.md)
filter_hold_baseline_m: 10.0       # a place holds while over this much travel the estimate
                                   #   moved as far as the odometry (within the cluster
                                   #   radius): a slow slip to a look-alike breaks it, as a
                                   #   jump does (docs/localizer.md); 0: only jumps
filter_gap_sample_entries: 0       # the match gap's alternative: 0 = the best retrieval away from
                                   #   the estimate (improves as the map grows); N = the best of
                                   #   N map entries spread over the map (the same on any map
                                   #   size; measured, not adopted: docs/localizer.md, "Map size")
filter_seed: 1                     # random seed: a replay gives the same answers

# --- GPS as a weak prior (sensor_msgs/NavSatFix on `gps/fix`) --------------------------
gps_prior: false             # true: weigh the hypotheses by the latest fix (projected into the
                             #   map's UTM zone); a consumer GPS narrows which place it can be
gps_prior_sigma_m: 10.0      # 1-sigma of the prior, at least (the fix's covariance if larger)
gps_prior_max_age_s: 2.0     # fixes older than this are ignored

# --- Outputs (REP-105) ------------------------------------------------------------------
map_frame: utm               # frame of localization/pose (UTM of the map)
odom_frame: odom             # with odometry: tf map_frame -> odom_frame
base_frame: base_link        # without odometry: tf map_frame -> base_frame
publish_tf: true
confidence_warn: 0.5         # diagnostics WARN below this confidence
confidence_error: 0.2        # diagnostics ERROR below

# --- Diagnostics ------------------------------------------------------------------------
expected_rate_hz: 126.0      # input rate the array should deliver
rate_tolerance: 0.5          # warn when the rate is off by more than this fraction
input_timeout_s: 1.0         # no sweep for this long is an error
output_timeout_s: 5.0        # sweeps arriving but no estimate for this long is an error
                             #   (a window that cannot fill, a stationary vehicle)
odom_timeout_s: 1.0          # distance mode: no usable odometry for this long is an error
diagnostics_period_s: 1.0    # how often /diagnostics is published
odom_max_extrapolation_s: 0.1  # distance mode: a sweep may be this much newer than the
                             #   newest odometry (extrapolated at the last speed)
