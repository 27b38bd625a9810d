#!/usr/bin/env bash
# Every strategy under both dynamics and several robot radii on the maps given: one batch sweep
# per dynamics and radius, every registered strategy (`discoverage strategies`) x team sizes x
# starts on every map. Every run should end `complete`; the script lists those that do not and
# exits 1 if there are any. examples/hard_maps_sweep.sh runs it on generated maps.
#
#   examples/dynamics_sweep.sh OUT_DIR MAP.yaml [MAP.yaml ...]
#   # e.g. the shared real maps (robot radius 0 and 0.1 m, 1 and 4 robots, r = 2 m):
#   RADII="0.0 0.1" TEAM_SIZES="1, 4" RANGE=2.0 examples/dynamics_sweep.sh results/dynamics \
#       ../shared/maps/public/*.yaml ../shared/maps/discoverage-original/*.yaml
#
# Settings (environment, defaults in brackets): DISCOVERAGE, the binary
# [build/release/apps/discoverage]; RADII, robot radii [m] ["0.0 0.05"]; TEAM_SIZES ["1, 3"];
# RANGE, sensing radius r [m] [1.0]; SPEED, v [m/iteration] [0.1]; STARTS, seeded starts per map
# and team size [2]; SEED [1]; MAX_ITERATIONS, the iteration cap [100000].
# The sweep of a dynamics and radius goes to OUT_DIR/DYNAMICS-rRADIUS; run the script again with
# the same arguments to resume an interrupted sweep (batch --resume).
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 OUT_DIR MAP.yaml [MAP.yaml ...]" >&2
  exit 2
fi
here="$(cd "$(dirname "$0")" && pwd)"
out="$1"
shift
bin="${DISCOVERAGE:-$here/../build/release/apps/discoverage}"
mkdir -p "$out"
maps=""
for map in "$@"; do
  if [ ! -f "$map" ]; then
    echo "$0: map file not found: $map" >&2
    exit 2
  fi
  # A single-quoted YAML scalar holds any path (': ', ' #', a leading '-'); a quote is doubled.
  path="$(realpath "$map")"
  maps="$maps  - '${path//\'/\'\'}'"$'\n'
done
# Every registered strategy: the unindented lines of `discoverage strategies` start with its name.
strategies=$("$bin" strategies | awk '/^[^ ]/ {printf "%s%s", sep, $1; sep = ", "}')

status=0
for dynamics in integrator unicycle; do
  for radius in ${RADII:-0.0 0.05}; do
    sweep="$out/sweep-$dynamics-r$radius.yaml"
    cat > "$sweep" <<YAML
# Written by examples/dynamics_sweep.sh.
maps:
${maps}strategies: [${strategies}]
team_sizes: [${TEAM_SIZES:-1, 3}]
ranges: [${RANGE:-1.0}]
speeds: [${SPEED:-0.1}]
starts: ${STARTS:-2}
seed: ${SEED:-1}
robots: {radius: $radius, dynamics: $dynamics}
limits: {max_iterations: ${MAX_ITERATIONS:-100000}}
YAML
    dir="$out/$dynamics-r$radius"
    if [ -d "$dir" ]; then resume=--resume; else resume=; fi
    "$bin" batch "$sweep" --out "$dir" $resume --quiet
    # runs.csv: the status is the 14th column; variant labels here hold no commas.
    failed=$(awk -F, 'NR > 1 && $14 != "complete"' "$dir/runs.csv")
    if [ -n "$failed" ]; then
      echo "$dynamics, radius $radius: runs that did not complete:"
      echo "$failed"
      status=1
    else
      echo "$dynamics, radius $radius: all $(($(wc -l < "$dir/runs.csv") - 1)) runs complete"
    fi
  done
done
exit $status
