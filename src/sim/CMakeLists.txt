# sim: world = truth + belief + robots, step loop, dynamics, metrics.
discoverage_layer(sim
  SOURCES
  communication.cpp
  config.cpp
  experiment.cpp
  explorable.cpp
  map_generators.cpp
  memory_estimate.cpp
  motion.cpp
  replay.cpp
  simulation.cpp
  team_knowledge.cpp
  PUBLIC discoverage::control
)
