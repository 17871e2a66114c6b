<?xml version="1.0"?>
<package format="3">
  <name>localizer</name>
  <version>0.1.0</version>
  <description>
    Frame-to-map localization of the AR.Drone (Dijkshoorn and Visser 2011, section 3.4): the
    brute-force descriptor matching of eq. 11-12 against a window of the feature map sized from
    the EKF's covariance, the translation-only RANSAC of eq. 13-17, the Kabsch yaw correction, a
    refined mode (ratio test, rigid least-squares refit, covariance from the inliers) and
    relocalization over the whole map, as a ROS-free core.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>visual_map</depend>
  <test_depend>rosunit</test_depend>
</package>
