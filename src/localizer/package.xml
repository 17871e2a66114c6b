<?xml version="1.0"?>
<package format="3">
  <name>localizer</name>
  <version>0.1.0</version>
  <description>
    Frame-to-map localization of the AR.Drone (Dijkshoorn and Visser 2011, section 3.4): the
    brute-force descriptor matching of eq. 11-12 against a window of the feature map sized from
    the EKF's covariance, the translation-only RANSAC of eq. 13-17, the Kabsch yaw correction, a
    refined mode (ratio test, rigid least-squares refit, covariance from the inliers) and
    relocalization over the whole map, as a ROS-free core; a node and a nodelet around it.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>ardrone_common</depend>
  <depend>ardrone_msgs</depend>
  <depend>cv_bridge</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>image_transport</depend>
  <depend>libopencv-dev</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>visual_map</depend>
  <depend>visualization_msgs</depend>
  <test_depend>ardrone_autopilot</test_depend>
  <test_depend>ardrone_ekf</test_depend>
  <test_depend>ardrone_sim</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
