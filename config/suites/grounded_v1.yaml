# Benchmark suite "grounded_v1": GROUNDED-style 11 x 369 array at 126 Hz.
# Versioned: numbers in the README name the suite they came from; change a value ->
# bump the version (new file), never edit a published suite.
# Generate:  scripts/generate_suite.py config/suites/grounded_v1.yaml --cache ~/.cache/edenet/suites
# Each run of each world becomes <cache>/grounded_v1/world_<seed>/<run>.bag; the actual
# run seed is world_seed * 1000 + run_seed so no two runs share their noise.
suite: grounded_v1
version: 1
sensor: grounded
route_length_m: 6000          # every world's route (several km, one UTM zone: 19N)
test_worlds: [101, 102]       # evaluation only
train_worlds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008]  # disjoint from test_worlds
runs:
  # The prior map: clear weather, lane centre, RTK ground truth.
  - {name: map_sunny,         role: map,   condition: sunny, lane_offset_m: 0.0, speed_mps: 8.0,  gps: rtk,      run_seed: 1, start_m: 100, length_m: 2500}
  # Revisits: same ground, other lane position / speed / weather; consumer GPS.
  - {name: query_sunny,       role: query, condition: sunny, lane_offset_m: 0.3, speed_mps: 10.0, gps: consumer, run_seed: 2, start_m: 110, length_m: 2400}
  - {name: query_rainy,       role: query, condition: rainy, lane_offset_m: 0.2, speed_mps: 8.0,  gps: consumer, run_seed: 3, start_m: 110, length_m: 2400}
  - {name: query_snowy,       role: query, condition: snowy, lane_offset_m: -0.2, speed_mps: 7.0, gps: consumer, run_seed: 4, start_m: 110, length_m: 2400}
  - {name: query_multilane,   role: query, condition: sunny, lane_offset_m: 3.5, speed_mps: 9.0,  gps: consumer, run_seed: 5, start_m: 110, length_m: 2400}
  # The other direction: the sunny revisit's lane and speed, driven from the stretch's far
  # end back (gpr_simulate --reverse); searched against the map run in both directions
  # (build_map --both-directions). Added beside the runs above, which it leaves unchanged.
  - {name: query_reverse,     role: query, condition: sunny, lane_offset_m: 0.3, speed_mps: 10.0, gps: consumer, run_seed: 6, start_m: 110, length_m: 2400, reverse: true}
