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
# defaults: 60 maps, 3840 runs (examples/dynamics_sweep.sh runs them). Resume an interrupted
# sweep by running the script again with the same arguments (batch --resume).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
out="${1:-results/hard_maps}"
seeds="${2:-4}"
size="${3:-100}"
bin="${DISCOVERAGE:-$here/../build/release/apps/discoverage}"
mkdir -p "$out/maps"
maps=()
for kind in dashed_walls shelving pinholes comb diagonal_slits; do
  for res in 0.025 0.05 0.1; do
    for seed in $(seq 1 "$seeds"); do
      name="${kind}-${res}-s${seed}"
      "$bin" generate "$kind" --seed "$seed" --width "$size" --height "$size" --resolution "$res" \
        --out "$out/maps/$name.yaml" --quiet
      maps+=("$out/maps/$name.yaml")
    done
  done
done

# The runs: examples/dynamics_sweep.sh, one sweep per dynamics and radius in OUT_DIR.
RADII="0.0 0.05" TEAM_SIZES="1, 3" RANGE=1.0 STARTS=2 SEED=1 MAX_ITERATIONS=20000 DISCOVERAGE="$bin" \
  exec "$here/dynamics_sweep.sh" "$out" "${maps[@]}"
