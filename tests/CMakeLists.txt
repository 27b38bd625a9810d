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
    core/line_of_sight_test.cpp
    core/geodesic_test.cpp
    core/direction_field_test.cpp
  LIBS discoverage::core)
