# sim: world = truth + belief + robots, step loop, dynamics, metrics.
add_library(discoverage_sim
  batch.cpp
  config.cpp
  experiment.cpp
  stages.cpp
  statistics.cpp
  plot_statistics.cpp
  motion.cpp
  profile.cpp
  replay.cpp
  simulation.cpp
)
target_include_directories(discoverage_sim PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(discoverage_sim PUBLIC discoverage::explore PRIVATE discoverage_warnings)
target_link_libraries(discoverage_sim PUBLIC Threads::Threads)  # batch worker threads
add_library(discoverage::sim ALIAS discoverage_sim)
