<?xml version="1.0"?>
<!-- The autopilot (ardrone_autopilot's autopilot_node): plays a maneuver script or flies the
     waypoints of a flight file on the chosen pose source. Publishes /cmd_vel, /ardrone/takeoff,
     /ardrone/land, /autopilot/status, /autopilot/done (latched Bool: true = flown as planned),
     /autopilot/path and /autopilot/target. Parameters: config/autopilot.yaml. -->
<launch>
  <arg name="flight_file" doc="flight YAML (config/flights/*.yaml format)"/>
  <arg name="rounds" default="1" doc="times a waypoint flight is flown"/>
  <arg name="pose_source" default="ground_truth" doc="ground_truth (simulator) or ekf"/>
  <arg name="wait_for_start" default="false" doc="take off only after a message on /autopilot/start"/>
  <arg name="config" default="$(dirname)/../../config/autopilot.yaml"/>
  <arg name="output" default="screen"/>

  <node pkg="ardrone_autopilot" type="autopilot_node" name="autopilot" output="$(arg output)">
    <rosparam command="load" file="$(arg config)"/>
    <param name="flight_file" value="$(arg flight_file)"/>
    <param name="rounds" type="int" value="$(arg rounds)"/>
    <param name="pose_source" value="$(arg pose_source)"/>
    <param name="wait_for_start" type="bool" value="$(arg wait_for_start)"/>
  </node>
</launch>
