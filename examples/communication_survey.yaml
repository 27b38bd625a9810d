# Survey of limited communication (docs/communication.md): communication range inf, 10, 5, 3, 2 m
# (line of sight required, relay over the team), message loss 0 and 0.3, no latency, unlimited
# bandwidth; DisCoverage, MinDist and the coordinated baseline; 3 and 6 robots; r = 2 m,
# v = 0.1 m/iteration. Three maps of different kinds and office size: a maze and a room with
# blocks (15 m x 10 m, cells of 0.2 m), and a house (11.4 m x 9 m, cells of 0.05 m). They are not shipped with the project: this file expects
# the maps in ../../shared/maps/ (relative to this file); edit the paths for your copy.
# 3 maps x 2 team sizes x 10 starts x 3 strategies x 5 ranges x 2 losses = 1800 runs.
#   build/release/apps/discoverage batch examples/communication_survey.yaml --out results/communication
# The reduced run in docs/communication.md is the same sweep with starts: 1
# (examples/communication_survey_reduced.yaml).
maps:
  - ../../shared/maps/discoverage-original/labyrinth-1.yaml
  - ../../shared/maps/discoverage-original/15randomblocks1.yaml
  - ../../shared/maps/public/houseexpo_00922f91.yaml
strategies:
  - mindist
  - discoverage
  - coordinated
team_sizes: [3, 6]
ranges: [2.0]
speeds: [0.1]
starts: 10
seed: 1
limits: {max_iterations: 20000}
comm:
  model: limited
  range: [inf, 10, 5, 3, 2]
  loss: [0, 0.3]
  latency: 0
  line_of_sight: true
  relay: true
