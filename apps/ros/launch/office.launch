<!-- The whole loop on one machine: discoverage_sim_node explores the bundled office (20 m x 10 m,
     data/maps/office.txt) with 3 robots (or 1: robots:=robot_0 starts:="1,5,0"), driven by
     discoverage_explore_node over cmd_vel. docs/ros.md.
       source build/release/apps/ros/devel/setup.sh && roslaunch discoverage office.launch
       roslaunch discoverage office.launch robots:=robot_0 starts:="1,5,0"      # one robot -->
<launch>
  <arg name="robots" default="robot_0,robot_1,robot_2"/>
  <arg name="starts" default="1,5,0; 1.5,5.5,0; 1.5,4.5,0"/>  <!-- x,y,yaw [m, m, rad] -->
  <arg name="map_file" default="$(find discoverage)/data/maps/office.txt"/>
  <arg name="sensor_range" default="2.0"/>                   <!-- [m], paper Fig. 4 -->
  <arg name="rviz" default="false"/>
  <node pkg="discoverage" type="discoverage_sim_node" name="discoverage_sim" output="screen">
    <param name="map_file" value="$(arg map_file)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" value="$(arg starts)"/>
    <param name="sensor_range" value="$(arg sensor_range)"/>
    <param name="rate" value="20.0"/>                 <!-- [Hz] world steps -->
  </node>
  <include file="$(find discoverage)/launch/explore.launch">
    <arg name="robots" value="$(arg robots)"/>
    <arg name="sensor_range" value="$(arg sensor_range)"/>
    <arg name="planner_frequency" value="10.0"/>
    <arg name="max_linear_speed" value="1.0"/>       <!-- 0.1 m per decision, as the paper's v -->
    <arg name="max_angular_speed" value="5.0"/>      <!-- 0.5 rad per decision -->
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
</launch>
