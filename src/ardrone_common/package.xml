<?xml version="1.0"?>
<package format="3">
  <name>ardrone_common</name>
  <version>0.1.0</version>
  <description>
    The base every package of the AR.Drone localization suite builds on: one parameter schema (each key declared
    once with type, default, unit, range and meaning; read from a YAML file or from rosparam), validation helpers,
    angle utilities, the benchmark report (--out DIR, one JSON layout, a printed table), gtest helpers (sample
    AR.Drone 2 calibrations) and CMake extras (C++17, warning flags, the check that a *_core library is ROS-free).
    A ROS-free core (ardrone_common_core: yaml-cpp and Eigen) and a small ROS layer (ardrone_common_ros).
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>roscpp</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>xmlrpcpp</depend>
  <depend>yaml-cpp</depend>

  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
</package>
