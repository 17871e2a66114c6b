#ifndef VISUAL_MAP_ROS_FEATURE_EXTRACTOR_ROS_H
#define VISUAL_MAP_ROS_FEATURE_EXTRACTOR_ROS_H

#include <cstdint>
#include <memory>

#include <diagnostic_updater/diagnostic_updater.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include "visual_map/feature_extractor.h"
#include "visual_map/params.h"

namespace visual_map
{
// The feature_extractor node and nodelet: bottom images (ardrone/bottom/image_raw) -> keypoints and
// descriptors (visual_map/frame_features), once per frame, for the feature map and the localizer.
// Parameters: the extractor/ keys of config/visual_map.yaml, in the private namespace. Throws
// std::invalid_argument on a bad configuration.
class FeatureExtractorRos
{
public:
  FeatureExtractorRos(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~FeatureExtractorRos();  // logs the counters

private:
  void onImage(const sensor_msgs::ImageConstPtr& msg);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  ExtractorNodeParams params_;
  std::unique_ptr<FeatureExtractor> extractor_;
  image_transport::ImageTransport it_;
  image_transport::Subscriber image_sub_;
  ros::Publisher features_pub_;
  diagnostic_updater::Updater updater_;
  ros::Timer diag_timer_;
  std::uint64_t frames_ = 0;
  std::uint64_t refused_ = 0;
  std::uint64_t dropped_ = 0;  // gaps in the images' header.seq (lost before the callback)
  std::uint32_t last_seq_ = 0;
  std::uint64_t keypoints_ = 0;
  double ms_sum_ = 0.0;
  double ms_max_ = 0.0;
  cv::Size last_size_;  // of the last frame: the SIFT threshold it was searched with
};

}  // namespace visual_map

#endif  // VISUAL_MAP_ROS_FEATURE_EXTRACTOR_ROS_H
