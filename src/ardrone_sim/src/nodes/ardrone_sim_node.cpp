// ardrone_sim_node: the paper's simulation model behind the driver's topics (see SimNode).
#include <exception>

#include <ros/ros.h>

#include "ardrone_sim/ros/sim_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "ardrone_sim_node");
  // Held here, so that a failing constructor does not destroy the last NodeHandle (which shuts
  // ROS, and its logging, down before the FATAL below).
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try
  {
    ardrone_sim::SimNode node(nh, pnh);
    node.run();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("ardrone_sim: %s", e.what());
    return 1;
  }
  return 0;
}
