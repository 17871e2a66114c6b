<?xml version="1.0"?>
<package format="3">
  <name>ardrone_driver</name>
  <version>0.1.0</version>
  <description>
    Parrot AR.Drone 1.0/2.0 driver on ardrone_protocol's wire formats: a ROS-free session library
    (config ACK handshake, bootstrap, keep-alive and link-loss rules, H.264 decoding with
    libavcodec) and a ROS node with ardrone_autonomy's control interface.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>

  <build_depend>eigen</build_depend>
  <build_export_depend>eigen</build_export_depend>
  <depend>yaml-cpp</depend>

  <depend>ardrone_common</depend>
  <depend>ardrone_msgs</depend>
  <depend>ardrone_protocol</depend>
  <depend>camera_info_manager</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>ffmpeg</depend>
  <depend>geometry_msgs</depend>
  <depend>image_transport</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>

  <test_depend>ardrone_emulator</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
</package>
