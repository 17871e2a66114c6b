<library path="lib/liblocalizer_nodelet">
  <class name="localizer/LocalizerNodelet" type="localizer::LocalizerNodelet" base_class_type="nodelet::Nodelet">
    <description>Frame-to-map localization (Dijkshoorn and Visser 2011, section 3.4); same topics as localizer_node.</description>
  </class>
</library>
