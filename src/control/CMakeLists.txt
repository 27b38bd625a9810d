# control: one decision round of a team (shared by the simulator and the robot-in-the-loop
# controller), the drive commands, and the controller itself. Standard library only.
add_library(discoverage_control
  controller.cpp
  team_planner.cpp
)
target_include_directories(discoverage_control PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(discoverage_control PUBLIC discoverage::explore PRIVATE $<BUILD_INTERFACE:discoverage_warnings>)
target_compile_features(discoverage_control PUBLIC cxx_std_20)
set_target_properties(discoverage_control PROPERTIES EXPORT_NAME control)
add_library(discoverage::control ALIAS discoverage_control)
