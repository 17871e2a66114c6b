<?xml version="1.0"?>
<!-- Record a run of the suite (real drone or simulator) to a bag, next to a running stack:
       roslaunch launch/record.launch bag:=$PWD/results/flight/run.bag
     Ends and closes the bag on Ctrl-C, or by itself when an autopilot publishes /autopilot/done.
     It records what launch/bag.launch plays back: every sensor topic the EKF, visual_map and the
     localizer read (navdata, imu, velocity, sonar, mag, bottom image + camera_info), the mounts
     (/tf_static), the commands, and the truth when there is one; the estimates are recorded too,
     for comparison (bag.launch recomputes them). Topics and sizes: see include/record_run.launch. -->
<launch>
  <arg name="bag" default="$(env PWD)/results/record/run.bag" doc="bag file to write"/>
  <arg name="images" default="true" doc="also record the raw bottom image"/>
  <arg name="compression" default="lz4" doc="none, lz4 or bz2"/>

  <include file="$(dirname)/include/record_run.launch">
    <arg name="bag" value="$(arg bag)"/>
    <arg name="summary" value="$(arg bag).json"/>
    <arg name="images" value="$(arg images)"/>
    <arg name="compression" value="$(arg compression)"/>
    <arg name="ready_topics" value="[]"/>
    <arg name="watch_node" value=""/>
  </include>
</launch>
