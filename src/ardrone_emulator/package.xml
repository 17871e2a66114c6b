<?xml version="1.0"?>
<package format="3">
  <name>ardrone_emulator</name>
  <version>0.1.0</version>
  <description>
    A fake AR.Drone 2.0 (or 1.0) on the network: ardrone_sim's simulation model behind the drone's
    wire protocol (AT commands, navdata, PaVE + H.264 video over TCP on a 2.0, UVLC over UDP on a
    1.0, control port), spoken through
    ardrone_protocol. A ROS-free library (ardrone_emulator_core) and ardrone_emulator_node, which
    adds ground truth, diagnostics and a link switch. It never uses the driver; the driver's tests
    fly against it.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>

  <build_depend>eigen</build_depend>
  <build_export_depend>eigen</build_export_depend>
  <depend>ardrone_common</depend>
  <depend>ardrone_protocol</depend>
  <depend>ardrone_sim</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>ffmpeg</depend>
  <depend>libopencv-dev</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>
  <depend>yaml-cpp</depend>

  <test_depend>gtest</test_depend>
</package>
