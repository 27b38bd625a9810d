# Against the paper's own simulator on its scenes (issue: "against the paper's simulator"):
# labyrinth-1 and leere-map with a 2 m sensing range, step 0.2 m/iteration (one cell of these
# 0.2 m maps, as the original moves), 1 and 3 robots, 20 seeded uniformly random free starts,
# MinDist, DisCoverage and the discoverage-endgame variant, each with the adaptive sigma (paper
# V-A, our default) and with the original's fixed sigma = 2 m. 15randomblocks1 uses a 3 m range:
# paper_simulator_r3.yaml.
# Results and the original's numbers: docs/paper-simulator.md. Maps as in
# examples/shared_maps_survey.yaml (not shipped).
#   build/release/apps/discoverage batch examples/paper_simulator_r2.yaml --out results/paper-r2
maps:
  - ../../shared/maps/discoverage-original/labyrinth-1.yaml
  - ../../shared/maps/discoverage-original/leere-map.yaml
strategies:
  - mindist
  - {name: discoverage, sigma: [0, 2]}
  - {name: discoverage-endgame, sigma: [0, 2]}
team_sizes: [1, 3]
ranges: [2.0]
speeds: [0.2]
starts: 20
seed: 1
limits: {max_iterations: 100000}
