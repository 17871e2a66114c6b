#ifndef LOCALIZER_ROS_CONVERSIONS_H
#define LOCALIZER_ROS_CONVERSIONS_H

#include <string>

#include <ardrone_msgs/FeatureCells.h>
#include <ardrone_msgs/FrameFeatures.h>
#include <ardrone_msgs/LocalizationResult.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <visualization_msgs/MarkerArray.h>

#include "localizer/feature_map.h"
#include "localizer/localizer.h"
#include "visual_map/camera_model.h"

namespace localizer
{
// FrameFeatures -> Frame. False (and why) when the arrays disagree in length, the descriptor
// bytes do not make descriptor_length elements per keypoint, or the format is unknown.
bool fromMsg(const ardrone_msgs::FrameFeatures& msg, Frame* frame, std::string* why);

// FeatureCells -> the cells merged into map (FeatureMap::upsert); false (and why) when the message
// is malformed or disagrees with the map.
bool mergeCells(const ardrone_msgs::FeatureCells& msg, FeatureMap* map, std::string* why);

// CameraInfo -> intrinsics (K, plumb_bob D padded to 5, size). False for an uncalibrated
// (zero K) or otherwise unusable message.
bool fromMsg(const sensor_msgs::CameraInfo& msg, visual_map::CameraIntrinsics* intrinsics, std::string* why);

// The (x, y, yaw) block of an odometry pose covariance; false when it is unknown (all zero or -1).
bool covarianceFromOdometry(const nav_msgs::Odometry& msg, Eigen::Matrix3d* cov);

// The fix at the frame's stamp: corrected x, y, yaw; z, roll and pitch of the estimate with an
// unmeasured variance; x, y, yaw covariance from the fit.
geometry_msgs::PoseWithCovarianceStamped toPoseMsg(const LocalizationOutcome& out, const PoseEstimate& estimate,
                                                   const ros::Time& stamp, const std::string& map_frame);

ardrone_msgs::LocalizationResult toResultMsg(const LocalizationOutcome& out, Mode mode, const ros::Time& stamp,
                                             const std::string& map_frame, double latency_s);

// rviz lines frame feature (cast with the estimate) -> map feature, inliers green and outliers
// red, the search window in blue, at height z_m.
visualization_msgs::MarkerArray toMarkers(const LocalizationOutcome& out, const ros::Time& stamp,
                                          const std::string& map_frame, double z_m);

}  // namespace localizer

#endif  // LOCALIZER_ROS_CONVERSIONS_H
