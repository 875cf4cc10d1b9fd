# Overlay for real survey grids (pulseEKKO 100 MHz lines, config/suites/real_grids_v1.yaml):
# only the keys whose values differ from config/localizer.yaml. Values chosen on the train
# lines of the grids only (docs/evaluation.md, "Real grids").
crop_end_ns: 100.0
gain_linear_per_ns: 0.0
gain_exp_db_per_ns: 0.0
