<?xml version="1.0"?>
<!-- The localizer (localizer_node): matches /visual_map/frame_features against the feature cells of
     /visual_map/feature_cells around the EKF's pose (tf map -> base_link at the frame's stamp) and
     publishes /localizer/pose, /localizer/result, /localizer/matches, /localizer/debug_image.
     Parameters: config/localizer.yaml (every key documented there). -->
<launch>
  <!-- paper or refined (config/localizer.yaml). -->
  <arg name="mode" default="refined"/>
  <arg name="config" default="$(dirname)/../../config/localizer.yaml"/>
  <arg name="output" default="screen"/>

  <node pkg="localizer" type="localizer_node" name="localizer" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="mode" value="$(arg mode)"/>
  </node>
</launch>
