cmake_minimum_required(VERSION 3.25)
project(discoverage VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Tests, benchmarks and examples: built by default only when discoverage is the top-level project.
option(DISCOVERAGE_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(DISCOVERAGE_BUILD_BENCH "Build the Google Benchmark suite" ${PROJECT_IS_TOP_LEVEL})
option(DISCOVERAGE_BUILD_EXAMPLES "Build examples/embed (run by the test suite)" ${PROJECT_IS_TOP_LEVEL})
option(DISCOVERAGE_BUILD_PYTHON "Build the Python module (python/; skipped when pybind11 or NumPy is missing)"
       ${PROJECT_IS_TOP_LEVEL})
option(DISCOVERAGE_BUILD_STUDIO "Build discoverage-studio (Qt6 Widgets; skipped when Qt6 is not found)" ${PROJECT_IS_TOP_LEVEL})
# The ROS 1 node (apps/ros, docs/ros.md): built only when pkg-config also finds roscpp.
option(DISCOVERAGE_BUILD_ROS "Build the ROS 1 exploration node when ROS is installed" ${PROJECT_IS_TOP_LEVEL})
option(DISCOVERAGE_TEST_SLURM "Test examples/slurm_array.sh on a private single-node Slurm cluster (skipped without slurm-wlm, munge or root)"
       ${PROJECT_IS_TOP_LEVEL})
option(DISCOVERAGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DISCOVERAGE_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (Clang; see scripts/fuzz.sh)" OFF)
option(DISCOVERAGE_WERROR "Treat warnings as errors" OFF)

# Asserts are contract checks: keep them on in RelWithDebInfo (CMake adds -DNDEBUG there by default).
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

add_library(discoverage_warnings INTERFACE)
target_compile_options(discoverage_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                      -Wno-sign-conversion)
if(DISCOVERAGE_WERROR)
  target_compile_options(discoverage_warnings INTERFACE -Werror)
endif()
if(DISCOVERAGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DISCOVERAGE_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DISCOVERAGE_BUILD_FUZZ needs Clang (libFuzzer): configure with the fuzz preset")
  endif()
  # Coverage feedback from the libraries too, not only from the fuzz targets.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
include(cmake/layer.cmake)
find_package(Threads REQUIRED)

add_subdirectory(src/core)
add_subdirectory(src/explore)
add_subdirectory(src/control)
add_subdirectory(src/sim)
add_subdirectory(src/study)
add_subdirectory(src/io)
add_subdirectory(src/render)
add_subdirectory(apps)
include(cmake/install.cmake)

if(DISCOVERAGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DISCOVERAGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DISCOVERAGE_BUILD_EXAMPLES)
  add_subdirectory(examples/embed)
endif()
if(DISCOVERAGE_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# After tests/: the module registers its pytest suite with ctest.
if(DISCOVERAGE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# After the tests: its tests are registered with them.
if(DISCOVERAGE_BUILD_ROS)
  add_subdirectory(apps/ros)
endif()
