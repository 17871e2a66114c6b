<?xml version="1.0"?>
<!-- The AR.Drone driver with its parameters (config/driver.yaml), the sensor mounts
     (config/frames.yaml, published as static tf) and the model's default camera calibrations
     (config/camera_info/). Included by drone.launch; the ports are arguments so that tests and the
     emulator can run it on 127.0.0.1. -->
<launch>
  <arg name="drone_ip" default="192.168.1.1" doc="IPv4 address of the drone"/>
  <arg name="model" default="2" doc="AR.Drone generation: 1 or 2"/>
  <arg name="camera" default="bottom" doc="camera to stream at start: bottom or front"/>
  <arg name="navdata_port" default="5554"/>
  <arg name="at_port" default="5556"/>
  <arg name="video_port" default="5555"/>
  <arg name="control_port" default="5559"/>
  <arg name="navdata_latency_s" default="0.0" doc="subtracted from navdata arrival stamps, s"/>
  <arg name="video_latency_s" default="0.0" doc="subtracted from image arrival stamps, s"/>
  <arg name="front_calibration" default="$(dirname)/../../config/camera_info/ardrone$(arg model)_front.yaml"
       doc="camera_info_manager YAML of the front camera"/>
  <arg name="bottom_calibration" default="$(dirname)/../../config/camera_info/ardrone$(arg model)_bottom.yaml"
       doc="camera_info_manager YAML of the bottom camera"/>
  <arg name="euler_angle_max_rad" default="" doc="control:euler_angle_max, rad (empty: config/driver.yaml's value)"/>
  <arg name="output" default="screen"/>

  <node pkg="ardrone_driver" type="ardrone_driver_node" name="ardrone_driver" output="$(arg output)" required="false">
    <rosparam file="$(dirname)/../../config/driver.yaml" command="load"/>
    <rosparam file="$(dirname)/../../config/frames.yaml" command="load"/>
    <param name="drone_ip" value="$(arg drone_ip)"/>
    <param name="model" value="$(arg model)"/>
    <param name="video_channel" value="$(eval 1 if camera == 'bottom' else 0)"/>
    <param name="video_codec" value="$(eval 32 if str(model) == '1' else 129)"/>
    <param name="navdata_port" value="$(arg navdata_port)"/>
    <param name="at_port" value="$(arg at_port)"/>
    <param name="video_port" value="$(arg video_port)"/>
    <param name="control_port" value="$(arg control_port)"/>
    <param name="navdata_latency_s" value="$(arg navdata_latency_s)"/>
    <param name="video_latency_s" value="$(arg video_latency_s)"/>
    <param name="front_camera_info_url" value="file://$(arg front_calibration)"/>
    <param name="bottom_camera_info_url" value="file://$(arg bottom_calibration)"/>
    <param if="$(eval euler_angle_max_rad != '')" name="euler_angle_max_rad" type="double"
           value="$(arg euler_angle_max_rad)"/>
  </node>
</launch>
