#include <stdexcept>

#include <ros/ros.h>

#include "visual_map/ros/feature_extractor_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "feature_extractor");
  try
  {
    visual_map::FeatureExtractorRos node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  }
  catch (const std::invalid_argument& e)
  {
    ROS_FATAL("feature_extractor: %s", e.what());
    return 1;
  }
  return 0;
}
