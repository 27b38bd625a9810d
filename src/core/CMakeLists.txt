# core: grid, geometry, geodesic fields, partition, frontiers, sensing. Standard library only.
discoverage_layer(core
  SOURCES
  line_of_sight.cpp
  belief_map.cpp
  sensor.cpp
  geodesic.cpp
  geodesic_kernel_portable.cpp
  direction_field.cpp
  sweep_cells.cpp
  frontier_partition.cpp
  frontier_clusters.cpp
  closest_name.cpp
)
# The geodesic search's AVX-512 and AVX2 kernels are compiled for those instruction sets, where
# the compiler would otherwise fuse a * b + c into one FMA (Clang's -mavx512f enables FMA); they
# must round exactly like the portable build (baseline x86-64 has no FMA) so that every kernel
# gives the same field, bit for bit.
target_compile_options(discoverage_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

# The vector search kernels, one file per instruction set with its flags; geodesic.cpp, compiled
# without them, picks one at run time (resolveSearchKernel). src/core/octile_kernel.hpp explains
# why nothing else may be compiled with these flags.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_SIZEOF_VOID_P EQUAL 8
   AND CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang|AppleClang)$")
  target_sources(discoverage_core PRIVATE geodesic_kernel_avx512.cpp geodesic_kernel_avx2.cpp)
  set_source_files_properties(geodesic_kernel_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512vl;-mavx512bw;-mavx512dq")
  set_source_files_properties(geodesic_kernel_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mpopcnt")
  target_compile_definitions(discoverage_core PRIVATE DC_GEODESIC_VECTOR_KERNELS=1)
  # After every link of the library: the kernels' objects define no symbol the linker could share
  # with code for other CPUs (no weak symbol, no global one outside their own namespace).
  if(CMAKE_NM)
    add_custom_command(TARGET discoverage_core POST_BUILD
      COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
              "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:discoverage_core>,|>"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_kernel_symbols.cmake
      VERBATIM)
  endif()
endif()
