#!/usr/bin/env bash
# Sets up (dependencies, configure, build) and runs the whole test suite.
# Usage: scripts/test.sh [release|asan|clang]   (default: release)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
scripts/install-deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
# The ROS end-to-end tests (label ros_e2e) are driven by the wall clock and need little CPU: they
# run after the rest, four at a time, so that the CPU-heavy tests do not compete with them.
ctest --preset "$preset" -LE ros_e2e
if ! ctest --preset "$preset" -N -L ros_e2e | grep -q "Total Tests: 0"; then
  ctest --preset "$preset" -L ros_e2e -j 4
fi
