# Real survey grids as a place-recognition benchmark (make eval-real; runner
# scripts/real_grids.py; protocol and results in docs/evaluation.md, "Real grids").
#
# Adjacent-line revisit: parallel lines 0.2-0.25 m apart see almost the same ground, so a
# window of line k must be found in line k +- 1 at the same along-line position. Per site
# and method: map = every test line but the query line (evaluate.py --leave-own-run-out),
# queries = every window of each test line, query_stride_m apart; a retrieval is correct
# when its window's position is within R (2-D) of the query's. Train and test lines are
# disjoint; settings (window, preprocessing overlay) were chosen on the train lines only
# (real_grids.py --subset train).
suite: real_grids
version: 1
data: ../shared/data/real          # from the repository root (shared/, not in the repository)
radii: [0.5, 1.0]
query_stride_m: 0.5
# The localizer (localize_bag) on every line of the rows with `online: true`, on a map of the
# column's other lines (the retrieval's protocol): correct within online_correct_m (the real
# overlay's confidence radius), a false fix more than online_false_fix_m off (a tenth of a
# GPR-O line; the simulated suites' 5 m would be half of one).
online_correct_m: 0.5
online_false_fix_m: 2.0
utm_zone: 33N                      # build_map's zone label: the grids' positions are local metres
# Export settings for the non-learned rows (ncc, dec) and weights trained on real lines:
# config/localizer.yaml + this overlay + each site's `sets`.
real_overlay: config/localizer_real.yaml

