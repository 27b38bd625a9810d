# explore: exploration strategies behind one interface (include/discoverage/explore/strategy.hpp).
discoverage_layer(explore
  SOURCES
  coordinated_strategy.cpp
  coverage_fallback.cpp
  discoverage_endgame_strategy.cpp
  discoverage_strategy.cpp
  frontier_seek.cpp
  frontier_targets.cpp
  heading_objective.cpp
  mindist_strategy.cpp
  registry.cpp
  PUBLIC discoverage::core
)
