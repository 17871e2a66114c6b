#include <exception>

#include <ros/ros.h>

#include "ardrone_autopilot/ros/autopilot_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "autopilot");
  // The handles outlive the try block: destroying the last one shuts ROS (and its logging) down.
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try
  {
    ardrone_autopilot::AutopilotNode node(nh, private_nh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_NAMED("autopilot", "autopilot: %s", e.what());
    return 1;
  }
  return 0;
}
