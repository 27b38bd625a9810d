# study: what is done with many simulated runs: batch sweeps on worker threads, their statistics
# and plot data, the stages of a run, and the per-phase benchmark. No file access (io writes).
add_library(discoverage_study
  batch.cpp
  plot_statistics.cpp
  profile.cpp
  stages.cpp
  statistics.cpp
)
target_include_directories(discoverage_study PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(discoverage_study PUBLIC discoverage::sim Threads::Threads  # batch workers
                                        PRIVATE $<BUILD_INTERFACE:discoverage_warnings>)
set_target_properties(discoverage_study PROPERTIES EXPORT_NAME study)
add_library(discoverage::study ALIAS discoverage_study)
