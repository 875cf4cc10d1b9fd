# Overlay for real survey grids (pulseEKKO 100 MHz lines of config/suites/real/real_grids_v1.yaml):
# only the keys whose values differ from config/localizer.yaml, chosen with the package's
# NCC on the grids' train lines only (GPR-O 0-14, flagogna 0-59; docs/evaluation.md, "Real
# grids"). R@1 at 0.5 m, GPR-O / flagogna train lines:
#   shipped (crop 32 ns, gain up to 100x)     0.88 / 0.83
#   crop 100 ns, gain off                     0.97 / 0.80
#   crop 100 ns, gain up to 100x              0.07 / 0.89
#   crop 100 ns, gain capped at 3x (this)     0.94 / 0.84
crop_end_ns: 100.0     # 100 MHz: echoes of 1-4 m depth arrive 20-100 ns after time zero
gain_max: 3.0          # the shipped gain curve, capped: deeper than ~40 ns GPR-O holds mostly
                       #   noise that a 100x gain would let dominate every window

# The real-ground weights (config/weights/edenet_real_v1.edenet) run with this overlay too.
# Chosen on the validation lines (GPR-O 12-14, flagogna 52-59, GPR_SEAL 21-24: never trained
# on, never test lines; each line localized against the site's other validation lines,
# training/edenet_real_v2/calibrate.sh). Good matches sit at descriptor distances of 0.22
# (GPR-O) and 0.51 (flagogna), wrong ones at 0.84-0.91: with the simulator's scales the
# off-map hypothesis beat every flagogna match (TRACKING 0 %). Outputs within 0.5 m, GPR-O /
# flagogna / GPR_SEAL: the simulator's scales 0.87 / 0.94 (never TRACKING) / 0.34; these
# 0.82 / 0.95 / 0.24, TRACKING 50 / 44 / 7 %, every TRACKING output on GPR-O and flagogna
# within 0.5 m (sigma 0.4 / 0.5: GPR-O 0.77 / 0.61).
filter_likelihood_sigma: 0.35
filter_outlier_distance: 1.0
filter_null_distance: 0.55
# Survey grids: lines 0.2-0.25 m apart, 11-50 m long; the confidence means "within 0.5 m".
filter_confidence_radius_m: 0.5
# Raw -> calibrated confidence, scripts/calibrate_confidence.py --radius 0.5 on those replays
# (training/edenet_real_v2/calibrate.sh, refitted with the off-map blend below: the knots fitted
# with the fixed distance held raw 0.08-0.26 at 0.513, just above the 0.5 a consumer takes as
# confident, which made most of GPR_SEAL's wrong outputs "confident"). On those lines (in
# sample), TRACKING / confident > 2 m off / calibration error, GPR-O, flagogna, GPR_SEAL:
# 0.50 / 0.0 % / 0.06, 0.87 / 0.0 % / 0.07, 0.11 / 7.5 % / 0.13 (the old knots, with the
# blend: 0.50 / 0.3 % / 0.09, 0.89 / 0.2 % / 0.05, 0.18 / 14.6 % / 0.29).
filter_confidence_calibration: "0.005:0.005 0.073:0.111 0.229:0.326 0.357:0.434 0.480:0.683 0.651:0.683 0.831:0.884 0.896:1.000 0.920:1.000 0.933:1.000 0.945:1.000 0.957:1.000"
# The shipped confidence model was fitted for the default weights' descriptor distances,
# not for these. One fitted on the validation lines above (2273 outputs) learnt nothing to
# keep: lines of 11-50 m are shorter than its 40 m match memory, the match weight came out
# positive (+2.2) and the per-line calibration error went both ways (GPR_SEAL 0.08-0.32 ->
# 0.15-0.31): off.
filter_confidence_model: ''
# The off-map hypothesis blends the fixed distance with the best match elsewhere as the
# shipped config does (filter_null_alternative_weight 0.5, not overridden here; the weights
# were first measured with 0). On the validation lines above, TRACKING share / confident
# outputs > 2 m off / calibration error (the knots then fitted for weight 0), GPR-O, flagogna,
# GPR_SEAL: weight 0 0.50 / 0.3 % / 0.10, 0.59 / 0.2 % / 0.21, 0.16 / 14.9 % / 0.30; 0.5
# 0.50 / 0.3 % / 0.09, 0.89 / 0.2 % / 0.05, 0.18 / 14.6 % / 0.29 (TRACKING > 2 m off on
# GPR_SEAL 3.0 -> 3.7 %); 0.7 and 1 give flagogna 0.93 and GPR_SEAL 4.5-4.6 %
# (docs/evaluation.md, "Real grids"). TRACKING keeps its threshold (0.6: the default since
# 24 Dec 2026).

# No depth shift search: on the real train lines it gains nothing and costs up to 0.05 of
# R@1 on the same day (0 -1 0.5, 0 -1.5 1.5, 0 -3 3 ns measured; docs/evaluation.md, "Real grids").
search_depth_shifts_ns: "0"
