#!/usr/bin/env bash
# Runs every test (scripts/run_tests.sh) against a sanitizer build (make sanitize): any
# ASan, UBSan or LSan report aborts the process under test, which fails its test.
# The nodelet manager is Debian's uninstrumented binary: the launch files put
# $EDENET_LAUNCH_PREFIX in front of it, here a preload of the sanitizer runtimes so the
# instrumented plugin can load. Usage: scripts/run_sanitized_tests.sh [build_dir]
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
ASAN_LIB=$(gcc -print-file-name=libasan.so)
UBSAN_LIB=$(gcc -print-file-name=libubsan.so)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_odr_violation=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Leaks of third-party code we cannot fix, each with its reason, in the suppressions file.
export LSAN_OPTIONS="suppressions=$ROOT/test/sanitizer/lsan.supp:print_suppressions=0"
# Debian's nodelet manager: its own (uninstrumented) allocations at exit are not ours.
export EDENET_LAUNCH_PREFIX="env LD_PRELOAD=$ASAN_LIB:$UBSAN_LIB ASAN_OPTIONS=detect_leaks=0:halt_on_error=1"
# The instrumented node handles ~40-65 sweeps/s where a bag plays 126 (CI's rates replay,
# sanitized: 67 Hz; this VM on 24 Dec 2026: 40.9 Hz): the replay rostests play their bags at
# 0.3x (38 Hz) so it keeps up and every bound holds as set (the rate bounds scale with the
# speed). At 0.4x (50 Hz) the kidnap replay once lost two 1.7 s stretches of sweeps and its
# window with them (re-localized never, TRACKING 78 % against 80 %).
export EDENET_REPLAY_RATE=0.3
exec "$ROOT/scripts/run_tests.sh" "$@"
