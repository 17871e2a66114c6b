#include <stdexcept>

#include <ros/ros.h>

#include "visual_map/ros/mapper_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "visual_map");
  try
  {
    visual_map::MapperRos node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  }
  catch (const std::invalid_argument& e)
  {
    ROS_FATAL("visual_map: %s", e.what());
    return 1;
  }
  return 0;
}
