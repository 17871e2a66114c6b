<?xml version="1.0"?>
<package format="3">
  <name>localizer</name>
  <version>0.1.0</version>
  <description>
    Frame-to-map localization of the AR.Drone (Dijkshoorn and Visser 2011, section 3.4): the
    translation-only RANSAC of eq. 13-17 and the Kabsch yaw correction, as a ROS-free core.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>ardrone_common</depend>
  <depend>eigen</depend>
  <test_depend>rosunit</test_depend>
</package>
