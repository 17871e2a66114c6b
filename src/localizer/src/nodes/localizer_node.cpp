#include <stdexcept>

#include <ros/ros.h>

#include "localizer/ros/localizer_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "localizer");
  try
  {
    localizer::LocalizerNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  }
  catch (const std::invalid_argument& e)
  {
    ROS_FATAL_NAMED("localizer", "%s", e.what());
    return 1;
  }
  return 0;
}
