<?xml version="1.0"?>
<!-- A recorded flight through the stack, ending by itself when the bag is done:
       roslaunch launch/bag.launch bag:=$PWD/results/sim/run.bag results:=$PWD/results/bag
     Plays the bag with rosbag play (clock from the bag, use_sim_time) through the EKF, visual_map
     and the localizer. The bag is this suite's (sim.launch's
     or record.launch's run.bag) or one recorded with ardrone_autonomy: format:=auto tells them
     apart by their message types; an ardrone_autonomy bag is converted into this suite's topics,
     frames and SI units (config/autonomy_bridge.yaml) into RESULTS/.input_suite.bag first and that
     is played (bridge:=live: its topics are remapped under /ardrone_autonomy/input and
     ardrone_tools' autonomy_bridge node converts them as they are played). Recorded estimates (/ardrone_ekf/*, /localizer/*) are
     not played: the stack recomputes them.
     ardrone_tools' bag_player checks the bag first and refuses a missing, unreadable, truncated or
     out-of-order bag, or one with neither driver's topics, with one message (RESULTS/bag_summary.json
     says why). Otherwise it records RESULTS/run.bag (truth, every estimate), starts the EKF at the
     true pose when the bag has ground truth, plays the bag, saves the map (mapping:=true) into
     RESULTS/map only after a complete playback, writes RESULTS/metrics.json (the EKF's and the
     localizer's error against ground truth, when the bag has it) and exits; its exit (required)
     ends this launch. -->
<launch>
  <arg name="bag" default="" doc="bag file to play, required (absolute path, or relative to the directory roslaunch runs in)"/>
  <arg name="format" default="auto" doc="auto, suite or ardrone_autonomy"/>
  <arg name="rate" default="1.0" doc="playback rate (rosbag play -r)"/>
  <arg name="start" default="0.0" doc="seconds into the bag to start at"/>
  <arg name="results" default="results/bag" doc="output directory (relative to the directory roslaunch runs in): run.bag, metrics.json, bag_summary.json, map/"/>
  <arg name="map" default="" doc="map directory to load at start (visual_map and the localizer); '' = start with no map"/>
  <arg name="mapping" default="true" doc="build the maps from the bag's images and save them to RESULTS/map"/>
  <arg name="localization" default="true" doc="localize against the map and feed the fixes to the EKF; false = dead reckoning"/>
  <arg name="rviz" default="false" doc="open rviz"/>
  <arg name="rviz_config" default="$(dirname)/../config/rviz/ardrone.rviz"/>
  <arg name="ekf" default="true" doc="run the EKF"/>
  <!-- The EKF's start pose when the bag has no ground truth (with truth: the first true pose). -->
  <arg name="initial_x" default="0.0"/>
  <arg name="initial_y" default="0.0"/>
  <arg name="initial_z" default="0.0575" doc="base_link height above the floor when landed, m"/>
  <arg name="initial_yaw" default="0.0"/>
  <arg name="pose_from_truth" default="true" doc="start the EKF at the bag's first true pose, when it has one"/>
  <arg name="allow_out_of_order" default="false" doc="play a bag whose stamps go backwards (the EKF drops or resets)"/>
  <arg name="bridge" default="convert"
       doc="ardrone_autonomy bags: convert (into RESULTS/.input_suite.bag first, then played: nothing dropped on a loaded machine) or live (autonomy_bridge node under rosbag play)"/>
  <arg name="bridge_config" default="$(dirname)/../config/autonomy_bridge.yaml" doc="ardrone_autonomy bridge parameters"/>
  <arg name="bottom_calibration" default=""
       doc="camera_info YAML replacing an ardrone_autonomy bag's bottom camera_info ('' = the bag's; needed when it is all zeros)"/>
  <arg name="compression" default="lz4" doc="compression of RESULTS/run.bag: none, lz4 or bz2"/>
  <arg name="ready_timeout_s" default="30.0" doc="wall seconds to wait for the stack to subscribe before playing"/>

  <param name="use_sim_time" value="true"/>

  <include if="$(arg ekf)" file="$(dirname)/include/ekf.launch">
    <arg name="initial_x" value="$(arg initial_x)"/>
    <arg name="initial_y" value="$(arg initial_y)"/>
    <arg name="initial_z" value="$(arg initial_z)"/>
    <arg name="initial_yaw" value="$(arg initial_yaw)"/>
    <arg name="localization" value="$(arg localization)"/>
  </include>

  <!-- Mapping and localization: visual_map runs whenever the localizer needs its feature cells;
       save_on_exit is false because the player saves through /visual_map/save after a complete
       playback only (a save at exit would also write a refused or failed run's map). -->
  <include if="$(eval mapping or localization)" file="$(dirname)/include/visual_map.launch">
    <arg name="map_dir" value="$(arg map)"/>
    <arg name="mapping" value="$(arg mapping)"/>
    <arg name="save_on_exit" value="false"/>
  </include>
  <include if="$(arg localization)" file="$(dirname)/include/localizer.launch"/>

  <!-- bridge:=live: converts an ardrone_autonomy bag's topics, remapped under /ardrone_autonomy/input,
       as they are played (idle for this suite's bags). -->
  <node if="$(eval bridge == 'live')" pkg="ardrone_tools" type="autonomy_bridge" name="autonomy_bridge"
        output="screen">
    <rosparam command="load" file="$(arg bridge_config)"/>
    <param if="$(eval bottom_calibration != '')" name="bridge/bottom_calibration" value="$(arg bottom_calibration)"/>
    <param name="frames_file" value="$(dirname)/../config/frames.yaml"/>
    <param name="input_prefix" value="/ardrone_autonomy/input"/>
  </node>

  <node pkg="ardrone_tools" type="bag_player" name="bag_player" output="screen" required="true">
    <param name="bag" value="$(eval bag if bag.startswith('/') or bag == '' else env('PWD') + '/' + bag)"/>
    <param name="format" value="$(arg format)"/>
    <param name="rate" type="double" value="$(arg rate)"/>
    <param name="start" type="double" value="$(arg start)"/>
    <param name="results" value="$(eval results if results.startswith('/') else env('PWD') + '/' + results)"/>
    <param name="mapping" value="$(arg mapping)"/>
    <param name="pose_from_truth" value="$(eval pose_from_truth and ekf)"/>
    <param name="allow_out_of_order" value="$(arg allow_out_of_order)"/>
    <param name="compression" value="$(arg compression)"/>
    <param name="ready_timeout_s" type="double" value="$(arg ready_timeout_s)"/>
    <param name="autonomy_prefix" value="/ardrone_autonomy/input"/>
    <param name="bridge_mode" value="$(arg bridge)"/>
    <rosparam command="load" file="$(arg bridge_config)"/>
    <param if="$(eval bottom_calibration != '')" name="bridge/bottom_calibration" value="$(arg bottom_calibration)"/>
    <param name="frames_file" value="$(dirname)/../config/frames.yaml"/>
    <!-- Play once the EKF (and the live bridge) listen. -->
    <rosparam param="ready_topics" subst_value="true">$(eval '[' + ', '.join((['/ardrone/imu', '/ardrone/velocity'] if ekf else []) + (['/ardrone_autonomy/input/ardrone/navdata'] if bridge == 'live' else [])) + ']')</rosparam>
    <!-- After playback the EKF must have received every imu, velocity and sonar message played
         (its diagnostics' "received"): a shortfall counts as messages_dropped. -->
    <rosparam if="$(arg ekf)" param="delivery_checks">
      [[/ardrone/imu, "ardrone_ekf: imu"], [/ardrone/velocity, "ardrone_ekf: velocity"],
       [/ardrone/sonar, "ardrone_ekf: sonar"]]
    </rosparam>
    <!-- Truth (played from the bag) and every estimate the stack makes. -->
    <rosparam param="record_topics">
      [/ground_truth/odometry, /ardrone_ekf/odometry, /ardrone_ekf/surface_height,
       /localizer/pose, /localizer/result, /ardrone_autonomy/odometry]
    </rosparam>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
