#ifndef ARDRONE_EKF_ROS_PARAM_READER_H
#define ARDRONE_EKF_ROS_PARAM_READER_H

#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "ardrone_ekf/config_yaml.h"

namespace ardrone_ekf
{
// Reads the node's configuration from its private namespace (the keys of config/ekf.yaml) on top of the
// in-class defaults. Throws std::invalid_argument on a missing required key or a mistyped key (naming
// it), and on parameters that do not validate. Keys under the namespace that are not parameters are
// appended to unknown_keys.
EkfConfig readConfig(const ros::NodeHandle& private_nh, std::vector<std::string>* unknown_keys);

}  // namespace ardrone_ekf

#endif  // ARDRONE_EKF_ROS_PARAM_READER_H
