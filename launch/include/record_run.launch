<?xml version="1.0"?>
<!-- The run recorder: ardrone_tools' run_supervisor records the suite's topics to $(arg bag) with
     rosbag record, lets the autopilot take off once the recorder listens (/autopilot/start), and
     when /autopilot/done arrives stops the recorder with SIGINT (the bag is closed: no
     .bag.active is left) and exits; with required:=true that exit ends the launch. Ctrl-C closes
     the bag the same way.
     Size: the raw bottom image (320x240 rgb8 = 230 kB at the camera's rate, 15 fps: ~3.5 MB/s,
     ~260 MB per 75 s round before lz4) dominates; images:=false leaves it out. -->
<launch>
  <arg name="bag" doc="bag file to write (its directory is created)"/>
  <arg name="summary" default="" doc="JSON run summary to write ('' = none)"/>
  <arg name="images" default="true" doc="also record /ardrone/bottom/image_raw"/>
  <arg name="compression" default="lz4" doc="none, lz4 or bz2"/>
  <arg name="ready_topics" default="[/ground_truth/odometry, /ardrone/imu, /ardrone/velocity, /ardrone/sonar]"
       doc="the flight starts once the recorder is connected to these ([] = at once); RESULTS/run_summary.json's recording says whether each was recorded from before the take-off"/>
  <arg name="ready_nodes" default="[]" doc="and once these nodes (the EKF) are connected to the ready topics they subscribe to"/>
  <arg name="watch_node" default="/autopilot" doc="end the run if this node dies ('' = no watch)"/>
  <arg name="timeout_s" default="0.0" doc="wall-clock limit of the run, s (0 = none)"/>
  <arg name="required" default="true" doc="the launch ends when the supervisor exits"/>

  <node pkg="ardrone_tools" type="run_supervisor" name="run_supervisor" output="screen" required="$(arg required)">
    <param name="bag" value="$(arg bag)"/>
    <param name="summary" value="$(arg summary)"/>
    <param name="compression" value="$(arg compression)"/>
    <param name="watch_node" value="$(arg watch_node)"/>
    <param name="timeout_s" type="double" value="$(arg timeout_s)"/>
    <!-- Truth, every sensor topic needed to replay the run, the static mounts, the commands,
         and every estimate that exists (the EKF, the localizer); topics that never appear are
         simply absent from the bag. -->
    <rosparam param="topics">
      [/ground_truth/odometry,
       /ardrone/navdata, /ardrone/imu, /ardrone/velocity, /ardrone/sonar, /ardrone/mag,
       /ardrone/bottom/camera_info, /tf_static,
       /cmd_vel, /ardrone/takeoff, /ardrone/land, /autopilot/status, /autopilot/done,
       /ardrone_ekf/odometry, /localizer/pose, /localizer/result]
    </rosparam>
    <rosparam param="extra_topics" if="$(arg images)">[/ardrone/bottom/image_raw]</rosparam>
    <rosparam param="ready_topics" subst_value="true">$(arg ready_topics)</rosparam>
    <rosparam param="ready_nodes" subst_value="true">$(arg ready_nodes)</rosparam>
  </node>
</launch>
