#!/bin/bash
# Confidence calibration of the real-ground weights: localize_bag on each validation line of
# each site (never trained on, never a test line) against a map of that site's other
# validation lines, with config/localizer_real.yaml's filter settings but no calibration,
# then scripts/calibrate_confidence.py over every replay (RADIUS, default 0.5 m: the
# overlay's filter_confidence_radius_m).
#   training/edenet_real_v2/calibrate.sh WEIGHTS OUT_DIR
# OVERLAY=FILE adds an overlay after config/localizer_real.yaml (config/localizer_real_fused.yaml).
# Bags: the imports of `make eval-real` (~/.cache/edenet/real_grids/train/bags).
set -euo pipefail
W=$(realpath "$1"); OUT=$2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
E=$ROOT/build/devel/env.sh; B=$ROOT/build/devel/lib/edenet_localization
BAGS=${BAGS:-$HOME/.cache/edenet/real_grids/train/bags}
S="--overlay $ROOT/config/localizer_real.yaml ${OVERLAY:+--overlay $(realpath "$OVERLAY")} --set window_spacing_m=0.05 --set window_length=100 --set filter_confidence_calibration= --set filter_confidence_radius_m=${RADIUS:-0.5}"
mkdir -p "$OUT"
declare -A VAL=([gpr-o]="12 13 14" [flagogna]="52 53 54 55 56 57 58 59" [gpr-seal]="21 22 23 24")
for site in gpr-o flagogna gpr-seal; do
  for q in ${VAL[$site]}; do
    maps=""; for m in ${VAL[$site]}; do [ "$m" != "$q" ] && maps="$maps --bag $BAGS/$site/line$(printf %03d $m).bag"; done
    $E $B/build_map $maps --weights "$W" $S --utm-zone 33N --quiet --out "$OUT/${site}_$q.h5" > /dev/null
    $E $B/localize_bag --map "$OUT/${site}_$q.h5" --bag "$BAGS/$site/line$(printf %03d $q).bag" --weights "$W" $S \
      --out "$OUT/${site}_$q.csv" --quiet > /dev/null
  done
done
$E /usr/bin/python3 "$ROOT/scripts/calibrate_confidence.py" "$OUT"/*.csv --radius "${RADIUS:-0.5}"
