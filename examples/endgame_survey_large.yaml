# The end-game survey's four building-scale maps (docs/endgame.md), 5 paired starts each:
# MinDist, DisCoverage and discoverage-endgame, 1 and 4 robots, r = 2 m, v = 0.1 m/iteration.
# 4 maps x 2 team sizes x 5 starts x 3 strategies = 120 runs; resumable:
#   build/release/apps/discoverage batch examples/endgame_survey_large.yaml --out results/endgame-large --jobs 2 --resume
maps:
  - ../../shared/maps/public/mresim_hotel.yaml
  - ../../shared/maps/public/mresim_maze.yaml
  - ../../shared/maps/public/stage_hospital.yaml
  - ../../shared/maps/public/willow_garage.yaml
strategies:
  - mindist
  - discoverage
  - discoverage-endgame
team_sizes: [1, 4]
ranges: [2.0]
speeds: [0.1]
starts: 5
seed: 1
limits: {max_iterations: 100000}
