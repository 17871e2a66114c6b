<library path="lib/libvisual_map_nodelets">
  <class name="visual_map/feature_extractor" type="visual_map::FeatureExtractorNodelet" base_class_type="nodelet::Nodelet">
    <description>Keypoints and descriptors of each bottom-camera frame (visual_map/frame_features).</description>
  </class>
  <class name="visual_map/mapper" type="visual_map::MapperNodelet" base_class_type="nodelet::Nodelet">
    <description>Texture map, feature map and sonar elevation layer, with their topics and services.</description>
  </class>
</library>
