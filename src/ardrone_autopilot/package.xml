<?xml version="1.0"?>
<package format="3">
  <name>ardrone_autopilot</name>
  <version>0.1.0</version>
  <description>
    Maneuver-script player (Dijkshoorn and Visser 2011, section 4.1) and waypoint follower that flies
    the paper's 8-shape on the simulator or a real AR.Drone through cmd_vel (ardrone_autonomy semantics).
    ROS-free core (flight files, player, follower, velocity controller) plus a thin ROS node.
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
  <depend>std_msgs</depend>
  <depend>yaml-cpp</depend>

  <test_depend>ardrone_sim</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
</package>
