<?xml version="1.0"?>
<package format="3">
  <name>ardrone_tools</name>
  <version>0.1.0</version>
  <description>
    Experiment tools of the AR.Drone localization suite: the motion-model validation runner (the
    paper's Table 1, Figure 9 and hover statistics on ardrone_sim_core, with plots), the run
    supervisor that records an experiment's bag and ends the launch once the autopilot is done,
    the bag player of launch/bag.launch with its run metrics, and the ardrone_autonomy bag bridge
    (offline converter and live node) that reads that driver's bags without it installed.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <depend>ardrone_autopilot</depend>
  <depend>ardrone_common</depend>
  <depend>ardrone_ekf</depend>
  <depend>ardrone_msgs</depend>
  <depend>ardrone_sim</depend>
  <depend>cv_bridge</depend>
  <depend>eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>libopencv-dev</depend>
  <depend>localizer</depend>
  <depend>nav_msgs</depend>
  <depend>rosbag</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visual_map</depend>
  <depend>yaml-cpp</depend>

  <exec_depend>catkin</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>genpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>roslib</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosservice</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>

  <test_depend>ardrone_driver</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
</package>
