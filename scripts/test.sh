#!/usr/bin/env bash
# Sets up (dependencies, configure, build) and runs the whole test suite.
# Usage: scripts/test.sh [release|asan|clang]   (default: release)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
scripts/install-deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset"
