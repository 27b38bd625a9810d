# study: what is done with many simulated runs: batch sweeps on worker threads, their statistics
# and plot data, the stages of a run, and the per-phase benchmark. No file access (io writes).
discoverage_layer(study
  SOURCES
  batch.cpp
  plot_statistics.cpp
  profile.cpp
  stages.cpp
  statistics.cpp
  PUBLIC discoverage::sim Threads::Threads  # batch workers
)
