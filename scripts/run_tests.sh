#!/usr/bin/env bash
# Runs every test of the package: gtest and rostest through ctest, Python tests through
# pytest, all in the package's environment. Prints "N passed, N failed" last and exits
# non-zero when anything failed. Usage: scripts/run_tests.sh [build_dir]
set -uo pipefail
BUILD=$(cd "${1:-build}" && pwd)
ROOT=$(cd "$(dirname "$0")/.." && pwd)
RESULTS="$BUILD/test_results"
rm -rf "$RESULTS"                       # stale XML would hide a test that no longer runs
mkdir -p "$RESULTS/edenet_localization" "$BUILD/ros_home"
export ROS_HOSTNAME=localhost          # rostest fails when the hostname does not resolve
export ROS_HOME="$BUILD/ros_home"
export PYTHONDONTWRITEBYTECODE=1
export EDENET_BUILD_DIR="$BUILD"        # test_install_space.py installs this build
# ROS tools with a "#!/usr/bin/env python3" line (rostest's hztest) need the Debian
# interpreter, not a python3 earlier on PATH (e.g. pyenv's) that sees no ROS packages.
export PATH="/usr/bin:$PATH"

echo "== ctest (gtest + rostest)"
(cd "$BUILD" && ./devel/env.sh ctest --output-on-failure)
ctest_rc=$?

echo "== pytest (Python tests)"
"$BUILD/devel/env.sh" /usr/bin/python3 -m pytest -q -p no:cacheprovider "$ROOT/test/python" \
  --junitxml="$RESULTS/edenet_localization/pytest.xml"
pytest_rc=$?

/usr/bin/python3 "$ROOT/scripts/summarize_test_results.py" "$RESULTS"
summary_rc=$?
if [[ $ctest_rc -ne 0 || $pytest_rc -ne 0 || $summary_rc -ne 0 ]]; then
  echo "tests FAILED (ctest exit $ctest_rc, pytest exit $pytest_rc)" >&2
  /usr/bin/python3 "$ROOT/scripts/summarize_test_results.py" "$RESULTS" --line-only
  exit 1
fi