sites:
  gpr-o:
    title: GPR-O example1 (pulseEKKO 100 MHz, 0.2 m lines, 0.05 m step)
    file: NSGeophysics_GPR-O/example1/XLINE{line:02d}.DT1
    step_m: 0.05             # positions the runner writes: x = trace index x step_m,
    line_spacing_m: 0.2      #   y = line x line_spacing_m (all lines run along +x from 0)
    train: [0, 14]
    test: [15, 24]
    # One command per line ({input}: the line's file, {positions}: the E N Z rows above,
    # {out}: the bag). A grid-aware import replaces this one line.
    import: import_gpr --out {out} {input} --positions {positions} --odometry-from-positions --trace-rate 10
    map_stride_m: 0.1        # map windows (the reference: every 2nd trace)
    # 3 m windows: NCC R@1 (0.5 m) on the train lines 0.84 / 0.94 / 0.98 with 1 / 2 / 3 m
    sets: [window_spacing_m=0.05, window_length=60]
  gpr-seal:
    title: GPR_SEAL beach (ImpulseRadar 300 MHz, 0.2 m lines, 0.018325 m step)
    file: jhunziker_GPR_SEAL/beach/beach_{line:04d}_0.iprh
    step_m: 0.018325
    line_spacing_m: 0.2      # line k at y = 0.2 (k - 1)
    first_line: 1
    train: [1, 24]
    test: [25, 40]
    # Wheel-triggered: the file's own distance is the odometry.
    import: import_gpr --out {out} {input} --positions {positions} --trace-rate 10
    map_stride_m: 0.05
    # Chosen on the train lines (NCC R@1 at 0.5 m): with 3 m windows at 0.02 m (1 / 2 / 3 m:
    # 0.45 / 0.59 / 0.71 with the overlay) this 300 MHz antenna wants the shipped depth gain
    # back (cap 3x -> 100x: 0.71 -> 0.84), a 3 m mean-trace removal (0.87) and the crop at 60
    # ns of its 110 ns (0.88); dewow off 0.70, gain off 0.55, background 6 m 0.75. Longer
    # windows at 0.05 m then (background 150 columns): 4 / 5 / 6 m 0.94 / 0.97 / 0.98 (3 m
    # background: 0.92 / 0.96 / 0.96); 5 m, the engine's 100-column window.
    sets: [window_spacing_m=0.05, window_length=100, gain_max=100, background_window=150, crop_end_ns=60,
           agc_window_ns=50, agc_max_gain=10]
    # The automatic gain control (chosen on the train lines, NCC / DEC R@1 at 0.5 m): these
    # settings without it 0.97 / 0.94, with a 20 / 50 ns window (gain at most 10x) 0.99 / 0.96
    # and 0.99 / 0.97 (docs/evaluation.md, "Automatic gain control").
  flagogna:
    title: RGPR flagogna (pulseEKKO 100 MHz, 0.25 m lines, 0.25 m step, 3 days)
    file: emanuelhuber_RGPR_develop/flagogna_raw/XLINE{line:03d}.DT1
    step_m: 0.25
    line_spacing_m: 0.25
    # Positions: the topo files (N, E per trace: line k at N = 0.25 k). The survey went
    # back and forth: every .HD but XLINE001's says 0 -> ~49 m, yet odd lines correlate
    # with their even neighbours at 0.82-0.91 only when reversed (0.06-0.17 as recorded;
    # measured on train lines 0-7, 21-22, 40-42), and then align to 1.25 m as the topo
    # E ranges say (-0.5 .. 48.75 even, 0.75 .. 50 odd). So the odd lines' traces are fed
    # in reverse order (a copy of the DT1 in the cache), every line running +E, and the
    # topo rows (ascending E) then belong to them as given. A window of a line walked the
    # other way is the mirror image of its neighbour's: no method here searches mirrored
    # windows (a localizer meeting its map in the opposite direction would need that).
    topo: emanuelhuber_RGPR_develop/flagogna_raw/topo_XLINE{line:03d}.txt
    reversed_lines: odd
    train: [0, 59]
    test: [60, 103]
    import: import_gpr --out {out} {input} --positions {positions} --odometry-from-positions --trace-rate 10
    map_stride_m: 0.5
    # 8 m windows: NCC R@1 (0.5 m) on the train lines 0.81 / 0.84 / 0.86 with 3 / 5 / 8 m.
    # The automatic gain control over the overlay's capped gain (train lines, NCC / DEC R@1,
    # DEC across days): off 0.86 / 0.88 / 0.47; 20 ns window, at most 10x 0.91 / 0.90 / 0.64;
    # 30 ns 0.91 / 0.91 / 0.68; 50 ns 0.91 / 0.92 / 0.71 (this); 50 ns at most 30x 0.91 / 0.92 /
    # 0.69 (docs/evaluation.md, "Automatic gain control"). GPR-O loses with it (NCC 0.98 ->
    # 0.11-0.63 for every window and cap tried) and keeps the overlay's input.
    sets: [window_spacing_m=0.25, window_length=32, agc_window_ns=50, agc_max_gain=10]
    # Cross-day column: each test line with a neighbour (k +- 1) recorded on another day
    # (the date is line 3 of the .HD), against a map of only the test lines of other days.
    cross_day: true

# Rows. config real: config/localizer.yaml + real_overlay + the site's sets; shipped: the
# weights' own preprocessing and window (config/localizer.yaml, their window_spacing_m).
# Weights trained on the overlay's input get it on every site: a site's own preprocessing
# (GPR_SEAL's gain and background, the AGC) is for the other rows.
overlay_input: &overlay_input
  gpr-seal: [gain_max=3.0, background_window=0, crop_end_ns=100.0, agc_window_ns=0]
  flagogna: [agc_window_ns=0]
