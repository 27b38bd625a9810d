# The end-game survey (docs/endgame.md): MinDist, DisCoverage (paper) and the discoverage-endgame
# variant on the 16 shared maps that are not building-scale, 1 and 4 robots, 20 paired starts,
# r = 2 m, v = 0.1 m/iteration. The maps are not shipped (see examples/shared_maps_survey.yaml).
# 16 maps x 2 team sizes x 20 starts x 3 strategies = 1920 runs; resumable:
#   build/release/apps/discoverage batch examples/endgame_survey.yaml --out results/endgame-survey --jobs 2 --resume
# The four building-scale maps: examples/endgame_survey_large.yaml.
maps:
  - ../../shared/maps/discoverage-original/15randomblocks1.yaml
  - ../../shared/maps/discoverage-original/15randomblocks2.yaml
  - ../../shared/maps/discoverage-original/15randomblocks3.yaml
  - ../../shared/maps/discoverage-original/GT.yaml
  - ../../shared/maps/discoverage-original/labyrinth-1.yaml
  - ../../shared/maps/discoverage-original/labyrinth-2.yaml
  - ../../shared/maps/discoverage-original/leere-map.yaml
  - ../../shared/maps/discoverage-original/tischsesselsitzsack.yaml
  - ../../shared/maps/public/houseexpo_00922f91.yaml
  - ../../shared/maps/public/houseexpo_15ded3a1.yaml
  - ../../shared/maps/public/houseexpo_1eb932a2.yaml
  - ../../shared/maps/public/mresim_mine.yaml
  - ../../shared/maps/public/stage_autolab.yaml
  - ../../shared/maps/public/stage_cave.yaml
  - ../../shared/maps/public/stage_simple_rooms.yaml
  - ../../shared/maps/public/turtlebot3_world.yaml
strategies:
  - mindist
  - discoverage
  - discoverage-endgame
team_sizes: [1, 4]
ranges: [2.0]
speeds: [0.1]
starts: 20
seed: 1
limits: {max_iterations: 100000}
