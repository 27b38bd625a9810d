#!/usr/bin/env bash
# Installs every build, test and benchmark dependency from Debian 12 packages.
# Idempotent and quiet when everything is already installed.
set -euo pipefail

PACKAGES=(
  build-essential clang cmake ninja-build pkg-config
  # libFuzzer and the sanitizer runtimes of Clang (scripts/fuzz.sh): only a recommendation of clang
  libclang-rt-14-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libpng-dev nlohmann-json3-dev libcli11-dev
  libcairo2-dev libgif-dev fonts-dejavu-core
  libavcodec-dev libavformat-dev libswscale-dev  # MP4 animations (run --animate=run.mp4)
  qt6-base-dev qt6-svg-dev xvfb
  diffutils coreutils grep sed mawk
  pybind11-dev python3-dev python3-numpy python3-pytest python3-venv
  python3-matplotlib  # python/examples/explore_office.py, run by the Python tests
  # The ROS 1 node (apps/ros) and its integration test (rosmaster, rospy and the Python messages
  # of the fake world, /usr/bin/python3).
  ros-core-dev libnav-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev libmap-msgs-dev
  libmove-base-msgs-dev libactionlib-dev libtf2-ros-dev libtf2-geometry-msgs-dev libstd-srvs-dev
  python3-rospy python3-rosmaster python3-rostest python3-roslaunch python3-geometry-msgs
  python3-std-msgs python3-nav-msgs python3-map-msgs python3-tf2-msgs python3-actionlib
  python3-move-base-msgs python3-visualization-msgs python3-std-srvs
  # tests/apps/slurm_test.sh: a private single-node cluster runs examples/slurm_array.sh
  slurm-wlm munge
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