# The same weights on GPR_SEAL's own input: the overlay's crop (100 ns, a 100 MHz unit's
# depth) scaled toward this 300 MHz antenna's and a 300-column (15 m) mean-trace removal,
# declared in a copy of the weights (`weights_input`; scripts/weights_for_input.py: the
# tensors unchanged). Chosen on GPR_SEAL's train lines 1-20 with the leave-one-site-out
# weights, which never saw the site (EDENet alone / fused with DEC at 0.8, R@1 at 0.5 m):
# the overlay's input 0.56 / 0.83; crop 25 / 33 / 40 / 50 / 60 ns 0.53 / 0.62 / 0.65 / 0.60 /
# 0.60; crop 33 with background 150 0.68; crop 40 with background 75 / 150 / 300 0.67 / 0.70
# / 0.71 (fused 0.96); crop 50, background 150 0.56; 0.02 m or 0.03 m columns (2-3 m
# windows) 0.43-0.50; the depth gain scaled 3x 0.61, dewow 1.7 ns 0.65, an AGC of 15 ns 0.46
# (docs/evaluation.md, "GPR_SEAL's own input for the weights"). GPR-O (background 300: 0.84 ->
# 0.85, fused 0.93 -> 0.95) and flagogna (background 150: 0.53 -> 0.53, fused 0.87 -> 0.85)
# keep the overlay's input.
seal_input: &seal_input
  gpr-seal: [crop_end_ns=40.0, background_window=300]
