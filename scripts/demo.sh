#!/usr/bin/env bash
# `make demo`: the package's main job on generated data, end to end on a real master.
#  1. simulate a short GPR survey bag (grounded 11 x 369 array, sunny) with gpr_simulate;
#  2. start a private roscore, the nodelet manager and the localizer from the shipped
#     launch file;
#  3. play the bag at its real rate and summarise what the localizer reported on
#     /diagnostics (sweeps accepted/rejected, input rate, window fill and resets).
# EDENet retrieval and the pose filter join this chain in later releases (README, Status).
# Usage: scripts/demo.sh [build_dir]
set -euo pipefail
BUILD=$(cd "${1:-build}" && pwd)
ROOT=$(cd "$(dirname "$0")/.." && pwd)
DEMO="$BUILD/demo"
mkdir -p "$DEMO" "$BUILD/ros_home"
export ROS_HOSTNAME=localhost ROS_HOME="$BUILD/ros_home"
export ROS_MASTER_URI=http://localhost:11571   # private port: never disturbs a running master
ENV="$BUILD/devel/env.sh"

BAG="$DEMO/demo_sunny.bag"
if [[ ! -s "$BAG" ]]; then
  echo "== simulating a 240 m survey (grounded array, sunny, 30 s) -> $BAG"
  "$ENV" "$BUILD/devel/lib/edenet_localization/gpr_simulate" --world-seed 1 --sensor grounded --condition sunny \
    --length 240 --quiet --out "$BAG"
fi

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

echo "== roslaunch edenet_localization localizer.launch (nodelet in its own manager)"
"$ENV" roslaunch edenet_localization localizer.launch >"$DEMO/localizer.log" 2>&1 &
pids+=($!)
"$ENV" "$ROOT/scripts/diagnostics_summary.py" --timeout 600 >"$DEMO/summary.txt" &
summary=$!
sleep 3

echo "== rosbag play $BAG"
"$ENV" rosbag play --quiet "$BAG"
wait $summary || { cat "$DEMO/summary.txt"; echo "demo FAILED: the localizer accepted no sweep (see $DEMO/localizer.log)" >&2; exit 1; }
echo "== localizer report"
cat "$DEMO/summary.txt"
