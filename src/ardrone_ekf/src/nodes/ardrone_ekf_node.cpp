// ardrone_ekf_node: the suite's EKF (see ardrone_ekf/ros/ekf_node.h for topics, services and frames).
#include <stdexcept>

#include <ros/ros.h>

#include "ardrone_ekf/ros/ekf_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "ardrone_ekf");
  try
  {
    ardrone_ekf::EkfNode node{ros::NodeHandle(), ros::NodeHandle("~")};
    ros::spin();
  }
  catch (const std::invalid_argument& e)
  {
    ROS_FATAL("ardrone_ekf: %s", e.what());
    return 1;
  }
  return 0;
}
