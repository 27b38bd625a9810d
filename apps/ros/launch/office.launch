<!-- The whole loop on one machine: discoverage_sim_node explores the bundled office (20 m x 10 m,
     data/maps/office.txt) with 3 robots (or 1: robots:=robot_0 starts:="1,5,0"), driven by
     discoverage_explore_node over cmd_vel. docs/ros.md.
       source build/release/apps/ros/devel/setup.sh && roslaunch discoverage office.launch
       roslaunch discoverage office.launch robots:=robot_0 starts:="1,5,0"      # one robot
       roslaunch discoverage office.launch output:=move_base     # goals to the sim's move_base
       roslaunch discoverage office.launch lock_step:=true rate:=8 planner_frequency:=8 \
           max_linear_speed:=0.8 max_angular_speed:=4.0   # lock-step, v = 0.1 m per iteration -->
<launch>
  <arg name="robots" default="robot_0,robot_1,robot_2"/>
  <arg name="starts" default="1,5,0; 1.5,5.5,0; 1.5,4.5,0"/>  <!-- x,y,yaw [m, m, rad] -->
  <arg name="map_file" default="$(find discoverage)/data/maps/office.txt"/>
  <arg name="sensor_range" default="2.0"/>                   <!-- [m], paper Fig. 4 -->
  <arg name="rviz" default="false"/>
  <arg name="output" default="cmd_vel"/>             <!-- cmd_vel or move_base -->
  <arg name="lock_step" default="false"/>            <!-- cmd_vel only; then rate = planner_frequency -->
  <arg name="rate" default="20.0"/>                  <!-- [Hz] world steps -->
  <arg name="planner_frequency" default="10.0"/>     <!-- [Hz] -->
  <arg name="max_linear_speed" default="1.0"/>       <!-- [m/s]: 0.1 m per decision, as the paper's v -->
  <arg name="max_angular_speed" default="5.0"/>      <!-- [rad/s]: 0.5 rad per decision -->
  <node pkg="discoverage" type="discoverage_sim_node" name="discoverage_sim" output="screen">
    <param name="map_file" value="$(arg map_file)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" value="$(arg starts)"/>
    <param name="sensor_range" value="$(arg sensor_range)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="lock_step" value="$(arg lock_step)"/>
    <param name="goal_speed" value="$(arg max_linear_speed)"/>   <!-- [m/s] move_base stand-in -->
  </node>
  <include file="$(find discoverage)/launch/explore.launch">
    <arg name="robots" value="$(arg robots)"/>
    <arg name="sensor_range" value="$(arg sensor_range)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="lock_step" value="$(arg lock_step)"/>
    <arg name="planner_frequency" value="$(arg planner_frequency)"/>
    <arg name="max_linear_speed" value="$(arg max_linear_speed)"/>
    <arg name="max_angular_speed" value="$(arg max_angular_speed)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
</launch>
