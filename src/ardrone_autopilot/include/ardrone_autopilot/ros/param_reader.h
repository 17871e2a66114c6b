#ifndef ARDRONE_AUTOPILOT_ROS_PARAM_READER_H
#define ARDRONE_AUTOPILOT_ROS_PARAM_READER_H

#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "ardrone_autopilot/autopilot_config.h"

namespace ardrone_autopilot
{
// Reads AutopilotConfig from the node's private namespace (keys of declareConfig(), nested keys as
// sub-namespaces: ~controller/velocity_kp). Throws std::invalid_argument for a missing required
// key or a mistyped value, naming the full parameter. Unknown keys under the namespace are
// returned in *unknown (the node warns about them). The result is validated.
AutopilotConfig readConfig(const ros::NodeHandle& private_nh, std::vector<std::string>* unknown);

}  // namespace ardrone_autopilot

#endif  // ARDRONE_AUTOPILOT_ROS_PARAM_READER_H
