#ifndef VISUAL_MAP_ROS_MAPPER_ROS_H
#define VISUAL_MAP_ROS_MAPPER_ROS_H

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <ardrone_msgs/FrameFeatures.h>
#include <ardrone_msgs/LoadMap.h>
#include <ardrone_msgs/SaveMap.h>
#include <ardrone_msgs/SetMapping.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Header.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "visual_map/elevation_map.h"
#include "visual_map/feature_map.h"
#include "visual_map/params.h"
#include "visual_map/texture_map.h"

namespace visual_map
{
// The mapper node and nodelet: bottom images -> texture map, frame features -> feature map, sonar
// echoes -> elevation layer, each with the pose at the message's stamp from tf (map -> the
// message's frame). Publishes the visual_map/* display topics and feature cells, serves
// visual_map/set_mapping, save and load, and reports counts on /diagnostics. Parameters: the
// mapper/, texture/, features/, elevation/ keys of config/visual_map.yaml in the private
// namespace. Throws std::invalid_argument on a bad configuration or an unloadable map_dir.
class MapperRos
{
public:
  MapperRos(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~MapperRos();

private:
  // Why a message did not change the maps, beyond the core's own reasons.
  struct Counters
  {
    std::uint64_t used = 0;
    std::map<std::string, std::uint64_t> skipped;
    double ms_sum = 0.0;
    double ms_max = 0.0;
    std::uint64_t received = 0;
    std::uint64_t dropped = 0;  // gaps in header.seq: messages lost before the callback (queue full)
    std::uint32_t last_seq = 0;
  };

  void onCameraInfo(const sensor_msgs::CameraInfoConstPtr& msg);
  void onImage(const sensor_msgs::ImageConstPtr& msg);
  void onFeatures(const ardrone_msgs::FrameFeaturesConstPtr& msg);
  void onSonar(const sensor_msgs::RangeConstPtr& msg);
  void onPublishTimer(const ros::TimerEvent&);
  bool onSetMapping(ardrone_msgs::SetMapping::Request& req, ardrone_msgs::SetMapping::Response& res);
  bool onSave(ardrone_msgs::SaveMap::Request& req, ardrone_msgs::SaveMap::Response& res);
  bool onLoad(ardrone_msgs::LoadMap::Request& req, ardrone_msgs::LoadMap::Response& res);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  // Pose of `frame` in the map frame at `stamp`; false with the skip reason (no_pose_too_old,
  // no_pose_yet, no_pose_too_new, no_pose, invalid_pose) otherwise.
  bool poseAt(const std::string& frame, const ros::Time& stamp, Eigen::Isometry3d* T, std::string* reason);
  bool cameraFor(int width, int height, std::string* reason);
  void publishSnapshot();
  void publishTexture();
  void publishFeatures();
  void publishElevation();
  std::string save(const std::string& dir);
  static void skip(Counters* c, const std::string& reason);
  static void track(Counters* c, std::uint32_t seq);
  // The counters as YAML text (written to stats.yaml beside a saved map).
  std::string statsYaml() const;

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  MapperNodeParams params_;
  std::mutex mutex_;
  TextureMap texture_;
  FeatureMap features_;
  ElevationMap elevation_;
  bool mapping_ = true;
  std::unique_ptr<PinholeCamera> camera_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber info_sub_, image_sub_, features_sub_, sonar_sub_;
  ros::Publisher texture_pub_, texture_cloud_pub_, features_cloud_pub_, cells_pub_, snapshot_pub_, markers_pub_,
      elevation_cloud_pub_, frame_done_pub_;
  ros::ServiceServer set_mapping_srv_, save_srv_, load_srv_;
  ros::Timer publish_timer_;
  ros::Time first_pose_stamp_;  // the oldest stamp a pose was found for (zero: none yet)
  diagnostic_updater::Updater updater_;

  Counters texture_counts_, feature_counts_, sonar_counts_;
  bool texture_dirty_ = true, features_dirty_ = true, elevation_dirty_ = true, snapshot_dirty_ = true;
  ros::WallTime last_snapshot_;
};

}  // namespace visual_map

#endif  // VISUAL_MAP_ROS_MAPPER_ROS_H
