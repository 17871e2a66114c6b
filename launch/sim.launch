<?xml version="1.0"?>
<!-- An experiment on the simulator, ending by itself once the flight is done:
       roslaunch launch/sim.launch world:=gym flight:=eight rounds:=1 speed:=1.0 results:=$PWD/results/sim
     Runs the simulator (simulated clock, use_sim_time; or, with emulate_protocol:=true, the
     simulator behind the AR.Drone 2.0 wire protocol with the real driver against it, on the wall
     clock, speed 1: ardrone_emulator's launch/emulator.launch), the EKF (ekf:=false to leave it out;
     localization:=false for dead reckoning only), the autopilot on the chosen pose source,
     and the run recorder, which writes RESULTS/run.bag (truth, sensors, commands, every estimate;
     see include/record_run.launch for the topics and sizes) and RESULTS/run_summary.json. The
     recorder lets the autopilot take off once it listens; when /autopilot/done arrives it closes
     the bag (SIGINT to rosbag record) and exits, and its exit (required) ends this launch. -->
<launch>
  <arg name="world" default="gym" doc="world name under config/worlds/"/>
  <arg name="world_file" default="$(dirname)/../config/worlds/$(arg world).yaml" doc="or any world YAML"/>
  <arg name="flight" default="eight" doc="flight name under config/flights/"/>
  <arg name="flight_file" default="$(dirname)/../config/flights/$(arg flight).yaml" doc="or any flight YAML"/>
  <arg name="rounds" default="1" doc="rounds of a waypoint flight"/>
  <arg name="speed" default="1.0" doc="simulated seconds per wall-clock second; the closed loop needs the autopilot to keep up (4 is safe on 2 cores, 8 works on an idle machine; 0 = as fast as possible is too fast: the autopilot sees its pose go silent and lands)"/>
  <arg name="emulate_protocol" default="false"
       doc="true: ardrone_emulator's protocol emulator + the real ardrone_driver_node instead of ardrone_sim_node (wall clock: speed is ignored)"/>
  <arg name="results" default="$(env PWD)/results/sim" doc="output directory"/>
  <arg name="rviz" default="false" doc="open rviz"/>
  <arg name="rviz_config" default="$(dirname)/../config/rviz/ardrone.rviz"/>
  <arg name="pose_source" default="ground_truth" doc="what the autopilot flies on: ground_truth or ekf"/>
  <arg name="ekf" default="true" doc="run the EKF (launch/include/ekf.launch); pose_source:=ekf needs it"/>
  <arg name="localization" default="true"
       doc="false: the EKF ignores /localizer/pose and dead-reckons only (the paper's Figure 13 dashed lines)"/>
  <arg name="record" default="true" doc="record RESULTS/run.bag"/>
  <arg name="images" default="true" doc="record the raw bottom image too"/>
  <arg name="compression" default="lz4" doc="bag compression: none, lz4 or bz2"/>
  <!-- Take-off pose (the simulator's, and the EKF's initial pose): landmark A, heading +x. -->
  <arg name="start_x" default="0.0"/>
  <arg name="start_y" default="1.0"/>
  <arg name="start_yaw" default="0.0"/>
  <!-- base_link height above the floor when landed: half the drone's 0.115 m (config/sim.yaml). -->
  <arg name="start_base_height" default="0.0575"/>
  <!-- Wall-clock limit of the whole run: 3 min plus twice the flight's nominal 75 s per round
       (the simulator's "as fast as possible", speed <= 0, and the emulator are counted as real time). -->
  <arg name="timeout_s"
       default="$(eval 180.0 + 150.0 * int(arg('rounds')) / (float(arg('speed')) if float(arg('speed')) > 0.0 and not arg('emulate_protocol') else 1.0))"/>

  <param name="use_sim_time" value="$(eval not arg('emulate_protocol'))"/>

  <include if="$(arg emulate_protocol)" file="$(dirname)/../src/ardrone_emulator/launch/emulator.launch">
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
  </include>
  <include unless="$(arg emulate_protocol)" file="$(dirname)/include/sim_simulator.launch">
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
  </include>

  <!-- State estimation: the EKF, started at the true take-off pose (map = world frame). -->
  <include if="$(arg ekf)" file="$(dirname)/include/ekf.launch">
    <arg name="initial_x" value="$(arg start_x)"/>
    <arg name="initial_y" value="$(arg start_y)"/>
    <arg name="initial_z" value="$(arg start_base_height)"/>
    <arg name="initial_yaw" value="$(arg start_yaw)"/>
    <arg name="localization" value="$(arg localization)"/>
  </include>

  <!-- Mapping (visual_map) and the localizer go here as they arrive; the recorder already lists
       /localizer/pose and /localizer/result. -->

  <include file="$(dirname)/include/autopilot.launch">
    <arg name="flight_file" value="$(arg flight_file)"/>
    <arg name="rounds" value="$(arg rounds)"/>
    <arg name="pose_source" value="$(arg pose_source)"/>
    <arg name="wait_for_start" value="true"/>
  </include>

  <group if="$(arg record)">
    <include file="$(dirname)/include/record_run.launch">
      <arg name="bag" value="$(arg results)/run.bag"/>
      <arg name="summary" value="$(arg results)/run_summary.json"/>
      <arg name="images" value="$(arg images)"/>
      <arg name="compression" value="$(arg compression)"/>
      <arg name="timeout_s" value="$(arg timeout_s)"/>
    </include>
  </group>
  <!-- Without a recording the same supervisor still starts the flight and ends the launch. -->
  <node unless="$(arg record)" pkg="ardrone_tools" type="run_supervisor" name="run_supervisor" output="screen"
        required="true">
    <param name="summary" value="$(arg results)/run_summary.json"/>
    <param name="timeout_s" type="double" value="$(arg timeout_s)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
