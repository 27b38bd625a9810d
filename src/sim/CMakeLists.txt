# sim: world = truth + belief + robots, step loop, dynamics, metrics.
discoverage_layer(sim
  SOURCES
  config.cpp
  experiment.cpp
  map_generators.cpp
  memory_estimate.cpp
  motion.cpp
  replay.cpp
  simulation.cpp
  PUBLIC discoverage::control
)
