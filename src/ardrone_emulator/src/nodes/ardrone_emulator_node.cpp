// ardrone_emulator_node: a fake AR.Drone 2.0 on the network for ardrone_driver_node (see EmulatorNode).
#include <exception>

#include <ros/ros.h>

#include "ardrone_emulator/ros/emulator_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "ardrone_emulator_node");
  // Held here, so that a failing constructor does not destroy the last NodeHandle (which shuts
  // ROS, and its logging, down before the FATAL below).
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try
  {
    ardrone_emulator::EmulatorNode node(nh, pnh);
    node.run();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("ardrone_emulator: %s", e.what());
    return 1;
  }
  return 0;
}
