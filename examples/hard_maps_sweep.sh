#!/usr/bin/env bash
# A larger seeded sweep over generated maps with narrow structures (dashed walls, shelving with
# 1-2-cell gaps, pinholes, combs, diagonal slits; include/discoverage/sim/map_generators.hpp) at
# three resolutions: every strategy, both dynamics, radius 0 and 0.05 m, 1 and 3 robots. Every run
# should end `complete`; the script lists those that do not and exits 1 if there are any.
#
#   examples/hard_maps_sweep.sh [OUT_DIR] [SEEDS] [SIZE]
#   # defaults: results/hard_maps, 4 seeds per kind and resolution, 100 x 100 cells
#   DISCOVERAGE=path/to/discoverage examples/hard_maps_sweep.sh   # another build
#
# 5 kinds x 3 resolutions x SEEDS maps; each sweep (one per dynamics and radius) runs every
# strategy of `discoverage strategies` (4) x 2 team sizes x 2 starts on every map. With the
# defaults: 60 maps, 3840 runs. Resume an interrupted sweep by running the script again
# (batch --resume).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
out="${1:-results/hard_maps}"
seeds="${2:-4}"
size="${3:-100}"
bin="${DISCOVERAGE:-$here/../build/release/apps/discoverage}"
mkdir -p "$out/maps"
# Every registered strategy: the unindented lines of `discoverage strategies` start with its name.
strategies=$("$bin" strategies | awk '/^[^ ]/ {printf "%s%s", sep, $1; sep = ", "}')

maps=""
for kind in dashed_walls shelving pinholes comb diagonal_slits; do
  for res in 0.025 0.05 0.1; do
    for seed in $(seq 1 "$seeds"); do
      name="${kind}-${res}-s${seed}"
      "$bin" generate "$kind" --seed "$seed" --width "$size" --height "$size" --resolution "$res" \
        --out "$out/maps/$name.yaml" --quiet
      maps="$maps  - maps/$name.yaml"$'\n'
    done
  done
done

status=0
for dynamics in integrator unicycle; do
  for radius in 0.0 0.05; do
    sweep="$out/sweep-$dynamics-r$radius.yaml"
    cat > "$sweep" <<YAML
# Written by examples/hard_maps_sweep.sh.
maps:
${maps}strategies: [${strategies}]
team_sizes: [1, 3]
ranges: [1.0]
speeds: [0.1]
starts: 2
seed: 1
robots: {radius: $radius, dynamics: $dynamics}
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
