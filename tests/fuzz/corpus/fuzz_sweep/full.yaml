maps: [m.txt, {file: b/lab.yaml, name: lab}]
strategies:
  - mindist
  - {name: discoverage, theta: [0.3, 0.5], sigma: auto}
team_sizes: [1, 4]
ranges: [2.0]
speeds: [0.1]
starts: 3
robots: {radius: 0.1, dynamics: unicycle, unicycle: {turn_rate: 0.4}}
geodesic: any-angle
limits: {max_iterations: 100}
