#ifndef LOCALIZER_ROS_PARAM_READER_H
#define LOCALIZER_ROS_PARAM_READER_H

#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "ardrone_common/param_schema.h"
#include "localizer/localizer.h"

namespace localizer
{
// The node's own settings (the core's are LocalizerParams).
struct NodeParams
{
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  // Fallback T_base_camera until tf has base_frame -> the features' frame_id: the default
  // bottom-camera mount of config/frames.yaml.
  double tf_timeout_s = 0.1;  // wait this long for the EKF's tf at a frame's stamp
  std::string odometry_topic = "/ardrone_ekf/odometry";
  double covariance_max_age_s = 0.5;  // an odometry covariance older than this is not used
  // Used when no usable odometry covariance is at hand.
  double default_sigma_xy_m = 0.3;
  double default_sigma_yaw_rad = 0.05;
  bool debug_image = true;  // publish ~debug_image (subscribes to image_topic)
  std::string image_topic = "/ardrone/bottom/image_raw";
  double marker_z_m = 0.01;    // height of the match lines in rviz
  double stale_after_s = 2.0;  // diagnostics: no frame / no fix for this long
  // A frame whose result leaves more than this after its stamp (sim time) counts as late: the EKF's
  // history (config/ekf.yaml history_length_s) no longer holds its stamp.
  double late_after_s = 2.0;

  void validate() const;
};

struct LocalizerConfig
{
  LocalizerParams core;
  NodeParams node;
};

// Declares the node's keys of config/localizer.yaml (the core's come from declareParams(LocalizerParams)).
void declareParams(ardrone_common::ParamSchema& s, NodeParams& p);

// Reads config/localizer.yaml's keys from the node's private namespace over the defaults
// (ardrone_common's schema). Throws std::invalid_argument naming a mistyped key or a value that
// does not validate; keys under the namespace that are no parameter go to unknown_keys (and are
// logged as warnings).
LocalizerConfig readConfig(const ros::NodeHandle& private_nh, std::vector<std::string>* unknown_keys);

}  // namespace localizer

#endif  // LOCALIZER_ROS_PARAM_READER_H
