find_package(GTest REQUIRED)
include(GoogleTest)

# dc_add_test(NAME SOURCES... LIBS ...): one GoogleTest executable, registered test by test.
function(dc_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main discoverage_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "DISCOVERAGE_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data")
endfunction()

dc_add_test(core_tests
  SOURCES
    core/grid_test.cpp
    core/enum_names_test.cpp
    core/closest_name_test.cpp
    core/line_of_sight_test.cpp
    core/belief_map_test.cpp
    core/cell_bits_test.cpp
    core/cell_positions_test.cpp
    core/sensor_test.cpp
    core/geodesic_test.cpp
    core/geodesic_stop_test.cpp
    core/direction_field_test.cpp
    core/sweep_cells_test.cpp
    core/frontier_clusters_test.cpp
  LIBS discoverage::core)
# sweep_cells_test checks an internal header of the core library.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/core)

find_package(PNG REQUIRED)  # the PNG tests encode their inputs with libpng
# The map tests link the maps target alone: loading a map needs no simulator.
dc_add_test(maps_tests
  SOURCES
    io/atomic_file_test.cpp
    io/map_loader_test.cpp
    io/pgm_test.cpp
    io/png_test.cpp
    io/robustness_test.cpp
    io/ros_map_test.cpp
    io/text_map_test.cpp
    io/csv_table_test.cpp
    io/table_series_test.cpp
  LIBS discoverage::maps PNG::PNG)

dc_add_test(io_tests
  SOURCES
    io/scenario_test.cpp
    io/run_output_test.cpp
    io/run_reader_test.cpp
    io/sweep_test.cpp
    io/batch_output_test.cpp
    io/comparison_table_test.cpp
    io/registered_strategy_test.cpp
    io/memory_budget_test.cpp
  LIBS discoverage::io)

dc_add_test(explore_tests
  SOURCES
    explore/heading_objective_test.cpp
    explore/strategy_test.cpp
    explore/coordinated_strategy_test.cpp
    explore/registry_test.cpp
    explore/frontier_targets_test.cpp
    explore/frontier_seek_test.cpp
    explore/discoverage_endgame_strategy_test.cpp
  LIBS discoverage::explore)

dc_add_test(control_tests
  SOURCES
    control/controller_test.cpp
    control/look_ahead_test.cpp
    control/team_planner_test.cpp
    control/route_test.cpp
  LIBS discoverage::control discoverage::sim)

dc_add_test(sim_tests
  SOURCES
    sim/simulation_test.cpp
    sim/explorable_test.cpp
    sim/communication_test.cpp
    sim/coordinated_simulation_test.cpp
    sim/replay_test.cpp
    sim/make_simulation_test.cpp
    sim/memory_estimate_test.cpp
  LIBS discoverage::sim)

# Whole explorations on a few hundred generated maps: its own executable, so that it can be run
# (and built) alone, also under the sanitizers.
dc_add_test(hard_maps_tests
  SOURCES
    sim/hard_maps_test.cpp
  LIBS discoverage::sim)

dc_add_test(study_tests
  SOURCES
    study/batch_test.cpp
    study/statistics_test.cpp
    study/plot_statistics_test.cpp
    study/stages_test.cpp
    study/profile_test.cpp
  LIBS discoverage::study)

dc_add_test(golden_tests SOURCES sim/golden_test.cpp LIBS discoverage::io discoverage::sim)  # pinned seeded runs

dc_add_test(allocation_tests SOURCES sim/allocation_test.cpp LIBS discoverage::sim)  # counting operator new

find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)  # the render tests decode PNGs with Cairo
find_package(GIF REQUIRED)  # and GIFs with giflib
dc_add_test(render_tests
  SOURCES
    render/animation_encoder_test.cpp
    render/colours_test.cpp
    render/map_picture_test.cpp
    render/plot_test.cpp
    render/report_figures_test.cpp
    render/figures_test.cpp
    render/demo_pictures_test.cpp
    render/chart_test.cpp
    render/comm_picture_test.cpp
  LIBS discoverage::render PkgConfig::TEST_CAIRO GIF::GIF)

if(DISCOVERAGE_HAVE_MP4)
  # One ctest entry with its own timeout: encoding and decoding are the slowest render tests.
  pkg_check_modules(TEST_FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)
  add_executable(mp4_tests render/mp4_encoder_test.cpp)
  target_link_libraries(mp4_tests PRIVATE discoverage::render PkgConfig::TEST_FFMPEG GTest::gtest
                                          GTest::gtest_main discoverage_warnings)
  add_test(NAME mp4_encoder COMMAND mp4_tests)
  set_tests_properties(mp4_encoder PROPERTIES TIMEOUT 120)
endif()

add_test(NAME cli_end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/cli_test.sh $<TARGET_FILE:discoverage>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(cli_end_to_end PROPERTIES ENVIRONMENT "DISCOVERAGE_HAVE_MP4=${DISCOVERAGE_HAVE_MP4}")
add_test(NAME cli_batch_end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/batch_cli_test.sh $<TARGET_FILE:discoverage>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli_demo_end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/demo_cli_test.sh $<TARGET_FILE:discoverage>)
add_test(NAME cli_plot_end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/plot_cli_test.sh $<TARGET_FILE:discoverage>)
add_test(NAME paired_scripts
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/paired_scripts_test.sh ${PROJECT_SOURCE_DIR}/scripts)
set_tests_properties(paired_scripts PROPERTIES TIMEOUT 120)
add_test(NAME dynamics_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/dynamics_sweep_test.sh $<TARGET_FILE:discoverage>
                 ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(dynamics_sweep PROPERTIES TIMEOUT 120)
if(DISCOVERAGE_TEST_SLURM)
  # A private munged + slurmctld + slurmd runs examples/slurm_array.sh (exit 77: no Slurm here).
  add_test(NAME slurm_array
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/slurm_test.sh $<TARGET_FILE:discoverage>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_array PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL ON)
endif()

# The installed package as another project sees it: installs this build into a temporary prefix,
# so it needs the whole build (ctest runs after one). Not with the sanitizers, whose static
# libraries would need the sanitizer runtime downstream, nor with absolute install folders, which
# `cmake --install --prefix` would not move into the temporary prefix.
set(dc_relative_install_dirs ON)
foreach(dir BINDIR LIBDIR INCLUDEDIR DATADIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
    set(dc_relative_install_dirs OFF)
  endif()
endforeach()
if(NOT DISCOVERAGE_SANITIZE AND dc_relative_install_dirs)
  add_test(NAME downstream_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/downstream/check.sh ${PROJECT_BINARY_DIR}
                   "$<CONFIG>" ${CMAKE_INSTALL_LIBDIR} ${CMAKE_CXX_COMPILER} "${CMAKE_GENERATOR}"
                   ${PROJECT_SOURCE_DIR}/data/maps/office.txt)
  set_tests_properties(downstream_package PROPERTIES TIMEOUT 300)
endif()

# The studio's QtTest suite, when the studio is built (apps/CMakeLists.txt).
if(TARGET discoverage_studio_lib)
  add_subdirectory(studio)
endif()
