# Overlay for the cmu weights (config/weights/edenet_cmu_v2.edenet, one channel): only the
# keys whose values differ from config/localizer.yaml. The preprocessing and the window stay
# the shipped ones (the weights were trained on them; the localizer checks it at start).
#   roslaunch edenet_localization localizer.launch map:=... weights:=.../edenet_cmu_v2.edenet \
#       overlay:=$(find edenet_localization)/config/localizer_cmu.yaml
#   localize_bag / build_map / export_windows ... --overlay config/localizer_cmu.yaml
# The previous cmu weights (edenet_cmu_v1.edenet) have their own: localizer_cmu_v1.yaml.

expected_rate_hz: 20.0             # the Noggin-500-style unit's sweep rate (diagnostics)

# The filter's descriptor-distance scales, cmu_v1's x 1.2: on replays of cmu_v1 worlds 2005
# and 2006 (not trained on; sunny, rainy, snowy, multi-lane, reverse queries against a sunny
# map), outputs within 2 m of the truth matched at median descriptor distances 1.14-1.30x
# cmu_v1's (0.30 sunny, 0.46 rainy / snowy / multi-lane; docs/edenet.md, "cmu v2").
filter_likelihood_sigma: 0.42
filter_outlier_distance: 1.26
filter_null_distance: 0.54
# Raw -> calibrated confidence knots, scripts/calibrate_confidence.py on world 2005's
# sunny / rainy / snowy / multi-lane replays with the values above (scored on world 2006).
filter_confidence_calibration: "0.028:0.180 0.066:0.501 0.119:0.731 0.178:0.834 0.244:0.876 0.321:0.904 0.407:0.904 0.507:0.904 0.634:0.904 0.751:0.950 0.822:0.950 0.874:0.972"
# The confidence model (config/localizer.yaml) for these weights: scripts/fit_confidence_model.py
# --false-weight 3 on world 2005's sunny / rainy / snowy / multi-lane replays with the values
# above (held travel counted to 100 m since 24 Dec 2026; against the model it replaces,
# counted to 50 m, on world 2006, out of sample: calibration error rainy 0.081 -> 0.062,
# snowy 0.055 -> 0.046, multi-lane confident false fixes 1.80 -> 1.07 %; docs/localizer.md,
# "The confidence model", "The match gap", "Sixteen validation worlds").
filter_confidence_model: "1.6466 0.2864 -7.8243 5.2034 0.7406"
# TRACKING at cmu_v1's threshold (0.6: the default since 24 Dec 2026); the off-map blend is
# the shipped one (0.5): against the fixed distance (0.0) it cut world 2006's multi-lane
# false TRACKING 12.2 -> 8.0 % of outputs and rainy confident false fixes 4.6 -> 3.6 %, for 3
# points of rainy TRACKING (0.94 -> 0.91).
