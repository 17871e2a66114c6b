#ifndef LOCALIZER_ROS_PARAM_READER_H
#define LOCALIZER_ROS_PARAM_READER_H

#include <string>
#include <vector>

#include <ros/node_handle.h>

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

  void validate() const;
};

struct LocalizerConfig
{
  LocalizerParams core;
  NodeParams node;
};

// Calls v(key, field) for every parameter of config/localizer.yaml; the mode is visited as a string.
template <class Visitor>
void forEachParam(LocalizerConfig& c, std::string& mode, Visitor& v)
{
  LocalizerParams& p = c.core;
  v("mode", mode);
  v("min_frame_features", p.min_frame_features);
  v("window_k_sigma", p.window_k_sigma);
  v("window_min_margin_m", p.window_min_margin_m);
  v("window_max_margin_m", p.window_max_margin_m);
  v("refined_ratio", p.refined_ratio);
  v("refined_cross_check", p.refined_cross_check);
  v("ransac_iterations", p.ransac_iterations);
  v("ransac_sample_size", p.ransac_sample_size);
  v("theta_d_m", p.theta_d_m);
  v("inlier_threshold_m", p.inlier_threshold_m);
  v("min_matches", p.min_matches);
  v("min_inliers", p.min_inliers);
  v("min_distinct_map_features", p.min_distinct_map_features);
  v("fix_confidence", p.fix_confidence);
  v("yaw_confidence", p.yaw_confidence);
  v("max_yaw_correction_rad", p.max_yaw_correction_rad);
  v("refined_inlier_threshold_m", p.refined_inlier_threshold_m);
  v("refined_iterations", p.refined_iterations);
  v("refined_min_spread_m", p.refined_min_spread_m);
  v("min_sigma_xy_m", p.min_sigma_xy_m);
  v("min_sigma_yaw_rad", p.min_sigma_yaw_rad);
  v("paper_sigma_yaw_rad", p.paper_sigma_yaw_rad);
  v("lost_after_failures", p.lost_after_failures);
  v("relocalization", p.relocalization);
  v("reloc_ratio", p.reloc_ratio);
  v("reloc_checks", p.reloc_checks);
  v("reloc_iterations", p.reloc_iterations);
  v("reloc_inlier_threshold_m", p.reloc_inlier_threshold_m);
  v("reloc_min_inliers", p.reloc_min_inliers);
  v("reloc_index_min_age_s", p.reloc_index_min_age_s);
  NodeParams& n = c.node;
  v("map_frame", n.map_frame);
  v("base_frame", n.base_frame);
  v("tf_timeout_s", n.tf_timeout_s);
  v("odometry_topic", n.odometry_topic);
  v("covariance_max_age_s", n.covariance_max_age_s);
  v("default_sigma_xy_m", n.default_sigma_xy_m);
  v("default_sigma_yaw_rad", n.default_sigma_yaw_rad);
  v("debug_image", n.debug_image);
  v("image_topic", n.image_topic);
  v("marker_z_m", n.marker_z_m);
  v("stale_after_s", n.stale_after_s);
}

// Reads config/localizer.yaml's keys from the node's private namespace over the defaults. Throws
// std::invalid_argument naming a mistyped key or a value that does not validate; keys under the
// namespace that are no parameter go to unknown_keys.
LocalizerConfig readConfig(const ros::NodeHandle& private_nh, std::vector<std::string>* unknown_keys);

}  // namespace localizer

#endif  // LOCALIZER_ROS_PARAM_READER_H
