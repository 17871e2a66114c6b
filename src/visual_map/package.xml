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
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>octomap</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
</package>