methods:
  - {label: ncc, config: real}
  # the same NCC with the reference's windows (2 m GPR-O, 5 m flagogna), to set beside it
  - {label: ncc_refwin, method: ncc, config: real,
     site_sets: {gpr-o: [window_length=40], flagogna: [window_length=20], gpr-seal: [window_length=40]}}
  # |r|: cross-day neighbours on flagogna are polarity-inverted (docs/evaluation.md)
  - {label: ncc_abs, config: real}
  - {label: dec, config: real}
  - {label: edenet_cmu, weights: config/weights/edenet_cmu_v1.edenet, config: shipped}
  # EDENet trained on the train lines of the sites (docs/edenet.md, "Real grids"; kept with
  # its checkpoint in training/, not shipped); skipped while absent.
  - {label: edenet_real, weights: training/edenet_real_v1/edenet_real_v1.edenet, config: real,
     sets: [window_spacing_m=0.05, window_length=100],
     site_sets: *overlay_input}
  # The same fine-tuned further with GPR_SEAL's train lines 1-20 added and polarity flips
  # (docs/edenet.md, "Real grids"): the shipped real-ground weights
  # (config/weights/edenet_real_v1.edenet is this file), and the localizer's row (online).
  - {label: edenet_real_v2, weights: training/edenet_real_v2/edenet_real_v2.edenet, config: real, online: true,
     sets: [window_spacing_m=0.05, window_length=100],
     site_sets: *overlay_input, weights_input: *seal_input}
  # Leave-one-site-out: a user with a new site has no training lines from it. Each site's
  # column comes from weights fine-tuned (from the cmu weights) on the train lines of the
  # two other sites only, validated on their validation lines (docs/edenet.md, "Real
  # grids"); `weights` names one file per site. Skipped while a file is absent.
  - {label: edenet_loso, config: real,
     weights: {gpr-o: training/edenet_real_loso/edenet_real_without_gpr-o.edenet,
               gpr-seal: training/edenet_real_loso/edenet_real_without_gpr-seal.edenet,
               flagogna: training/edenet_real_loso/edenet_real_without_flagogna.edenet},
     sets: [window_spacing_m=0.05, window_length=100],
     site_sets: *overlay_input, weights_input: *seal_input}
  # The real-ground weights' shortlist (their 10 best) ordered again by DEC's similarity
  # (evaluation.methods.rerank; evaluate.py's LABEL+dec). Evaluation only: the localizer
  # does not re-rank yet. DEC rather than NCC was chosen on the train lines with the
  # leave-one-site-out weights and on the simulator's validation worlds (docs/evaluation.md,
  # "Re-ranking the shortlist").
  - {label: edenet_real_v2_dec, method: edenet_real_v2_dec+dec,
     weights: training/edenet_real_v2/edenet_real_v2.edenet, config: real,
     sets: [window_spacing_m=0.05, window_length=100],
     site_sets: *overlay_input, weights_input: *seal_input}
  - {label: edenet_loso_dec, method: edenet_loso_dec+dec, config: real,
     weights: {gpr-o: training/edenet_real_loso/edenet_real_without_gpr-o.edenet,
               gpr-seal: training/edenet_real_loso/edenet_real_without_gpr-seal.edenet,
               flagogna: training/edenet_real_loso/edenet_real_without_flagogna.edenet},
     sets: [window_spacing_m=0.05, window_length=100],
     site_sets: *overlay_input, weights_input: *seal_input}
  # The real-ground weights' descriptor and DEC's fused into one (evaluation.methods.fused:
  # similarity 0.2 EDENet + 0.8 DEC, one search). The weight was chosen on the train lines with
  # weights that never saw them (the leave-one-site-out ones, and weights trained without
  # flagogna's second day on that day's lines 40-59): R@1 at 0.5 m, DEC weight 0 / 0.5 / 0.7 /
  # 0.8 / 0.9, GPR-O 0.81 / 0.91 / 0.92 / 0.92 / 0.91, GPR_SEAL 0.50 / 0.69 / 0.74 / 0.77 /
  # 0.77, flagogna 0.53 / 0.78 / 0.84 / 0.87 / 0.89, flagogna 40-59 0.72 / 0.85 / 0.88 / 0.89 /
  # 0.91 (docs/evaluation.md, "EDENet and DEC fused"). Online: the localizer with
  # config/localizer_real_fused.yaml (descriptor_dec_weight 0.8, its own filter scales).
  - {label: edenet_real_v2_fused, method: "edenet_real_v2_fused*dec0.8",
     weights: training/edenet_real_v2/edenet_real_v2.edenet, config: real,
     online: true, overlays: [config/localizer_real_fused.yaml],
     sets: [window_spacing_m=0.05, window_length=100],
     site_sets: *overlay_input, weights_input: *seal_input}
  - {label: edenet_loso_fused, method: "edenet_loso_fused*dec0.8", config: real,
     weights: {gpr-o: training/edenet_real_loso/edenet_real_without_gpr-o.edenet,
               gpr-seal: training/edenet_real_loso/edenet_real_without_gpr-seal.edenet,
               flagogna: training/edenet_real_loso/edenet_real_without_flagogna.edenet},
     sets: [window_spacing_m=0.05, window_length=100],
     site_sets: *overlay_input, weights_input: *seal_input}
  # The real-ground weights fine-tuned on the overlay's input with the automatic gain control
  # (20 ns, at most 10x) on every site (docs/edenet.md, "Real grids with the automatic gain
  # control"; training/edenet_real_agc/, not shipped): alone and fused with DEC as above.
  - {label: edenet_real_agc, weights: training/edenet_real_agc/edenet_real_agc.edenet, config: real,
     sets: [window_spacing_m=0.05, window_length=100, agc_window_ns=20, agc_max_gain=10],
     site_sets: {gpr-seal: [gain_max=3.0, background_window=0, crop_end_ns=100.0]}}
  - {label: edenet_real_agc_fused, method: "edenet_real_agc_fused*dec0.8",
     weights: training/edenet_real_agc/edenet_real_agc.edenet, config: real,
     sets: [window_spacing_m=0.05, window_length=100, agc_window_ns=20, agc_max_gain=10],
     site_sets: {gpr-seal: [gain_max=3.0, background_window=0, crop_end_ns=100.0]}}
  # The real-ground weights fine-tuned with their recipe, GPR_SEAL's train lines on GPR_SEAL's
  # own input (train_edenet.py --world-set; training/edenet_real_site_inputs/, not shipped):
  # alone and fused with DEC as above.
  - {label: edenet_real_site_inputs, weights: training/edenet_real_site_inputs/edenet_real_site_inputs.edenet,
     config: real, sets: [window_spacing_m=0.05, window_length=100],
     site_sets: *overlay_input, weights_input: *seal_input}
  - {label: edenet_real_site_inputs_fused, method: "edenet_real_site_inputs_fused*dec0.8",
     weights: training/edenet_real_site_inputs/edenet_real_site_inputs.edenet,
     config: real, sets: [window_spacing_m=0.05, window_length=100],
     site_sets: *overlay_input, weights_input: *seal_input}
