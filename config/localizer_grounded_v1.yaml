# Overlay for the previous grounded weights (config/weights/edenet_grounded_v1.edenet): only
# the keys whose values differ from config/localizer.yaml. Its right matches sit at smaller
# descriptor distances than the default weights' (1 / 1.37), so the filter's scales are
# these; the off-map hypothesis keeps its fixed distance, as v1 was measured.
#   roslaunch edenet_localization localizer.launch map:=... weights:=.../edenet_grounded_v1.edenet \
#       overlay:=$(find edenet_localization)/config/localizer_grounded_v1.yaml
#   localize_bag / build_map ... --weights config/weights/edenet_grounded_v1.edenet \
#       --overlay config/localizer_grounded_v1.yaml

filter_likelihood_sigma: 0.25
filter_outlier_distance: 0.75
filter_null_distance: 0.32
filter_null_alternative_weight: 0.0
# Their confidence calibration (scripts/calibrate_confidence.py on replays of simulator
# worlds 5 and 7: rainy, snowy, lane-offset and multi-lane queries against a sunny map) and
# the tracking threshold it was used with (0.6: the default since 24 Dec 2026).
filter_confidence_calibration: "0.021:0.012 0.048:0.154 0.084:0.176 0.143:0.314 0.259:0.427 0.431:0.587 0.594:0.616 0.702:0.623 0.783:0.661 0.837:0.689 0.876:0.770 0.910:0.822"
# The shipped confidence model was fitted for the default weights' descriptor distances:
# not for these (none fitted yet).
filter_confidence_model: ''

# The depth shift search was chosen for the default grounded weights on their validation
# worlds; these weights were measured without it.
search_depth_shifts_ns: "0"
