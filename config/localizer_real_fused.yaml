# Over config/localizer_real.yaml: the real-ground weights' descriptor fused with DEC's
# energy curves (descriptor_dec_weight; model/dec_curves.hpp). The weight was chosen on real
# lines the weights never saw (leave-one-site-out weights on their held-out site's train
# lines, and weights trained without flagogna's 8 Oct lines on those lines), R@1 at 0.5 m,
# EDENet alone -> fused 0.8: GPR-O 0.81 -> 0.92, GPR_SEAL 0.50 -> 0.77, flagogna 0.53 -> 0.87
# (docs/evaluation.md, "EDENet and DEC fused"). The map must be built with this overlay too.
descriptor_dec_weight: 0.8

# Fused distances are shorter than EDENet's (d^2 = 0.2 EDENet's + 0.8 DEC's): good matches at
# 0.13 (GPR-O), 0.31 (flagogna), 0.32 (GPR_SEAL), wrong ones at 0.31-0.39. The scales chosen
# on the validation lines of config/localizer_real.yaml (GPR-O 12-14, flagogna 52-59,
# GPR_SEAL 21-24, each against the site's other validation lines;
# OVERLAY=config/localizer_real_fused.yaml training/edenet_real_v2/calibrate.sh): outputs
# within 0.5 m, GPR-O / flagogna / GPR_SEAL, EDENet alone with its scales 0.82 / 0.95 / 0.24;
# fused with those scales 0.38 / 0.89 / 0.18; with them x 0.45 0.83 / 0.95 / 0.66; these
# 0.91 / 0.97 / 0.84 (sigma 0.10-0.16, outlier 0.45-1.0, null 0.22-0.30 tried; weight 0.7 and
# 0.9 with these scales 0.94 / 0.98 / 0.67 and 0.85 / 0.98 / 0.79).
filter_likelihood_sigma: 0.12
filter_outlier_distance: 0.8
filter_null_distance: 0.28
# Raw -> calibrated confidence, scripts/calibrate_confidence.py --radius 0.5 over those
# replays with these scales (in sample; the raw confidence of the fused descriptor is
# pessimistic there: 76 % of the outputs with raw 0.1-0.3 lie within 0.5 m).
filter_confidence_calibration: "0.095:0.759 0.189:0.759 0.314:0.759 0.510:0.841 0.627:0.926 0.844:0.926 0.954:0.989 0.971:1.000 0.977:1.000 0.982:1.000 0.987:1.000 0.993:1.000"
