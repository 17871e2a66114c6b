#ifndef VISUAL_MAP_ROS_CONVERSIONS_H
#define VISUAL_MAP_ROS_CONVERSIONS_H

#include <string>
#include <vector>

#include <ardrone_msgs/FeatureCells.h>
#include <ardrone_msgs/FrameFeatures.h>
#include <geometry_msgs/Transform.h>
#include <sensor_msgs/CameraInfo.h>
#include <Eigen/Geometry>

#include "visual_map/camera_model.h"
#include "visual_map/feature_extractor.h"
#include "visual_map/feature_map.h"

namespace visual_map
{
namespace ros_conversions
{
// CameraInfo (plumb_bob or no distortion model with <= 5 coefficients) -> camera. Throws
// std::invalid_argument saying what is wrong (zero size, zero focal length, another model).
PinholeCamera cameraFromMsg(const sensor_msgs::CameraInfo& info);

// One frame's features as the message carries them (descriptor rows little-endian float32 or bytes).
ardrone_msgs::FrameFeaturesPtr toMsg(const FrameFeatureSet& features, const std_msgs::Header& header, int width_px,
                                     int height_px);
// Message -> keypoints + descriptors and their layout. Returns false (with `why`) on inconsistent
// array lengths, an unknown format or descriptor_data of the wrong size.
bool fromMsg(const ardrone_msgs::FrameFeatures& msg, FrameFeatureSet* features, DescriptorLayout* layout,
             std::string* why);

// The cells `indices` of `map` (all cells when indices is null) as a FeatureCells message.
ardrone_msgs::FeatureCellsPtr toMsg(const FeatureMap& map, const std::vector<std::size_t>* indices,
                                    const std_msgs::Header& header);

Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t);

}  // namespace ros_conversions
}  // namespace visual_map

#endif  // VISUAL_MAP_ROS_CONVERSIONS_H
