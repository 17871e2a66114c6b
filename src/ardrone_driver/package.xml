<?xml version="1.0"?>
<package format="3">
  <name>ardrone_driver</name>
  <version>0.1.0</version>
  <description>
    Parrot AR.Drone 1.0/2.0 driver written from the published protocol facts: a ROS-free protocol
    library (AT commands, config ACK handshake, navdata decoder and encoder, PaVE framing, H.264
    decoding with libavcodec) and a ROS node with ardrone_autonomy's control interface.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>

  <depend>ffmpeg</depend>

</package>
