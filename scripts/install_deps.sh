#!/usr/bin/env bash
# Installs every system package edenet_localization needs, from Debian's archive.
# Idempotent: when everything is present it only checks (about a second) and exits 0.
# Works as root or through sudo; fails loudly, naming the package, when one cannot be
# installed. Usage: scripts/install_deps.sh [--check]   (--check: report only)
set -euo pipefail

# One package a line: ROS 1 from Debian (ros_comm 1.15, ROS_DISTRO=Debian), the
# libraries the core links, and the Python tools (use /usr/bin/python3).
PACKAGES=(
  # build tools
  build-essential cmake catkin
  # ROS 1 C++ and message packages
  libroscpp-dev libroslib-dev libnodeletlib-dev libnodeletlib-tools pluginlib-dev
  libtf2-ros-dev libtf2-geometry-msgs-dev libtf2-msgs-dev librosbag-dev
  ros-message-generation ros-message-runtime
  ros-std-msgs ros-geometry-msgs ros-sensor-msgs ros-nav-msgs ros-diagnostic-msgs
  libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libnav-msgs-dev
  libdiagnostic-msgs-dev libdiagnostic-updater-dev libstd-srvs-dev ros-std-srvs libtopic-tools-dev
  # ROS 1 tools: launch, test, bags, introspection
  python3-roslaunch python3-rostest librostest-dev rosbash python3-rosbag
  python3-rospy python3-rostopic python3-rosnode python3-rosmsg python3-rosparam
  python3-std-msgs python3-geometry-msgs python3-nav-msgs python3-sensor-msgs python3-diagnostic-msgs
  python3-tf2-msgs python3-rospkg python3-std-srvs
  # core libraries; SHA-256 (OpenSSL), the config files (yaml-cpp), the weights header (JSON)
  libeigen3-dev libflann-dev libgeographiclib-dev libhdf5-dev libboost-program-options-dev
  libssl-dev libyaml-cpp-dev nlohmann-json3-dev
  # tests and benchmarks; clang and its runtimes for make fuzz (libFuzzer)
  libgtest-dev libbenchmark-dev python3-pytest clang libclang-rt-14-dev
  # Python: training, analysis, plots
  python3-numpy python3-matplotlib python3-h5py python3-torch python3-yaml
)

if [[ "${1:-}" != "" && "${1:-}" != "--check" ]]; then
  echo "usage: $0 [--check]" >&2
  exit 2
fi

# Packages not installed (one dpkg-query for all: fast when everything is present).
not_installed() {
  local installed
  installed=$(dpkg-query -W -f='${Package} ${db:Status-Status}\n' "$@" 2>/dev/null |
              awk '$2 == "installed" {print $1}' || true)
  for pkg in "$@"; do
    grep -qxF "$pkg" <<<"$installed" || echo "$pkg"
  done
}

mapfile -t missing < <(not_installed "${PACKAGES[@]}")

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "install_deps: missing: ${missing[*]}"
if [[ "${1:-}" == "--check" ]]; then
  exit 1
fi

if [[ $(id -u) -eq 0 ]]; then
  SUDO=()
elif command -v sudo >/dev/null; then
  SUDO=(sudo)
else
  echo "install_deps: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get -o DPkg::Lock::Timeout=600 update -qq || echo "install_deps: apt-get update failed; trying the cached lists" >&2
if ! "${SUDO[@]}" apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"; then
  echo "install_deps: apt-get install failed" >&2
fi

mapfile -t still < <(not_installed "${missing[@]}")
if [[ ${#still[@]} -gt 0 ]]; then
  echo "install_deps: FAILED to install: ${still[*]}" >&2
  exit 1
fi
echo "install_deps: installed ${missing[*]}"
