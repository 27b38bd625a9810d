#!/usr/bin/env bash
# Writes docs/figures/studio.png: the studio window, drawn off screen (no display needed), on the
# bundled office with three robots after 250 iterations, robot 1 selected with its transformed
# frontier points T_p(q). Needs a build with the studio (cmake --preset release && cmake --build
# --preset release). Usage: scripts/studio-screenshot.sh [OUT.png]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/figures/studio.png}"
studio=build/release/apps/studio/discoverage-studio
if [ ! -x "$studio" ]; then
  echo "studio-screenshot: $studio is missing; build the release preset with Qt6 installed" >&2
  exit 1
fi
QT_QPA_PLATFORM=offscreen "$studio" data/scenarios/office.yaml --set robots.count=3 --steps 250 \
  --select-robot 1 --layers frontiers,partition,disks,trajectories,headings,star \
  --size 1600x900 --screenshot "$out"
echo "wrote $out"
