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
