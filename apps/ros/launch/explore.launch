<!-- DisCoverage exploration for a team (docs/ros.md). Run from a build tree:
       source build/release/apps/ros/devel/setup.sh      (ROS_PACKAGE_PATH, CMAKE_PREFIX_PATH)
       roslaunch discoverage explore.launch robots:=robot_0,robot_1,robot_2 output:=cmd_vel
     Expects a latched /map (+ /map_updates) and tf map -> <robot>/base_link for every robot. -->
<launch>
  <arg name="robots" default="robot_0,robot_1,robot_2"/>
  <arg name="output" default="cmd_vel"/>            <!-- cmd_vel or move_base -->
  <arg name="strategy" default="discoverage"/>
  <arg name="sensor_range" default="2.0"/>          <!-- [m] -->
  <arg name="planner_frequency" default="5.0"/>     <!-- [Hz] -->
  <arg name="controlled_robots" default=""/>        <!-- one-per-robot mode: this robot only -->
  <arg name="rviz" default="false"/>
  <arg name="max_linear_speed" default="0.2"/>      <!-- [m/s] -->
  <arg name="max_angular_speed" default="1.0"/>     <!-- [rad/s] -->
  <arg name="lock_step" default="false"/>           <!-- decide once per sim_step (sim node) -->
  <node pkg="discoverage" type="discoverage_explore_node" name="discoverage_explore" output="screen">
    <param name="robots" value="$(arg robots)"/>
    <param name="controlled_robots" value="$(arg controlled_robots)"/>
    <param name="output" value="$(arg output)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="sensor_range" value="$(arg sensor_range)"/>
    <param name="planner_frequency" value="$(arg planner_frequency)"/>
    <param name="robot_base_frame" value="base_link"/>
    <param name="global_frame" value="map"/>
    <param name="costmap_topic" value="map"/>
    <param name="costmap_updates_topic" value="map_updates"/>
    <param name="transform_tolerance" value="0.3"/>   <!-- [s] -->
    <param name="max_linear_speed" value="$(arg max_linear_speed)"/>
    <param name="max_angular_speed" value="$(arg max_angular_speed)"/>
    <param name="robot_radius" value="0.0"/>          <!-- [m] -->
    <param name="free_threshold" value="19"/>         <!-- [%] -->
    <param name="occupied_threshold" value="65"/>     <!-- [%] -->
    <param name="progress_timeout" value="30.0"/>     <!-- [s] -->
    <param name="blacklist_radius" value="0.5"/>      <!-- [m] -->
    <param name="min_frontier_size" value="0.0"/>     <!-- [m] -->
    <param name="visualize" value="true"/>
    <param name="when_complete" value="stop"/>        <!-- stop, cover or return -->
    <param name="lock_step" value="$(arg lock_step)"/>
    <rosparam param="strategy_parameters">{}</rosparam>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find discoverage)/launch/discoverage.rviz"/>
</launch>
