# core: grid, geometry, geodesic fields, partition, frontiers, sensing. Standard library only.
add_library(discoverage_core
  line_of_sight.cpp
  belief_map.cpp
  sensor.cpp
  geodesic.cpp
  direction_field.cpp
  sweep_cells.cpp
  frontier_partition.cpp
)
target_include_directories(discoverage_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(discoverage_core PRIVATE $<BUILD_INTERFACE:discoverage_warnings>)
# The geodesic search's AVX-512 and AVX2 kernels are compiled for those instruction sets, where
# GCC would otherwise fuse a * b + c into one FMA; they must round exactly like the portable build
# (baseline x86-64 has no FMA) so that every kernel gives the same field, bit for bit.
target_compile_options(discoverage_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
target_compile_features(discoverage_core PUBLIC cxx_std_20)
set_target_properties(discoverage_core PROPERTIES EXPORT_NAME core)
add_library(discoverage::core ALIAS discoverage_core)
