<?xml version="1.0"?>
<!-- A real AR.Drone: roslaunch launch/drone.launch drone_ip:=192.168.1.1 model:=2 camera:=bottom
     The driver (AT commands, navdata, video) and the EKF, which starts at the origin of map: the
     take-off point, heading along map's x axis. With mapping:=true the maps (visual_map) are built
     from take-off and the localizer runs on them; with map:=DIR a saved map directory (e.g. a
     simulator run's RESULTS/map or an earlier flight's save_dir) is loaded, mapping stays off, and
     the localizer localizes on it from the first frame (take off where that map's origin is, or
     let relocalization find the drone).
     Fly it with cmd_vel (ardrone_autonomy semantics), /ardrone/takeoff, /ardrone/land.
     Two machines (ROS's <machine> tags; README, "A real AR.Drone on two machines"): driver_machine:=HOST
     runs the driver on HOST (the laptop on the drone's Wi-Fi), mapping_machine:=HOST the EKF, the maps
     and the localizer on HOST; roslaunch starts them there over ssh as machine_user, through
     env_loader (scripts/env-loader of the same checkout path by default). rviz always runs here.
     autopilot:=true adds the autopilot (on the mapping machine), flying flight on the EKF's pose once
     /autopilot/start arrives. -->
<launch>
  <arg name="drone_ip" default="192.168.1.1" doc="IPv4 address of the drone (its access point: 192.168.1.1)"/>
  <arg name="model" default="2" doc="AR.Drone generation: 1 (UVLC video) or 2 (H.264)"/>
  <arg name="camera" default="bottom" doc="camera to stream: bottom (mapping) or front"/>
  <arg name="ekf" default="true" doc="run the EKF (launch/include/ekf.launch)"/>
  <arg name="localization" default="true" doc="false: the EKF ignores /localizer/pose (dead reckoning only)"/>
  <arg name="mapping" default="false" doc="true: build the maps from take-off and localize on them"/>
  <arg name="map" default="" doc="a saved map directory: loaded, mapping off, localize from the first frame"/>
  <arg name="save_dir" default="" doc="where the maps are written at shutdown ('' = not saved)"/>
  <arg name="localizer_mode" default="refined" doc="the localizer's mode: refined or paper"/>
  <arg name="rviz" default="false" doc="open rviz"/>
  <arg name="autopilot" default="false"
       doc="true: the autopilot flies flight on the EKF's pose, taking off only on a message on /autopilot/start"/>
  <arg name="flight" default="eight" doc="flight name under config/flights/ (autopilot:=true)"/>
  <arg name="flight_file" default="$(dirname)/../config/flights/$(arg flight).yaml" doc="or any flight YAML"/>
  <arg name="rounds" default="1" doc="rounds of a waypoint flight (autopilot:=true)"/>
  <arg name="driver_machine" default="" doc="host name or address to run the driver on ('' = this machine)"/>
  <arg name="mapping_machine" default=""
       doc="host name or address to run the EKF, the maps and the localizer on ('' = this machine)"/>
  <arg name="machine_user" default="$(optenv USER)" doc="ssh user on driver_machine and mapping_machine"/>
  <arg name="env_loader" default="$(dirname)/../scripts/env-loader"
       doc="env-loader script on the remote machines (the path there: by default this checkout's path)"/>
  <arg name="machine_timeout" default="30" doc="s to wait for a remote machine's roslaunch to answer"/>
  <arg name="remote" value="$(eval driver_machine != '' or mapping_machine != '')"/>

  <!-- Each <machine default="true"> below applies to the nodes after it, includes included. -->
  <machine if="$(eval driver_machine != '')" name="driver_host" address="$(arg driver_machine)"
           user="$(arg machine_user)" env-loader="$(arg env_loader)" timeout="$(arg machine_timeout)" default="true"/>
  <include file="$(dirname)/include/driver.launch">
    <arg name="drone_ip" value="$(arg drone_ip)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="camera" value="$(arg camera)"/>
  </include>

  <machine if="$(eval mapping_machine != '')" name="mapping_host" address="$(arg mapping_machine)"
           user="$(arg machine_user)" env-loader="$(arg env_loader)" timeout="$(arg machine_timeout)" default="true"/>
  <machine if="$(eval mapping_machine == '' and driver_machine != '')" name="launch_host" address="localhost"
           default="true"/>
  <!-- base_link stands half the hull height (0.0575 m) above the floor before take-off. -->
  <include if="$(arg ekf)" file="$(dirname)/include/ekf.launch">
    <arg name="initial_z" value="0.0575"/>
    <arg name="localization" value="$(arg localization)"/>
  </include>

  <group if="$(eval arg('mapping') or arg('map') != '')">
    <include file="$(dirname)/include/visual_map.launch">
      <arg name="map_dir" value="$(arg map)"/>
      <arg name="mapping" value="$(eval arg('map') == '')"/>
      <arg name="save_dir" value="$(arg save_dir)"/>
    </include>
    <include if="$(arg localization)" file="$(dirname)/include/localizer.launch">
      <arg name="mode" value="$(arg localizer_mode)"/>
    </include>
  </group>

  <!-- Start it with: rostopic pub -1 /autopilot/start std_msgs/Empty; land with /ardrone/land. -->
  <include if="$(arg autopilot)" file="$(dirname)/include/autopilot.launch">
    <arg name="flight_file" value="$(arg flight_file)"/>
    <arg name="rounds" value="$(arg rounds)"/>
    <arg name="pose_source" value="ekf"/>
    <arg name="wait_for_start" value="true"/>
  </include>

  <machine if="$(arg remote)" name="rviz_host" address="localhost" default="true"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../config/rviz/ardrone.rviz"/>
</launch>
