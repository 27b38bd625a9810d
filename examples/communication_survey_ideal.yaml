# The ideal-communication reference of examples/communication_survey_reduced.yaml: the same maps,
# strategies, team sizes and starts with one shared belief map (docs/communication.md).
#   build/release/apps/discoverage batch examples/communication_survey_ideal.yaml --jobs 1 --out results/communication-ideal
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
starts: 1
seed: 1
limits: {max_iterations: 20000}
