<?xml version="1.0"?>
<!-- The simulator behind the AR.Drone 2.0 (or, model:=1, 1.0) wire protocol, and the real driver against it:
       ardrone_emulator's ardrone_emulator_node (a fake drone on bind_ip: AT UDP, navdata UDP, PaVE +
       H.264 video TCP on a 2.0 / UVLC video UDP on a 1.0, control TCP; the paper's motion and sensor model on the wall clock, ground
       truth on /ground_truth/odometry) and ardrone_driver's ardrone_driver_node with drone_ip =
       bind_ip, the matching ports and the emulated cameras' calibrations (640x360 on a 2.0; 176x144
       bottom and 320x240 front on a 1.0). The driver
       publishes the /ardrone/* topics after decoding the protocol, as with a real drone.
     Parameters: config/sim.yaml (as ardrone_sim_node), config/emulator.yaml
     (ports, watchdogs, video), config/driver.yaml. Both run on wall time: use_sim_time false.
     A Wi-Fi outage: rosservice call /ardrone_emulator/set_link false (true ends it). -->
<launch>
  <arg name="world_file" default="$(dirname)/../../config/worlds/gym.yaml" doc="world YAML (config/worlds/*.yaml)"/>
  <arg name="start_x" default="0.0" doc="take-off position in map, m"/>
  <arg name="start_y" default="0.0"/>
  <arg name="start_yaw" default="0.0" doc="take-off heading, rad"/>
  <arg name="model" default="2" doc="AR.Drone generation emulated and driven: 1 (UVLC video over UDP, no magnetometer) or 2"/>
  <arg name="camera" default="bottom" doc="camera the driver selects at start: bottom or front"/>
  <arg name="bind_ip" default="127.0.0.1" doc="address of the emulated drone (the driver's drone_ip)"/>
  <arg name="navdata_port" default="5554"/>
  <arg name="at_port" default="5556"/>
  <arg name="video_port" default="5555"/>
  <arg name="control_port" default="5559"/>
  <arg name="driver" default="true" doc="also start ardrone_driver_node against the emulator"/>
  <arg name="config" default="$(dirname)/../../config/sim.yaml" doc="the simulator's parameters"/>
  <arg name="emulator_config" default="$(dirname)/../../config/emulator.yaml"/>
  <arg name="bottom_calibration" default="$(dirname)/../../config/camera_info/ardrone$(arg model)_bottom_emulated.yaml"
       doc="camera_info YAML of the emulated bottom stream (the scaled intrinsics of the simulated camera)"/>
  <arg name="front_calibration" default="$(dirname)/../../config/camera_info/ardrone$(arg model)_front_emulated.yaml"/>
  <arg name="euler_angle_max_rad" default="0.52"
       doc="the driver's control:euler_angle_max: the largest value the drone accepts (docs/PROTOCOL.md §3.2), which config/sim.yaml flies too (config/driver.yaml's 0.21 would make the emulated drone 2.5x slower than ardrone_sim_node)"/>
  <arg name="video_latency_s" default="0.105"
       doc="subtracted from image arrival stamps: the simulated camera's latency (config/sim.yaml noise.video_latency 0.1 s) plus ~5 ms of encoding, transport and decoding"/>
  <arg name="output" default="screen"/>

  <param name="use_sim_time" value="false"/>

  <node pkg="ardrone_emulator" type="ardrone_emulator_node" name="ardrone_emulator" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam command="load" file="$(arg emulator_config)" ns="emulator"/>
    <param name="config_dir" value="$(dirname)/../../config"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="drone_model" type="int" value="$(arg model)"/>
    <param name="initial_pose/x" type="double" value="$(arg start_x)"/>
    <param name="initial_pose/y" type="double" value="$(arg start_y)"/>
    <param name="initial_pose/yaw" type="double" value="$(arg start_yaw)"/>
    <param name="emulator/bind_ip" value="$(arg bind_ip)"/>
    <param name="emulator/navdata_port" value="$(arg navdata_port)"/>
    <param name="emulator/at_port" value="$(arg at_port)"/>
    <param name="emulator/video_port" value="$(arg video_port)"/>
    <param name="emulator/control_port" value="$(arg control_port)"/>
    <param name="emulator/expected_bottom_calibration" value="$(arg bottom_calibration)"/>
    <param name="emulator/expected_front_calibration" value="$(arg front_calibration)"/>
  </node>

  <include if="$(arg driver)" file="$(dirname)/driver.launch">
    <arg name="drone_ip" value="$(arg bind_ip)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="camera" value="$(arg camera)"/>
    <arg name="navdata_port" value="$(arg navdata_port)"/>
    <arg name="at_port" value="$(arg at_port)"/>
    <arg name="video_port" value="$(arg video_port)"/>
    <arg name="control_port" value="$(arg control_port)"/>
    <arg name="euler_angle_max_rad" value="$(arg euler_angle_max_rad)"/>
    <arg name="video_latency_s" value="$(arg video_latency_s)"/>
    <arg name="front_calibration" value="$(arg front_calibration)"/>
    <arg name="bottom_calibration" value="$(arg bottom_calibration)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
