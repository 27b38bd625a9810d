# The end-game check on a small subset of the shared maps: MinDist, DisCoverage (paper) and the
# discoverage-endgame variant, 1 and 4 robots, 10 paired starts (docs/survey-shared-maps.md,
# section "End-game variant"). Maps as in examples/shared_maps_survey.yaml (not shipped).
#   build/release/apps/discoverage batch examples/endgame_subset.yaml --out results/endgame --jobs 1
maps:
  - ../../shared/maps/discoverage-original/15randomblocks1.yaml
  - ../../shared/maps/discoverage-original/leere-map.yaml
  - ../../shared/maps/discoverage-original/labyrinth-1.yaml
strategies:
  - mindist
  - discoverage
  - discoverage-endgame
team_sizes: [1, 4]
ranges: [2.0]
speeds: [0.1]
starts: 10
seed: 1
limits: {max_iterations: 100000}
