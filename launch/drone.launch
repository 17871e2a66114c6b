<?xml version="1.0"?>
<!-- A real AR.Drone: roslaunch launch/drone.launch drone_ip:=192.168.1.1 model:=2 camera:=bottom
     The driver (AT commands, navdata, video), the EKF, which starts at the origin of map: the
     take-off point, heading along map's x axis, and the maps (visual_map; save_dir:=DIR keeps them).
     The localizer joins as it arrives.
     Fly it with cmd_vel (ardrone_autonomy semantics), /ardrone/takeoff, /ardrone/land. -->
<launch>
  <arg name="drone_ip" default="192.168.1.1" doc="IPv4 address of the drone (its access point: 192.168.1.1)"/>
  <arg name="model" default="2" doc="AR.Drone generation: 1 or 2 (1.0 video is not decoded)"/>
  <arg name="camera" default="bottom" doc="camera to stream: bottom (mapping) or front"/>
  <arg name="ekf" default="true" doc="run the EKF (launch/include/ekf.launch)"/>
  <arg name="localization" default="true" doc="false: the EKF ignores /localizer/pose (dead reckoning only)"/>
  <arg name="rviz" default="false" doc="open rviz"/>
  <arg name="mapping" default="true" doc="run the maps (launch/include/visual_map.launch)"/>
  <arg name="map_dir" default="" doc="map directory loaded at start ('' = start empty)"/>
  <arg name="save_dir" default="" doc="maps written here at shutdown ('' = not saved)"/>

  <include file="$(dirname)/include/driver.launch">
    <arg name="drone_ip" value="$(arg drone_ip)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="camera" value="$(arg camera)"/>
  </include>

  <!-- base_link stands half the hull height (0.0575 m) above the floor before take-off. -->
  <include if="$(arg ekf)" file="$(dirname)/include/ekf.launch">
    <arg name="initial_z" value="0.0575"/>
    <arg name="localization" value="$(arg localization)"/>
  </include>

  <!-- Maps: feature extractor and mapper, on the EKF's tf. -->
  <include if="$(arg mapping)" file="$(dirname)/include/visual_map.launch">
    <arg name="map_dir" value="$(arg map_dir)"/>
    <arg name="save_dir" value="$(arg save_dir)"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../config/rviz/ardrone.rviz"/>
</launch>
