#include <memory>
#include <stdexcept>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "visual_map/ros/feature_extractor_ros.h"
#include "visual_map/ros/mapper_ros.h"

namespace visual_map
{
// The feature extractor in a nodelet manager (images by pointer from the camera driver's nodelet).
class FeatureExtractorNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    try
    {
      impl_ = std::make_unique<FeatureExtractorRos>(getNodeHandle(), getPrivateNodeHandle());
    }
    catch (const std::invalid_argument& e)
    {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<FeatureExtractorRos> impl_;
};

// The mapper in a nodelet manager.
class MapperNodelet : public nodelet::Nodelet
{
  void onInit() override
  {
    try
    {
      impl_ = std::make_unique<MapperRos>(getNodeHandle(), getPrivateNodeHandle());
    }
    catch (const std::invalid_argument& e)
    {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<MapperRos> impl_;
};

}  // namespace visual_map

PLUGINLIB_EXPORT_CLASS(visual_map::FeatureExtractorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(visual_map::MapperNodelet, nodelet::Nodelet)
