#!/bin/bash
# The localizer on the validation worlds (301-316): the worlds every filter setting and
# every candidate's scales were chosen on; make eval's test worlds are never used for a
# choice. Per world a 600 m sunny map run (RTK) and 450 m queries on the mapped stretch:
# sunny 0.3 m off the map's lane, rainy, snowy, and a lane 3.5 m over that the map never
# drove (multilane; the reverse drive is for retrieval, eval_retrieval.py), and two kidnaps
# spliced from them (splice_bags.py): the sunny drive jumps 100 m ahead after 15 s, the rainy
# one 240 m back after 35 s (re-localized after how many metres: the pooled kidnap line). Simulates each
# world once into DIR, builds its map with WEIGHTS (once per weights file and MAP_ARGS),
# replays every query with localize_bag and scores each condition over the worlds
# (score_replay.py: per run, then pooled).
#
#   scripts/validation_worlds.sh DIR WEIGHTS TAG [localize_bag options, e.g. --set key=value]
#   MAP_ARGS="--overlay FILE" scripts/validation_worlds.sh ...   # options for build_map too
#   MAP_GROUP=4 scripts/validation_worlds.sh ...   # each world against the map runs of its
#       group of four (WORLDS in order: 301-304, 305-308, ...): 2.4 km of map, as the test
#       suites' 2.5 km; one world's 600 m map reads the confidence higher than the test
#       suites' maps do (docs/localizer.md, "Map size")
#
# Replays land in DIR/replays/TAG/<world>_<condition>.csv, summaries in DIR/replays/TAG.json.
set -euo pipefail
[ $# -ge 3 ] || { sed -n 2,18p "$0"; exit 2; }
DIR=$1; W=$(realpath "$2"); TAG=$3; shift 3
ROOT=$(cd "$(dirname "$0")/.." && pwd)
E=$ROOT/build/devel/env.sh; T=$ROOT/build/devel/lib/edenet_localization
[ -f "$W" ] || { echo "validation_worlds: weights $W: no such file" >&2; exit 1; }
# Sixteen since 24 Dec 2026: on 301-304 alone the unmapped lane's confident false fixes read a
# third of what 305-316 showed (docs/localizer.md, "Sixteen validation worlds").
WORLDS=${WORLDS:-$(seq -s' ' 301 316)}
CONDITIONS="sunny rainy snowy multilane kidnap_sunny kidnap_rainy"
MAP_GROUP=${MAP_GROUP:-1}
[[ $MAP_GROUP =~ ^[1-9][0-9]*$ ]] || { echo "validation_worlds: MAP_GROUP=$MAP_GROUP: expected a whole number >= 1" >&2; exit 1; }
read -r -a WORLD_LIST <<< "$WORLDS"
MAP_KEY=$(echo "$(sha256sum "$W" | cut -c1-16) ${MAP_ARGS:-}" | sha256sum | cut -c1-12)
OUT=$DIR/replays/$TAG; mkdir -p "$OUT"
for WORLD in $WORLDS; do
  D=$DIR/w$WORLD; mkdir -p "$D"
  S="$E $T/gpr_simulate --world-seed $WORLD --route-length 1000 --quiet"
  # gpr_simulate writes each bag atomically: an interrupted run leaves no half bag to reuse
  [ -f "$D/map.bag" ] || $S --run-seed 1 --condition sunny --lane-offset 0 --speed 8 --gps rtk --start 100 --length 600 --out "$D/map.bag"
  [ -f "$D/sunny.bag" ] || $S --run-seed 2 --gps consumer --condition sunny --lane-offset 0.3 --speed 10 --start 150 --length 450 --out "$D/sunny.bag"
  [ -f "$D/rainy.bag" ] || $S --run-seed 3 --gps consumer --condition rainy --lane-offset 0.2 --speed 8 --start 150 --length 450 --out "$D/rainy.bag"
  [ -f "$D/snowy.bag" ] || $S --run-seed 4 --gps consumer --condition snowy --lane-offset -0.2 --speed 7 --start 150 --length 450 --out "$D/snowy.bag"
  [ -f "$D/multilane.bag" ] || $S --run-seed 5 --gps consumer --condition sunny --lane-offset 3.5 --speed 9 --start 150 --length 450 --out "$D/multilane.bag"
  [ -f "$D/reverse.bag" ] || $S --run-seed 6 --gps consumer --condition sunny --lane-offset 0.3 --speed 10 --start 150 --length 450 --reverse --out "$D/reverse.bag"
  SPLICE="$E /usr/bin/python3 $ROOT/scripts/splice_bags.py"
  [ -f "$D/kidnap_sunny.bag" ] || $SPLICE "$D/sunny.bag" "$D/kidnap_sunny.bag" --first 0 15 --second 25 40
  [ -f "$D/kidnap_rainy.bag" ] || $SPLICE "$D/rainy.bag" "$D/kidnap_rainy.bag" --first 20 35 --second 5 20
done
for I in "${!WORLD_LIST[@]}"; do
  WORLD=${WORLD_LIST[$I]}; D=$DIR/w$WORLD
  if [ "$MAP_GROUP" = 1 ]; then
    MAP=$D/map_$MAP_KEY.h5; MAP_BAGS=(--bag "$D/map.bag")
  else  # the worlds are far apart (origins up to 20 km off): the others' runs are distractors
    GROUP=("${WORLD_LIST[@]:$(( I / MAP_GROUP * MAP_GROUP )):$MAP_GROUP}")
    MAP=$DIR/map_${MAP_KEY}_$(IFS=-; echo "${GROUP[*]}").h5; MAP_BAGS=()
    for G in "${GROUP[@]}"; do MAP_BAGS+=(--bag "$DIR/w$G/map.bag"); done
  fi
  # shellcheck disable=SC2086  # MAP_ARGS is a list of options
  [ -f "$MAP" ] || $E $T/build_map "${MAP_BAGS[@]}" --weights "$W" ${MAP_ARGS:-} --out "$MAP" --utm-zone 19N --quiet
  PIDS=""
  for Q in $CONDITIONS; do
    $E $T/localize_bag --map "$MAP" --weights "$W" ${MAP_ARGS:-} --bag "$D/$Q.bag" --out "$OUT/${WORLD}_$Q.csv" \
      --quiet "$@" > "$OUT/${WORLD}_$Q.log" 2>&1 &
    PIDS="$PIDS $!"
  done
  for P in $PIDS; do wait "$P" || { echo "validation_worlds: a replay of world $WORLD failed (logs: $OUT/${WORLD}_*.log)" >&2; exit 1; }; done
done
for Q in $CONDITIONS; do
  echo "=== $Q (worlds $WORLDS)"
  $E /usr/bin/python3 "$ROOT/scripts/score_replay.py" $(for WORLD in $WORLDS; do echo "$OUT/${WORLD}_$Q.csv"; done) \
    --json "$OUT/$Q.json" | sed -n '/^== pooled/,$p'
done
