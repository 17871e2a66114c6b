<?xml version="1.0"?>
<!-- A real AR.Drone: roslaunch launch/drone.launch drone_ip:=192.168.1.1 model:=2 camera:=bottom
     This is the base the rest of the stack (EKF, maps, localizer) is added to. -->
<launch>
  <arg name="drone_ip" default="192.168.1.1" doc="IPv4 address of the drone (its access point: 192.168.1.1)"/>
  <arg name="model" default="2" doc="AR.Drone generation: 1 or 2 (1.0 video is not decoded)"/>
  <arg name="camera" default="bottom" doc="camera to stream: bottom (mapping) or front"/>

  <include file="$(dirname)/include/driver.launch">
    <arg name="drone_ip" value="$(arg drone_ip)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="camera" value="$(arg camera)"/>
  </include>
</launch>
