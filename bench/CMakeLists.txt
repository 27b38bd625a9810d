find_package(benchmark REQUIRED)
add_executable(discoverage_bench
  bench_main.cpp
  sensing_bench.cpp
  geodesic_bench.cpp
  strategy_bench.cpp
  iteration_bench.cpp
  map_picture_bench.cpp
  comm_bench.cpp
  explorable_bench.cpp
)
target_link_libraries(discoverage_bench PRIVATE discoverage::core benchmark::benchmark discoverage_warnings)
target_link_libraries(discoverage_bench PRIVATE discoverage::explore)  # strategy_bench.cpp
target_link_libraries(discoverage_bench PRIVATE discoverage::sim discoverage::io)  # iteration_bench.cpp, comm_bench.cpp, explorable_bench.cpp
target_link_libraries(discoverage_bench PRIVATE discoverage::render)  # map_picture_bench.cpp
target_compile_definitions(discoverage_bench PRIVATE DISCOVERAGE_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
