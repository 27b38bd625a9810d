#!/usr/bin/env bash
# Sets up (dependencies, configure, build) and runs the main job: `discoverage run` on the
# bundled default scenario (or with the arguments given, e.g. scripts/run.sh --strategy mindist).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" >/dev/null
exec build/release/apps/discoverage run "$@"
