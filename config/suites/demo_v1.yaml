# Suite "demo_v1": a short version of grounded_v1 for `make demo` (one world, 300 m runs,
# generated on the fly in seconds). Seeds are disjoint from every test/train world.
suite: demo_v1
version: 1
sensor: grounded
route_length_m: 1500
test_worlds: [9001]
train_worlds: []
runs:
  - {name: map_sunny,   role: map,   condition: sunny, lane_offset_m: 0.0, speed_mps: 8.0,  gps: rtk,      run_seed: 1, start_m: 100, length_m: 300}
  - {name: query_sunny, role: query, condition: sunny, lane_offset_m: 0.3, speed_mps: 10.0, gps: consumer, run_seed: 2, start_m: 110, length_m: 280}
  - {name: query_rainy, role: query, condition: rainy, lane_offset_m: 0.2, speed_mps: 8.0,  gps: consumer, run_seed: 3, start_m: 110, length_m: 280}
  - {name: query_snowy, role: query, condition: snowy, lane_offset_m: -0.2, speed_mps: 7.0, gps: consumer, run_seed: 4, start_m: 110, length_m: 280}
