#!/usr/bin/env bash
# `make demo`: the package's main job on generated data, end to end on a real master.
#  1. simulate the demo suite (config/suites/demo_v1.yaml): a 300 m sunny mapping run and
#     a rainy query over the same road (gpr_simulate, seconds; cached in build/demo);
#  2. build the map with the default weights (build_map);
#  3. start a private roscore and the localizer nodelet from the shipped launch file;
#  4. play the rainy query bag at its real rate, score the localizer's output against
#     the bag's ground truth (scripts/localization_monitor.py, which also writes the
#     outputs as a CSV that scripts/score_replay.py scores again and draws: the estimated
#     trajectory against the truth coloured by error, and the error over time, as a PNG)
#     and summarise diagnostics.
# Usage: scripts/demo.sh [build_dir]
set -euo pipefail
BUILD=$(cd "${1:-build}" && pwd)
ROOT=$(cd "$(dirname "$0")/.." && pwd)
DEMO="$BUILD/demo"
mkdir -p "$DEMO" "$BUILD/ros_home"
export ROS_HOSTNAME=localhost ROS_HOME="$BUILD/ros_home"
export ROS_MASTER_URI=http://localhost:11571   # private port: never disturbs a running master
ENV="$BUILD/devel/env.sh"
TOOLS="$BUILD/devel/lib/edenet_localization"
# The weights of config/localizer.yaml (what the launch file runs too).
WEIGHTS=$("$ENV" /usr/bin/python3 -c 'from edenet_localization.defaults import default_weights; print(default_weights())')

echo "== simulating the demo suite (sunny mapping run + rainy query, 300 m of road)"
"$ENV" /usr/bin/python3 "$ROOT/scripts/generate_suite.py" "$ROOT/config/suites/demo_v1.yaml" \
  --cache "$DEMO/suites" --build "$BUILD" >"$DEMO/generate.log" 2>&1 || { cat "$DEMO/generate.log"; exit 1; }
RUNS=$(ls -d "$DEMO"/suites/demo_v1/*/world_* | head -1)
MAP="$DEMO/map_sunny.h5"
echo "== build_map $RUNS/map_sunny.bag -> $MAP"
"$ENV" "$TOOLS/build_map" --bag "$RUNS/map_sunny.bag" --weights "$WEIGHTS" --out "$MAP" --utm-zone 19N --quiet

pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

echo "== starting roscore on $ROS_MASTER_URI"
"$ENV" roscore -p 11571 >"$DEMO/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  "$ENV" rosparam get /rosdistro >/dev/null 2>&1 && break
  sleep 0.2
done
"$ENV" rosparam get /rosdistro >/dev/null 2>&1 || { echo "roscore did not come up (see $DEMO/roscore.log)" >&2; exit 1; }
# ROS time follows the bag (rosbag play --clock), as a replay into a running stack should.
"$ENV" rosparam set use_sim_time true

echo "== roslaunch edenet_localization localizer.launch map:=$MAP (nodelet in its own manager)"
"$ENV" roslaunch edenet_localization localizer.launch map:="$MAP" scan_topic:=/gpr/scan odom_topic:=/odom \
  >"$DEMO/localizer.log" 2>&1 &
pids+=($!)
"$ENV" /usr/bin/python3 "$ROOT/scripts/localization_monitor.py" --json "$DEMO/summary.json" --csv "$DEMO/outputs.csv" \
  >"$DEMO/score.txt" &
score=$!
"$ENV" /usr/bin/python3 "$ROOT/scripts/diagnostics_summary.py" --timeout 600 >"$DEMO/diagnostics.txt" &
diag=$!
sleep 3

echo "== rosbag play $RUNS/query_rainy.bag (rainy, lane offset 0.2 m, consumer GPS unused)"
"$ENV" rosbag play --quiet --clock --delay 2 "$RUNS/query_rainy.bag"  # --delay: subscribers connect first
wait $score || { cat "$DEMO/score.txt"; echo "demo FAILED: no localization output (see $DEMO/localizer.log)" >&2; exit 1; }
wait $diag || true
echo "== localization against ground truth (the outputs: $DEMO/outputs.csv; scripts/score_replay.py scores such a file)"
cat "$DEMO/score.txt"
"$ENV" /usr/bin/python3 "$ROOT/scripts/score_replay.py" "$DEMO/outputs.csv" --png "$DEMO/trajectory.png" | tail -1
echo "== localizer diagnostics"
cat "$DEMO/diagnostics.txt"
