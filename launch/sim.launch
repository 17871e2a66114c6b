<?xml version="1.0"?>
<!-- An experiment on the simulator, ending by itself once the flight is done:
       roslaunch launch/sim.launch world:=gym flight:=eight rounds:=1 speed:=1.0 results:=$PWD/results/sim
     Runs the simulator (simulated clock, use_sim_time; or, with emulate_protocol:=true, the
     simulator behind the AR.Drone 2.0 wire protocol (model:=1: the 1.0's) with the real driver against it, on the wall
     clock, speed 1: include/emulator.launch), the EKF (ekf:=false to leave it out;
     localization:=false for dead reckoning only), the autopilot on the chosen pose source,
     and the run recorder, which writes RESULTS/run.bag (truth, sensors, commands, every estimate;
     see include/record_run.launch for the topics and sizes), RESULTS/run_summary.json and the maps
     in RESULTS/map/ (include/visual_map.launch; mapping switched off after mapping_rounds; with
     map:=DIR a saved map is loaded and nothing is mapped: the localizer works on it from take-off). The
     recorder lets the autopilot take off once it listens; when /autopilot/done arrives it closes
     the bag (SIGINT to rosbag record) and exits, and its exit (required) ends this launch. -->
<launch>
  <arg name="world" default="gym" doc="world name under config/worlds/"/>
  <arg name="world_file" default="$(dirname)/../config/worlds/$(arg world).yaml" doc="or any world YAML"/>
  <arg name="flight" default="eight" doc="flight name under config/flights/"/>
  <arg name="flight_file" default="$(dirname)/../config/flights/$(arg flight).yaml" doc="or any flight YAML"/>
  <arg name="rounds" default="1" doc="rounds of a waypoint flight"/>
  <arg name="speed" default="1.0" doc="simulated seconds per wall-clock second; the closed loop needs the autopilot to keep up. Above 1 on a loaded machine the EKF and rosbag record may lose navdata and the extractor frames: RESULTS/run_summary.json (pipeline: frames_dropped, messages_dropped) says whether the run was clean. 0 = as fast as possible is too fast: the autopilot sees its pose go silent and lands"/>
  <arg name="model" default="2"
       doc="AR.Drone generation simulated: 1 (the paper's drone: bottom camera 176x144, no magnetometer; with emulate_protocol, UVLC video over UDP) or 2"/>
  <arg name="lockstep" default="false"
       doc="true: the simulator's clock waits after each bottom frame until the feature extractor, the mapper and the localizer are done with it (config/sim.yaml lockstep: reproducible figures on a loaded machine, frames not done within its wall-time timeout counted late); false: real time at `speed`"/>
  <arg name="emulate_protocol" default="false"
       doc="true: ardrone_emulator's protocol emulator + the real ardrone_driver_node instead of ardrone_sim_node (wall clock: speed is ignored)"/>
  <arg name="results" default="$(env PWD)/results/sim" doc="output directory"/>
  <arg name="rviz" default="false" doc="open rviz"/>
  <arg name="rviz_config" default="$(dirname)/../config/rviz/ardrone.rviz"/>
  <arg name="pose_source" default="ground_truth" doc="what the autopilot flies on: ground_truth or ekf"/>
  <arg name="ekf" default="true" doc="run the EKF (launch/include/ekf.launch); pose_source:=ekf needs it"/>
  <arg name="localization" default="true"
       doc="false: the EKF ignores /localizer/pose and dead-reckons only (the paper's Figure 13 dashed lines)"/>
  <arg name="localizer_mode" default="refined" doc="the localizer's mode: refined or paper (config/localizer.yaml)"/>
  <arg name="record" default="true" doc="record RESULTS/run.bag"/>
  <arg name="images" default="true" doc="record the raw bottom image too"/>
  <arg name="compression" default="lz4" doc="bag compression: none, lz4 or bz2"/>
  <arg name="mapping" default="true" doc="run the maps (launch/include/visual_map.launch); RESULTS/map/ is written at the end"/>
  <arg name="mapping_rounds" default="1"
       doc="rounds mapped before /visual_map/set_mapping switches mapping off (the paper: 1); 0 = map every round"/>
  <arg name="map_dir" default="" doc="map directory loaded at start, mapping on as usual ('' = start empty)"/>
  <arg name="map" default=""
       doc="a saved map directory (e.g. an earlier run's RESULTS/map): loaded at start, mapping off for the whole run, the localizer localizing from the first frame ('' = map as usual; overrides map_dir and mapping_rounds)"/>
  <!-- The EKF's initial pose minus the true take-off pose (m, m, rad): a kidnapped start. -->
  <arg name="ekf_offset_x" default="0.0"/>
  <arg name="ekf_offset_y" default="0.0"/>
  <arg name="ekf_offset_yaw" default="0.0"/>
  <!-- Take-off pose (the simulator's, and the EKF's initial pose): landmark A, heading +x. -->
  <arg name="start_x" default="0.0"/>
  <arg name="start_y" default="1.0"/>
  <arg name="start_yaw" default="0.0"/>
  <!-- base_link height above the floor when landed: half the drone's 0.115 m (config/sim.yaml). -->
  <arg name="start_base_height" default="0.0575"/>
  <!-- Wall-clock limit of the whole run: 3 min plus twice the flight's nominal 75 s per round
       (the simulator's "as fast as possible", speed <= 0, and the emulator are counted as real time);
       three times that in lockstep, whose waits for the pipeline stretch the wall time. -->
  <arg name="timeout_s"
       default="$(eval (180.0 + 150.0 * int(arg('rounds')) / (float(arg('speed')) if float(arg('speed')) > 0.0 and not arg('emulate_protocol') else 1.0)) * (3.0 if arg('lockstep') else 1.0))"/>

  <param name="use_sim_time" value="$(eval not arg('emulate_protocol'))"/>

  <include if="$(arg emulate_protocol)" file="$(dirname)/include/emulator.launch">
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
  </include>
  <include unless="$(arg emulate_protocol)" file="$(dirname)/include/sim_simulator.launch">
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
  </include>

  <!-- State estimation: the EKF, started at the true take-off pose (map = world frame), or off it by
       ekf_offset_*. -->
  <include if="$(arg ekf)" file="$(dirname)/include/ekf.launch">
    <arg name="initial_x" value="$(eval float(arg('start_x')) + float(arg('ekf_offset_x')))"/>
    <arg name="initial_y" value="$(eval float(arg('start_y')) + float(arg('ekf_offset_y')))"/>
    <arg name="initial_z" value="$(arg start_base_height)"/>
    <arg name="initial_yaw" value="$(eval float(arg('start_yaw')) + float(arg('ekf_offset_yaw')))"/>
    <arg name="localization" value="$(arg localization)"/>
  </include>

  <!-- Mapping (visual_map): the feature extractor and the mapper, saving RESULTS/map/ at the end;
       with map:=DIR the mapper loads DIR and never maps (its map is the localizer's from the first
       frame, through the latched /visual_map/feature_cells_snapshot). -->
  <include if="$(arg mapping)" file="$(dirname)/include/visual_map.launch">
    <arg name="save_dir" value="$(arg results)/map"/>
    <arg name="map_dir" value="$(eval arg('map') if arg('map') else arg('map_dir'))"/>
    <arg name="mapping" value="$(eval not arg('map'))"/>
    <arg name="mapping_rounds" value="$(eval 0 if arg('map') else arg('mapping_rounds'))"/>
  </include>

  <!-- Localization (localizer): frames against the feature map around the EKF's pose; its fixes
       close the loop into the EKF (localization:=false: not run, the EKF dead-reckons). It needs
       the feature extractor (mapping:=true). -->
  <include if="$(eval arg('localization') and arg('mapping'))" file="$(dirname)/include/localizer.launch">
    <arg name="mode" value="$(arg localizer_mode)"/>
  </include>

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
      <!-- The flight starts once the EKF, too, is connected to its inputs. -->
      <arg name="ready_nodes" value="$(eval '[/ardrone_ekf]' if ekf else '[]')"/>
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
