# Default batch sweep over the bundled maps: finishes in under a minute on 2 cores (release build).
#   build/release/apps/discoverage batch examples/sweep.yaml --out results/default
# Format: include/discoverage/io/sweep.hpp; commands and outputs: docs/batch.md.
maps:
  - ../data/maps/office.txt          # 20 m x 10 m office (paper Fig. 4 setting)
  - ../data/maps/rooms.txt           # 10 m x 6 m, four rooms around a hall
strategies:
  - mindist                          # the baseline of the paired comparison
  - {name: discoverage, theta: [0.3, 0.5]}
team_sizes: [1, 4]
ranges: [2.0]                        # sensing radius r [m]
speeds: [0.1]                        # v [m/iteration]
starts: 4                            # seeded random start configurations per map and team size
seed: 1
limits: {max_iterations: 20000}
