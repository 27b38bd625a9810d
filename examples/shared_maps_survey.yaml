# Survey over real and reference maps: 20 seeded starts per map and team size, 1 and 4 robots,
# DisCoverage (paper defaults) against the MinDist baseline, r = 2 m, v = 0.1 m/iteration.
# The maps are not shipped with the project: this file expects the ROS map_server maps of the
# original simulator's scenes and of public datasets in ../../shared/maps/ (relative to this
# file); edit the paths for your copy. 20 maps x 2 team sizes x 20 starts x 2 strategies = 1600 runs.
#   build/release/apps/discoverage batch examples/shared_maps_survey.yaml --out results/shared-maps
# Results of one such survey: docs/survey-shared-maps.md.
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
  - ../../shared/maps/public/mresim_hotel.yaml
  - ../../shared/maps/public/mresim_maze.yaml
  - ../../shared/maps/public/mresim_mine.yaml
  - ../../shared/maps/public/stage_autolab.yaml
  - ../../shared/maps/public/stage_cave.yaml
  - ../../shared/maps/public/stage_hospital.yaml
  - ../../shared/maps/public/stage_simple_rooms.yaml
  - ../../shared/maps/public/turtlebot3_world.yaml
  - ../../shared/maps/public/willow_garage.yaml
strategies:
  - mindist
  - discoverage
team_sizes: [1, 4]
ranges: [2.0]
speeds: [0.1]
starts: 20
seed: 1
limits: {max_iterations: 100000}
