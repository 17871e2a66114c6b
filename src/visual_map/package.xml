<?xml version="1.0"?>
<package format="3">
  <name>visual_map</name>
  <version>0.1.0</version>
  <description>
    Camera and floor-plane geometry of the AR.Drone localization suite (Dijkshoorn and Visser 2011,
    eq. 4-9): pinhole camera with plumb_bob distortion, ray-floor intersection, texture canvas,
    feature grid and the frame-to-canvas homography, as the ROS-free library visual_map_core.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>ardrone_common</depend>
  <build_depend>eigen</build_depend>
  <build_export_depend>eigen</build_export_depend>
  <test_depend>gtest</test_depend>
  <test_depend>yaml-cpp</test_depend>
</package>
