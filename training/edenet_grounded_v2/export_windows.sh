#!/bin/bash
# The training windows of edenet_grounded_v2: grounded_v1 training worlds, each run exported
# as driven into world_<seed>/ and driven back (export_windows --reverse) into
# world_<seed>_rev/. The trainer pairs windows only within one folder (one metric frame and,
# here, one direction of travel), so a window's positives are always driven its way; the
# suite's query_reverse run, driven back as recorded, belongs with the reversed passes.
# Usage (from the repository root, after make build):
#   build/devel/env.sh scripts/generate_suite.py config/suites/grounded_v1.yaml --cache /tmp/g2/suites \
#       --sets train --worlds 1001,1002,1003,1004,1005
#   training/edenet_grounded_v2/export_windows.sh /tmp/g2/suites/grounded_v1/train /tmp/g2 1001 1002 1003 1004 1005
# EXPORT_ARGS (e.g. "--set background_window=500") goes to every export_windows call.
set -e
S=$1; OUT=$2; shift 2
B=build/devel
EXP=$B/lib/edenet_localization/export_windows
for w in "$@"; do
  f=$OUT/windows/world_$w; r=$OUT/windows/world_${w}_rev
  mkdir -p $f $r $OUT/links/world_$w $OUT/links/world_${w}_rev
  for run in map_sunny query_sunny query_rainy query_snowy query_multilane query_reverse; do
    # the folder a window file's source bag sits in names its frame: one link per direction
    ln -sf "$(realpath $S/world_$w/$run.bag)" $OUT/links/world_$w/$run.bag
    ln -sf "$(realpath $S/world_$w/$run.bag)" $OUT/links/world_${w}_rev/$run.bag
    if [ $run = query_reverse ]; then
      $B/env.sh $EXP --bag $OUT/links/world_${w}_rev/$run.bag --out $r/$run.h5 --quiet ${EXPORT_ARGS:-}
      $B/env.sh $EXP --bag $OUT/links/world_$w/$run.bag --reverse --out $f/${run}_back.h5 --quiet ${EXPORT_ARGS:-}
    else
      $B/env.sh $EXP --bag $OUT/links/world_$w/$run.bag --out $f/$run.h5 --quiet ${EXPORT_ARGS:-}
      $B/env.sh $EXP --bag $OUT/links/world_${w}_rev/$run.bag --reverse --out $r/${run}_back.h5 --quiet ${EXPORT_ARGS:-}
    fi
  done
done
