<?xml version="1.0"?>
<package format="3">
  <name>ardrone_sim</name>
  <version>0.1.0</version>
  <description>
    The simulation model of Dijkshoorn and Visser (2011), section 3.1: a stabilised AR.Drone motion
    model (eq. 18, angle of attack P_theta, linear drag), its sensor model (200 Hz navdata, sonar
    cone with incidence rejection, accelerometer eq. 1, onboard velocity estimate with the noise of
    section 4.1.1, magnetometer, pressure) and a floor renderer for the bottom and front cameras
    built on visual_map's camera geometry, as the ROS-free library ardrone_sim_core; world files
    with a deterministic floor generator; and ardrone_sim_node, which publishes the driver's topics
    and drives /clock.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>eigen</build_depend>
  <build_export_depend>eigen</build_export_depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>visual_map</depend>

  <test_depend>gtest</test_depend>
</package>
