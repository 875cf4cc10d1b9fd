#!/usr/bin/env bash
# Builds the localizer rostests' data (run by the build, target localizer_test_data):
# a 300 m sunny mapping run of simulator world 3 and its map (default weights; also fused
# with DEC), a rainy
# query over part of it, and a kidnap bag: 12 s of a sunny query, then the drive goes on
# ~60 m further along the route (splice_bags.py; odometry continuous, truth jumps).
# Usage: make_test_data.sh DEVEL_DIR OUT_DIR
set -euo pipefail
DEVEL=$1
OUT=$2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
TOOLS="$DEVEL/lib/edenet_localization"
ENV="$DEVEL/env.sh"
mkdir -p "$OUT"
sim() { "$ENV" "$TOOLS/gpr_simulate" --world-seed 3 --sensor grounded --quiet "$@"; }

sim --run-seed 1 --condition sunny --start 50 --length 300 --out "$OUT/map_sunny.bag"
"$ENV" "$TOOLS/build_map" --bag "$OUT/map_sunny.bag" --weights "$ROOT/config/weights/edenet_grounded_v2.edenet" \
  --out "$OUT/map.h5" --utm-zone 19N --config "$ROOT/config/localizer.yaml" --quiet
# The same map with the fused descriptor (descriptor_dec_weight 0.8, the real overlay's): make
# bench's per-sweep cost of the fusion.
"$ENV" "$TOOLS/build_map" --bag "$OUT/map_sunny.bag" --weights "$ROOT/config/weights/edenet_grounded_v2.edenet" \
  --out "$OUT/map_fused.h5" --utm-zone 19N --config "$ROOT/config/localizer.yaml" --set descriptor_dec_weight=0.8 --quiet
rm -f "$OUT/map_sunny.bag"  # 70 MB the tests never read
sim --run-seed 2 --condition rainy --start 100 --length 160 --out "$OUT/query_rainy.bag"
sim --run-seed 3 --condition sunny --start 100 --length 220 --out "$OUT/query_sunny.bag"
"$ENV" /usr/bin/python3 "$ROOT/scripts/splice_bags.py" "$OUT/query_sunny.bag" "$OUT/kidnap.bag" --first 0 12 --second 20 30
rm -f "$OUT/query_sunny.bag"
