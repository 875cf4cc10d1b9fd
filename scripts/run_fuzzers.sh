#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build (make fuzz) for a time budget each, from its
# committed corpus, then merges the inputs that reached new coverage back into that corpus
# (test/fuzz/corpus/<target>: commit them). Prints executions, coverage and findings per
# target; exits 1 when any target crashed, leaked, hung or reported under a sanitizer.
# Usage: scripts/run_fuzzers.sh BUILD_DIR SECONDS_PER_TARGET [target ...]
set -uo pipefail
BUILD=$(cd "$1" && pwd)
SECONDS_PER=$2
shift 2
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN="$BUILD-devel/lib/edenet_localization"
TARGETS=("$@")
[[ ${#TARGETS[@]} -eq 0 ]] && TARGETS=(weights map yaml sweep dt1 dzt mala cmu npy ipr)
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=0
summary=()
for t in "${TARGETS[@]}"; do
  work="$BUILD/corpus_work/$t" findings="$BUILD/findings/$t"
  mkdir -p "$work" "$findings" "$ROOT/test/fuzz/corpus/$t"
  log="$BUILD/fuzz_$t.log"
  echo "== fuzz_$t: ${SECONDS_PER}s"
  "$BIN/fuzz_$t" -max_total_time="$SECONDS_PER" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$work" "$ROOT/test/fuzz/corpus/$t" > "$log" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
  crashes=$(find "$findings" -type f | wc -l)
  if [[ $rc -ne 0 || $crashes -ne 0 ]]; then
    failed=1
    echo "fuzz_$t: FINDING (exit $rc); inputs in $findings; log $log" >&2
    grep -m5 -E 'ERROR: |SUMMARY: ' "$log" >&2
  fi
  # Keep what reached new coverage (the committed corpus stays small: only new features).
  "$BIN/fuzz_$t" -merge=1 -timeout=10 -rss_limit_mb=2048 "$ROOT/test/fuzz/corpus/$t" "$work" >> "$log" 2>&1
  summary+=("$(printf '%-8s %10s execs  %6s edges  %3d findings  corpus %4d files' "$t" "$execs" "$cov" "$crashes" \
                "$(ls "$ROOT/test/fuzz/corpus/$t" | wc -l)")")
done
echo "== fuzz summary (${SECONDS_PER}s per target)"
printf '%s\n' "${summary[@]}"
exit $failed
