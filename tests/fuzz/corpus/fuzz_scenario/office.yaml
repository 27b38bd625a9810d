# The paper's single-robot office setting (Haumann et al. 2011, Fig. 4): a 20 m x 10 m office at
# 0.1 m cells (data/maps/office.txt, a reconstruction), sensing radius r = 2 m,
# speed v = 0.1 m/iteration, DisCoverage with theta = 0.5 rad and adaptive sigma.
map: ../maps/office.txt
robots:
  starts: [[1.0, 5.0, 0.0]]
  dynamics: integrator
  range: 2.0
  speed: 0.1
  radius: 0.0
strategy:
  name: discoverage
  theta: 0.5
  sigma: auto
geodesic: octile
seed: 1
limits:
  max_iterations: 20000
