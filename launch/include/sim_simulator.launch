<?xml version="1.0"?>
<!-- The simulator (ardrone_sim's ardrone_sim_node): the paper's motion and sensor model over a
     world, publishing the driver's topics, /ground_truth/odometry and /clock (use_sim_time must be
     set by the including launch). Parameters: config/sim.yaml. -->
<launch>
  <arg name="world_file" doc="world YAML (config/worlds/*.yaml)"/>
  <arg name="speed" default="1.0" doc="simulated seconds per wall-clock second"/>
  <arg name="model" default="" doc="AR.Drone generation, 1 or 2 ('' = config's drone_model)"/>
  <arg name="lockstep" default="false" doc="sim time waits for the pipeline after each bottom frame (config/sim.yaml lockstep)"/>
  <arg name="start_x" default="0.0" doc="take-off position in map, m"/>
  <arg name="start_y" default="0.0"/>
  <arg name="start_yaw" default="0.0" doc="take-off heading, rad"/>
  <arg name="config" default="$(dirname)/../../config/sim.yaml"/>
  <arg name="output" default="screen"/>

  <node pkg="ardrone_sim" type="ardrone_sim_node" name="ardrone_sim" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="config_dir" value="$(dirname)/../../config"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="speed" type="double" value="$(arg speed)"/>
    <param if="$(eval arg('model') != '')" name="drone_model" type="int" value="$(arg model)"/>
    <param name="lockstep/enabled" type="bool" value="$(arg lockstep)"/>
    <param name="initial_pose/x" type="double" value="$(arg start_x)"/>
    <param name="initial_pose/y" type="double" value="$(arg start_y)"/>
    <param name="initial_pose/yaw" type="double" value="$(arg start_yaw)"/>
  </node>
</launch>
