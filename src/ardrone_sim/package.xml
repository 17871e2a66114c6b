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
    with a deterministic floor generator; ardrone_sim_node, which publishes the driver's topics
    and drives /clock. The same model behind the AR.Drone 2.0 wire protocol is ardrone_emulator.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>

  <build_depend>eigen</build_depend>
  <build_export_depend>eigen</build_export_depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>visual_map</depend>

  <depend>ardrone_msgs</depend>
  <depend>ardrone_protocol</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>image_transport</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_ros</depend>
  <depend>xmlrpcpp</depend>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
</package>
