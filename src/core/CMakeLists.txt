# core: grid, geometry, geodesic fields, partition, frontiers, sensing. Standard library only.
add_library(discoverage_core
  line_of_sight.cpp
  belief_map.cpp
  sensor.cpp
  geodesic.cpp
  direction_field.cpp
  frontier_partition.cpp
)
target_include_directories(discoverage_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(discoverage_core PRIVATE discoverage_warnings)
target_compile_features(discoverage_core PUBLIC cxx_std_20)
add_library(discoverage::core ALIAS discoverage_core)
