# The paper's two-robot e-puck experiment (Haumann et al. 2011, V-B, Fig. 5): a 1 m x 1 m
# office-like arena at 0.025 m cells (data/maps/epuck_arena.txt, a reconstruction), two robots of
# 7 cm diameter (obstacles inflated by 3.5 cm), sensing radius 0.2 m, bang-bang unicycle control
# with tracking noise, and geodesic Voronoi coverage once exploration is complete.
map: ../maps/epuck_arena.txt
robots:
  starts: [[0.85, 0.15, 3.14], [0.9, 0.35, 1.57]]
  dynamics: unicycle
  range: 0.2
  speed: 0.0125
  radius: 0.035
  unicycle: {turn_rate: 0.6, heading_tolerance: 0.25, gain: 0.5, heading_noise: 0.05, position_noise: 0.001}
strategy:
  name: discoverage
  theta: 0.5
  sigma: auto
geodesic: octile
seed: 1
limits:
  max_iterations: 5000
  coverage_iterations: 300
