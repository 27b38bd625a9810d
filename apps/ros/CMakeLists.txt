# The ROS 1 node (docs/ros.md). The engine is C++20 and ROS 1 message headers compile only as
# C++17, so the two meet in a small adapter with standard types only (explore_adapter.hpp): its
# implementation is C++20 and links the control layer privately, the node is C++17 and never sees
# an engine header. The adapter and its tests need no ROS; the node is built when pkg-config
# finds roscpp and the message packages (Debian 12: scripts/install-deps.sh).

add_library(discoverage_ros_adapter STATIC explore_adapter.cpp)
target_include_directories(discoverage_ros_adapter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# PRIVATE: the control layer's cxx_std_20 must not reach the C++17 node.
target_link_libraries(discoverage_ros_adapter PRIVATE discoverage::control discoverage_warnings)

# The simulated world of discoverage_sim_node, the same way: C++20 inside, std types outside.
add_library(discoverage_ros_world STATIC sim_world.cpp)
target_include_directories(discoverage_ros_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(discoverage_ros_world PRIVATE discoverage::sim discoverage::maps
                                                    discoverage_warnings)

if(DISCOVERAGE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(ros_adapter_tests test/explore_adapter_test.cpp)
  # C++17 like the node: the test proves the header is C++17-clean.
  set_target_properties(ros_adapter_tests PROPERTIES CXX_STANDARD 17)
  target_link_libraries(ros_adapter_tests PRIVATE discoverage_ros_adapter GTest::gtest
                                                  GTest::gtest_main discoverage_warnings)
  gtest_discover_tests(ros_adapter_tests TEST_PREFIX "ros_adapter." DISCOVERY_TIMEOUT 60)
  add_executable(ros_world_tests test/sim_world_test.cpp)
  set_target_properties(ros_world_tests PROPERTIES CXX_STANDARD 17)
  target_compile_definitions(ros_world_tests PRIVATE
                             DISCOVERAGE_TEST_OFFICE="${PROJECT_SOURCE_DIR}/data/maps/office.txt")
  target_link_libraries(ros_world_tests PRIVATE discoverage_ros_world GTest::gtest GTest::gtest_main
                                                discoverage_warnings)
  gtest_discover_tests(ros_world_tests TEST_PREFIX "ros_world." DISCOVERY_TIMEOUT 60)
endif()

find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(DISCOVERAGE_ROS IMPORTED_TARGET roscpp std_msgs std_srvs geometry_msgs
                    nav_msgs map_msgs visualization_msgs move_base_msgs actionlib tf2_ros)
endif()
if(NOT DISCOVERAGE_ROS_FOUND)
  message(STATUS "discoverage: ROS 1 (roscpp and messages) not found by pkg-config: "
                 "discoverage_explore_node is not built")
  return()
endif()

add_executable(discoverage_explore_node explore_node.cpp)
set_target_properties(discoverage_explore_node PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(discoverage_explore_node PRIVATE discoverage_ros_adapter PkgConfig::DISCOVERAGE_ROS
                                                       discoverage_warnings)

add_executable(discoverage_sim_node sim_node.cpp)
set_target_properties(discoverage_sim_node PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(discoverage_sim_node PRIVATE discoverage_ros_world PkgConfig::DISCOVERAGE_ROS
                                                   discoverage_warnings)

# The reference the integration test compares the node's decisions with: dc::Controller itself,
# fed the same map and poses (C++20, no ROS).
add_executable(discoverage_ros_reference test/decide_reference.cpp)
target_link_libraries(discoverage_ros_reference PRIVATE discoverage::control discoverage_warnings)

if(DISCOVERAGE_BUILD_TESTS)
  find_program(DISCOVERAGE_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(DISCOVERAGE_ROSMASTER rosmaster)
  if(DISCOVERAGE_ROS_PYTHON AND DISCOVERAGE_ROSMASTER)
    # Both output modes against the fake world: direct control, and goals to a stand-in move_base.
    foreach(mode cmd_vel move_base)
      add_test(NAME ros_explore_${mode}
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/run_ros_test.sh ${mode}
                       $<TARGET_FILE:discoverage_explore_node>
                       $<TARGET_FILE:discoverage_ros_reference>)
      # Wall-clock driven: scripts/test.sh runs the ros_e2e tests after the rest, four at a time.
      set_tests_properties(ros_explore_${mode} PROPERTIES TIMEOUT 180 LABELS ros_e2e)
    endforeach()
    # The whole loop: the sim node on the bundled office with 3 robots and the explore node, one
    # for the team or one per robot; goals to the sim node's move_base stand-ins; return_to_init
    # under direct control.
    foreach(layout team per_robot goals return)
      add_test(NAME ros_office_${layout}
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/run_office_test.sh
                       $<TARGET_FILE:discoverage_sim_node> $<TARGET_FILE:discoverage_explore_node>
                       ${PROJECT_SOURCE_DIR}/data/maps/office.txt ${layout})
      set_tests_properties(ros_office_${layout} PROPERTIES TIMEOUT 240 LABELS ros_e2e)
    endforeach()
    # Lock-step: the sim node and the explore node give `discoverage run`'s run of the office
    # scenario with 3 unicycle robots, pose for pose (about 10 s here).
    add_test(NAME ros_lockstep_office
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/run_lockstep_test.sh
                     $<TARGET_FILE:discoverage_sim_node> $<TARGET_FILE:discoverage_explore_node>
                     $<TARGET_FILE:discoverage> ${PROJECT_SOURCE_DIR}/data/scenarios/office.yaml)
    set_tests_properties(ros_lockstep_office PROPERTIES TIMEOUT 240 LABELS ros_e2e)
    # A map with a rotated origin is refused with an error and a latched ~status.
    add_test(NAME ros_rotated_map
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/run_rotated_map_test.sh
                     $<TARGET_FILE:discoverage_explore_node>)
    set_tests_properties(ros_rotated_map PROPERTIES TIMEOUT 60 LABELS ros_e2e)
  else()
    message(STATUS "discoverage: /usr/bin/python3 or rosmaster missing: no ROS integration test")
  endif()
endif()

# A devel space for roslaunch (apps/ros/launch/explore.launch): package.xml under share/, the node
# under lib/<package>/ where catkin_find looks, and a setup.sh that puts both on the ROS paths.
set(devel ${CMAKE_CURRENT_BINARY_DIR}/devel)
file(MAKE_DIRECTORY ${devel}/share/discoverage ${devel}/lib/discoverage)
file(TOUCH ${devel}/.catkin)
configure_file(package.xml ${devel}/share/discoverage/package.xml COPYONLY)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/launch ${devel}/share/discoverage/launch SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${devel}/share/discoverage/data SYMBOLIC)
file(WRITE ${devel}/setup.sh
     "# Source me: roslaunch finds the discoverage package of this build tree.\n"
     "export ROS_PACKAGE_PATH=\"${devel}/share\${ROS_PACKAGE_PATH:+:\$ROS_PACKAGE_PATH}\"\n"
     "export CMAKE_PREFIX_PATH=\"${devel}\${CMAKE_PREFIX_PATH:+:\$CMAKE_PREFIX_PATH}\"\n")
foreach(node discoverage_explore_node discoverage_sim_node)
  add_custom_command(TARGET ${node} POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:${node}>
                             ${devel}/lib/discoverage/${node})
endforeach()
