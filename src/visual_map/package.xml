<?xml version="1.0"?>
<package format="3">
  <name>visual_map</name>
  <version>0.1.0</version>
  <description>
    The maps of the AR.Drone localization suite (Dijkshoorn and Visser 2011, section 3.3): camera and
    floor-plane geometry (eq. 4-9), feature extraction, the tiled texture map, the feature map, the
    sonar OctoMap elevation layer and the map directory files, as the ROS-free library
    visual_map_core; and the feature_extractor and visual_map nodes and nodelets.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD</license>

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
  <depend>nodelet</depend>
  <depend>octomap</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
