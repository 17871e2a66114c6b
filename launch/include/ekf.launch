<?xml version="1.0"?>
<!-- The EKF (ardrone_ekf_node): fuses /ardrone/imu, /ardrone/velocity, /ardrone/sonar and, with
     localization:=true, /localizer/pose; publishes /ardrone_ekf/odometry, /ardrone_ekf/surface_height and
     tf map -> odom -> base_link. Parameters: config/ekf.yaml (every key documented there). -->
<launch>
  <!-- Initial pose of base_link in map (m, m, m, rad); the simulator passes the true take-off pose. -->
  <arg name="initial_x" default="0.0"/>
  <arg name="initial_y" default="0.0"/>
  <arg name="initial_z" default="0.0"/>
  <arg name="initial_yaw" default="0.0"/>
  <!-- false: do not subscribe to /localizer/pose (dead reckoning only, the paper's dashed lines). -->
  <arg name="localization" default="true"/>
  <!-- Parameter file. -->
  <arg name="config" default="$(dirname)/../../config/ekf.yaml"/>
  <arg name="output" default="screen"/>

  <node pkg="ardrone_ekf" type="ardrone_ekf_node" name="ardrone_ekf" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam param="initial_pose" subst_value="true">[$(arg initial_x), $(arg initial_y), $(arg initial_z), $(arg initial_yaw)]</rosparam>
    <param name="localization" value="$(arg localization)"/>
  </node>
</launch>
