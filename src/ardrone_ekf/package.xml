<?xml version="1.0"?>
<package format="3">
  <name>ardrone_ekf</name>
  <version>0.1.0</version>
  <description>
    The AR.Drone pose EKF of Dijkshoorn and Visser (2011), section 3.2: state x = [p v a q] (eq. 2)
    plus the onboard-yaw offset and the surface height under the drone, prediction by eq. 3,
    body-velocity, attitude, sonar, accelerometer and absolute-fix updates with Mahalanobis gates,
    late fixes applied at their stamp by replaying a bounded history, and REP-105 frames
    (map -> odom -> base_link). A ROS-free core (ardrone_ekf_core) and a thin node on standard messages.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>ardrone_common</depend>
  <depend>ardrone_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_ros</depend>

  <test_depend>ardrone_autopilot</test_depend>
  <test_depend>ardrone_sim</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>rospy</test_depend>
</package>
