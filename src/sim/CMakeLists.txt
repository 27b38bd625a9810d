# sim: world = truth + belief + robots, step loop, dynamics, metrics.
discoverage_layer(sim
  SOURCES
  communication.cpp
  config.cpp
  experiment.cpp
  motion.cpp
  replay.cpp
  simulation.cpp
  team_knowledge.cpp
  PUBLIC discoverage::control
)
