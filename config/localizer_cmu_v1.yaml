# Overlay for the previous cmu weights (config/weights/edenet_cmu_v1.edenet, one channel):
# only the keys whose values differ from config/localizer.yaml, as cmu_v1 was measured.
#   roslaunch edenet_localization localizer.launch map:=... weights:=.../edenet_cmu_v1.edenet \
#       overlay:=$(find edenet_localization)/config/localizer_cmu_v1.yaml
#   localize_bag / build_map ... --weights config/weights/edenet_cmu_v1.edenet \
#       --overlay config/localizer_cmu_v1.yaml

expected_rate_hz: 20.0             # the Noggin-500-style unit's sweep rate (diagnostics)

# The filter's descriptor-distance scales, x 1.4 of grounded_v1's: on replays of cmu_v1
# worlds 2004 and 2005 (sunny, rainy, snowy, multi-lane queries against a sunny map),
# outputs within 2 m of the truth matched at a median descriptor distance of 0.23-0.38
# (grounded_v1: 0.17-0.26).
filter_likelihood_sigma: 0.35
filter_outlier_distance: 1.05
filter_null_distance: 0.45
# Raw -> calibrated confidence knots, scripts/calibrate_confidence.py on those replays
# (run with the three values above).
filter_confidence_calibration: "0.031:0.161 0.159:0.558 0.373:0.701 0.541:0.818 0.652:0.897 0.729:0.912 0.783:0.922 0.821:0.922 0.852:0.924 0.879:0.942 0.901:0.942 0.923:0.981"
# The shipped confidence model was fitted for the default weights' descriptor distances:
# not for these (none fitted yet).
filter_confidence_model: ''
# The off-map hypothesis keeps its fixed distance and TRACKING its threshold (these weights
# were measured with them; the threshold, 0.6, is the default since 24 Dec 2026).
filter_null_alternative_weight: 0.0

# The depth shift search was chosen for the default grounded weights on their validation
# worlds; these weights were measured without it.
search_depth_shifts_ns: "0"
