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
normalization: zscore        # per-window: none | zscore

# --- Rolling window (src/core/scan_pipeline.cpp) ---------------------------------------
window_length: 100           # L: columns per window (the paper's 100-sweep sequence)
window_spacing_m: 0.0        # > 0: a column every window_spacing_m of travelled distance,
                             #   from nav_msgs/Odometry on `odom`; 0: one column per sweep
window_sweep_stride: 1       # time mode: keep every n-th sweep
window_max_gap_s: 0.5        # longer silence between sweeps empties the window
window_max_distance_jump_m: 2.0  # larger travelled-distance step empties the window

# --- Diagnostics ------------------------------------------------------------------------
expected_rate_hz: 126.0      # input rate the array should deliver
rate_tolerance: 0.5          # warn when the rate is off by more than this fraction
input_timeout_s: 1.0         # no sweep for this long is an error
diagnostics_period_s: 1.0    # how often /diagnostics is published
odom_max_extrapolation_s: 0.1  # distance mode: a sweep may be this much newer than the
                             #   newest odometry (extrapolated at the last speed)
