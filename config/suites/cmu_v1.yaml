# Benchmark suite "cmu_v1": CMU-GPR-style single channel (Noggin 500: 1 x 201, ~20 Hz,
# 500 MHz, ground-coupled) on a push cart at walking pace. See grounded_v1.yaml for the
# conventions (versioning, cache layout, run seeds).
suite: cmu_v1
version: 1
sensor: cmu
route_length_m: 3000
test_worlds: [201, 202]
train_worlds: [2001, 2002, 2003, 2004, 2005, 2006]
runs:
  - {name: map_sunny,       role: map,   condition: sunny, lane_offset_m: 0.0,  speed_mps: 0.8, gps: rtk,      run_seed: 1, start_m: 100, length_m: 2200}
  - {name: query_sunny,     role: query, condition: sunny, lane_offset_m: 0.1,  speed_mps: 1.0, gps: consumer, run_seed: 2, start_m: 110, length_m: 2100}
  - {name: query_rainy,     role: query, condition: rainy, lane_offset_m: 0.05, speed_mps: 0.8, gps: consumer, run_seed: 3, start_m: 110, length_m: 2100}
  - {name: query_snowy,     role: query, condition: snowy, lane_offset_m: -0.1, speed_mps: 0.7, gps: consumer, run_seed: 4, start_m: 110, length_m: 2100}
  - {name: query_multilane, role: query, condition: sunny, lane_offset_m: 1.5,  speed_mps: 0.9, gps: consumer, run_seed: 5, start_m: 110, length_m: 2100}
  # The other direction (gpr_simulate --reverse), against the map in both directions.
  - {name: query_reverse,   role: query, condition: sunny, lane_offset_m: 0.1,  speed_mps: 1.0, gps: consumer, run_seed: 6, start_m: 110, length_m: 2100, reverse: true}
