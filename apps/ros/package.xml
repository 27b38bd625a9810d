<?xml version="1.0"?>
<!-- Lets roslaunch find discoverage_explore_node in the build tree (CMake writes a devel space
     with this file under build/.../apps/ros/devel; docs/ros.md). Not a catkin build. -->
<package format="2">
  <name>discoverage</name>
  <version>0.1.0</version>
  <description>DisCoverage multi-robot frontier exploration: the ROS 1 node</description>
  <maintainer email="discoverage@example.org">discoverage</maintainer>
  <license>TODO (the repository states no licence)</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>map_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>actionlib</depend>
  <depend>tf2_ros</depend>
</package>
