<?xml version="1.0"?>
<!-- A real AR.Drone: roslaunch launch/drone.launch drone_ip:=192.168.1.1 model:=2 camera:=bottom
     The driver (AT commands, navdata, video) and the EKF, which starts at the origin of map: the
     take-off point, heading along map's x axis. With mapping:=true the maps (visual_map) are built
     from take-off and the localizer runs on them; with map:=DIR a saved map directory (e.g. a
     simulator run's RESULTS/map or an earlier flight's save_dir) is loaded, mapping stays off, and
     the localizer localizes on it from the first frame (take off where that map's origin is, or
     let relocalization find the drone).
     Fly it with cmd_vel (ardrone_autonomy semantics), /ardrone/takeoff, /ardrone/land. -->
<launch>
  <arg name="drone_ip" default="192.168.1.1" doc="IPv4 address of the drone (its access point: 192.168.1.1)"/>
  <arg name="model" default="2" doc="AR.Drone generation: 1 or 2 (1.0: UVLC video over UDP, docs/VIDEO_ARDRONE1.md)"/>
  <arg name="camera" default="bottom" doc="camera to stream: bottom (mapping) or front"/>
  <arg name="ekf" default="true" doc="run the EKF (launch/include/ekf.launch)"/>
  <arg name="localization" default="true" doc="false: the EKF ignores /localizer/pose (dead reckoning only)"/>
  <arg name="mapping" default="false" doc="true: build the maps from take-off and localize on them"/>
  <arg name="map" default="" doc="a saved map directory: loaded, mapping off, localize from the first frame"/>
  <arg name="save_dir" default="" doc="where the maps are written at shutdown ('' = not saved)"/>
  <arg name="localizer_mode" default="refined" doc="the localizer's mode: refined or paper"/>
  <arg name="rviz" default="false" doc="open rviz"/>

  <include file="$(dirname)/include/driver.launch">
    <arg name="drone_ip" value="$(arg drone_ip)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="camera" value="$(arg camera)"/>
  </include>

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

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../config/rviz/ardrone.rviz"/>
</launch>
