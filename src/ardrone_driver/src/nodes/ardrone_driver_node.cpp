#include <ros/ros.h>

#include <exception>

#include "ardrone_driver/ros/driver_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "ardrone_driver");
  try
  {
    ardrone_driver::DriverRos driver(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_NAMED("ardrone_driver", "ardrone_driver_node: %s", e.what());
    return 1;
  }
  return 0;
}
