# sim: world = truth + belief + robots, step loop, dynamics, metrics.
add_library(discoverage_sim
  config.cpp
  experiment.cpp
  motion.cpp
  replay.cpp
  simulation.cpp
)
target_include_directories(discoverage_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(discoverage_sim PUBLIC discoverage::control
                                      PRIVATE $<BUILD_INTERFACE:discoverage_warnings>)
set_target_properties(discoverage_sim PROPERTIES EXPORT_NAME sim)
add_library(discoverage::sim ALIAS discoverage_sim)
