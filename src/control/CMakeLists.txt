# control: one decision round of a team (shared by the simulator and the robot-in-the-loop
# controller), the drive commands, and the controller itself. Standard library only.
discoverage_layer(control
  SOURCES
  controller.cpp
  look_ahead.cpp
  route.cpp
  team_planner.cpp
  PUBLIC discoverage::explore
)
