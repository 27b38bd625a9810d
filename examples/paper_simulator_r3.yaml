# Against the paper's own simulator on its scenes (issue: "against the paper's simulator"):
# 15randomblocks1 with a 3 m sensing range, step 0.2 m/iteration (one cell of these
# 0.2 m maps, as the original moves), 1 and 3 robots, 20 seeded uniformly random free starts,
# MinDist, DisCoverage and the discoverage-endgame variant, each with the adaptive sigma (paper
# V-A, our default) and with the original's fixed sigma = 2 m. labyrinth-1 and leere-map use
# 2 m: paper_simulator_r2.yaml.
# Results and the original's numbers: docs/paper-simulator.md. Maps as in
# examples/shared_maps_survey.yaml (not shipped).
#   build/release/apps/discoverage batch examples/paper_simulator_r3.yaml --out results/paper-r3
maps:
  - ../../shared/maps/discoverage-original/15randomblocks1.yaml
strategies:
  - mindist
  - {name: discoverage, sigma: [0, 2]}
  - {name: discoverage-endgame, sigma: [0, 2]}
team_sizes: [1, 3]
ranges: [3.0]
speeds: [0.2]
starts: 20
seed: 1
limits: {max_iterations: 100000}
