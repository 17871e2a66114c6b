<?xml version="1.0"?>
<package format="3">
  <name>ardrone_protocol</name>
  <version>0.1.0</version>
  <description>
    The Parrot AR.Drone 1.0/2.0 wire protocol, once, for both sides of the link: AT command encoder
    and parser, the cmd_vel to PCMD mapping and its hover rule, navdata decoder and encoder, PaVE
    video framing, the AR.Drone 1.0's UVLC video codec, camera layout and UDP video server, the configuration keys with their accepted ranges, and the UDP/TCP sockets. A
    ROS-free library (ardrone_protocol_core) used by the driver and by the emulator; the facts it
    encodes are written up with their sources in docs/PROTOCOL.md.
  </description>
  <maintainer email="maintainers@ardrone-localization.org">AR.Drone localization maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <test_depend>gtest</test_depend>
</package>
