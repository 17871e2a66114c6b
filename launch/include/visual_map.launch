<?xml version="1.0"?>
<!-- The maps (visual_map): feature_extractor (bottom images -> /visual_map/frame_features, once per
     frame) and the mapper visual_map (texture map, feature map, sonar elevation layer; topics
     /visual_map/*, services /visual_map/set_mapping, save, load). Parameters: config/visual_map.yaml
     (every key documented there). With mapping_rounds > 0, mapping_rounds switches mapping off
     after that many rounds of the autopilot's flight. -->
<launch>
  <arg name="config" default="$(dirname)/../../config/visual_map.yaml"/>
  <arg name="map_dir" default="" doc="map directory loaded at start ('' = start empty)"/>
  <arg name="save_dir" default="" doc="where the maps are written at shutdown and by /visual_map/save without a directory"/>
  <arg name="save_on_exit" default="$(eval arg('save_dir') != '')"/>
  <arg name="mapping" default="true" doc="map from the start"/>
  <arg name="mapping_rounds" default="0" doc="switch mapping off after this many autopilot rounds (0 = never)"/>
  <arg name="output" default="screen"/>

  <node pkg="visual_map" type="feature_extractor" name="feature_extractor" output="$(arg output)">
    <rosparam command="load" file="$(arg config)"/>
  </node>

  <node pkg="visual_map" type="visual_map_node" name="visual_map" output="$(arg output)">
    <rosparam command="load" file="$(arg config)"/>
    <param name="mapper/map_dir" value="$(arg map_dir)"/>
    <param name="mapper/save_dir" value="$(arg save_dir)"/>
    <param name="mapper/save_on_exit" value="$(arg save_on_exit)"/>
    <param name="mapper/mapping" value="$(arg mapping)"/>
  </node>

  <node if="$(eval int(arg('mapping_rounds')) > 0)" pkg="visual_map" type="mapping_rounds" name="mapping_rounds"
        output="$(arg output)">
    <param name="rounds" value="$(arg mapping_rounds)"/>
  </node>
</launch>
