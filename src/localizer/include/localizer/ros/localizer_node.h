#ifndef LOCALIZER_ROS_LOCALIZER_NODE_H
#define LOCALIZER_ROS_LOCALIZER_NODE_H

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include <ardrone_msgs/FeatureCells.h>
#include <ardrone_msgs/FrameFeatures.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <image_transport/image_transport.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "localizer/feature_map.h"
#include "localizer/localizer.h"
#include "localizer/ros/param_reader.h"

namespace localizer
{
// The localizer's ROS face, shared by the node and the nodelet. Subscribes
// /visual_map/frame_features (ardrone_msgs/FrameFeatures), the bottom camera_info,
// /visual_map/feature_cells (incremental) and the latched /visual_map/feature_cells_snapshot
// (the whole map; merged the same way), the EKF's tf
// map -> base_link at each frame's stamp and its odometry covariance; publishes /localizer/pose
// (PoseWithCovarianceStamped at the frame's stamp), /localizer/result, /localizer/matches and
// /localizer/debug_image, and /diagnostics (lost/found, counts, latency).
class LocalizerNode
{
public:
  // Throws std::invalid_argument when the parameters do not validate.
  LocalizerNode(ros::NodeHandle nh, ros::NodeHandle private_nh);

private:
  void cameraInfoCallback(const sensor_msgs::CameraInfo::ConstPtr& msg);
  void cellsCallback(const ardrone_msgs::FeatureCells::ConstPtr& msg);
  void odometryCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void imageCallback(const sensor_msgs::Image::ConstPtr& msg);
  void featuresCallback(const ardrone_msgs::FrameFeatures::ConstPtr& msg);

  bool estimateAt(const ros::Time& stamp, PoseEstimate* estimate, std::string* why);
  void resolveMount(const std::string& camera_frame);
  void publishDebugImage(const ardrone_msgs::FrameFeatures& msg, const LocalizationOutcome& out);
  void publishResult(const LocalizationOutcome& out, const ros::Time& stamp);
  void report(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  LocalizerConfig config_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  image_transport::ImageTransport it_;
  diagnostic_updater::Updater updater_;

  ros::Subscriber features_sub_;
  ros::Subscriber camera_info_sub_;
  ros::Subscriber cells_sub_;
  ros::Subscriber snapshot_sub_;
  ros::Subscriber odometry_sub_;
  image_transport::Subscriber image_sub_;
  ros::Publisher pose_pub_;
  ros::Publisher result_pub_;
  ros::Publisher markers_pub_;
  image_transport::Publisher debug_pub_;
  ros::Timer diagnostics_timer_;

  std::mutex mutex_;  // callbacks may run on several threads in a nodelet manager
  std::unique_ptr<Localizer> localizer_;
  FeatureMap map_;
  visual_map::CameraIntrinsics intrinsics_;
  bool have_camera_ = false;
  bool mount_resolved_ = false;
  Eigen::Isometry3d T_base_camera_;
  std::deque<std::pair<double, Eigen::Matrix3d>> covariances_;
  std::deque<sensor_msgs::Image::ConstPtr> images_;

  // Diagnostics.
  std::uint64_t frames_ = 0;
  std::uint64_t fixes_ = 0;
  std::uint64_t relocalizations_ = 0;
  std::uint64_t lost_spells_ = 0;
  std::uint64_t refused_ = 0;
  std::uint64_t cell_messages_refused_ = 0;
  // Feature frames this node never received (gaps in their header.seq: its queue overflowed), and
  // frames whose result came late.
  std::uint64_t frames_dropped_ = 0;
  std::uint64_t frames_late_ = 0;
  std::uint32_t last_seq_ = 0;
  ros::Time last_frame_;
  ros::Time last_fix_;
  std::string last_status_ = "no frame yet";
  bool lost_ = false;
  double last_latency_s_ = 0.0;
};

}  // namespace localizer

#endif  // LOCALIZER_ROS_LOCALIZER_NODE_H
