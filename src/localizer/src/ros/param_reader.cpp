#include "localizer/ros/param_reader.h"

#include "ardrone_common/ros/param_reader.h"
#include "ardrone_common/validation.h"

namespace localizer
{
void declareParams(ardrone_common::ParamSchema& s, NodeParams& p)
{
  s.add("map_frame", p.map_frame).doc("frame of the fixes and of the feature cells");
  s.add("base_frame", p.base_frame).doc("the drone's body frame");
  s.add("tf_timeout_s", p.tf_timeout_s).unit("s").min(0.0).doc("wait for the EKF's tf at a frame's stamp");
  s.add("odometry_topic", p.odometry_topic).doc("EKF odometry, for the covariance sizing the window");
  s.add("covariance_max_age_s", p.covariance_max_age_s).unit("s").above(0.0).doc("older covariance: default used");
  s.add("default_sigma_xy_m", p.default_sigma_xy_m).unit("m").above(0.0).doc("sigma without odometry");
  s.add("default_sigma_yaw_rad", p.default_sigma_yaw_rad).unit("rad").above(0.0).doc("sigma without odometry");
  s.add("debug_image", p.debug_image).doc("publish ~debug_image");
  s.add("image_topic", p.image_topic).doc("bottom image drawn on for the debug image");
  s.add("marker_z_m", p.marker_z_m).unit("m").doc("height of the match lines in rviz");
  s.add("stale_after_s", p.stale_after_s).unit("s").above(0.0).doc("diagnostics: no frame / fix for this long");
  s.add("late_after_s", p.late_after_s).unit("s").above(0.0).doc("a result this long after its frame is late");
  s.ignore("diagnostic_period");
  s.ignore("image_transport");
}

void NodeParams::validate() const
{
  NodeParams copy = *this;
  ardrone_common::ParamSchema schema("localizer node parameters");
  declareParams(schema, copy);
  schema.check();
  ardrone_common::requireFrameId("map_frame", map_frame);
  ardrone_common::requireFrameId("base_frame", base_frame);
}

LocalizerConfig readConfig(const ros::NodeHandle& private_nh, std::vector<std::string>* unknown_keys)
{
  LocalizerConfig config;
  std::string mode = toString(config.core.mode);
  ardrone_common::ParamSchema schema("localizer parameters");
  declareParams(schema, config.core, mode);
  declareParams(schema, config.node);
  std::vector<std::string> unknown = ardrone_common::readParams(schema, private_nh);
  parseMode(mode, &config.core.mode);  // oneOf() has checked it
  config.core.validate();
  config.node.validate();
  if (unknown_keys != nullptr)
  {
    *unknown_keys = unknown;
  }
  return config;
}

}  // namespace localizer
