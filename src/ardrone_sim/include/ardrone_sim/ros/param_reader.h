#ifndef ARDRONE_SIM_ROS_PARAM_READER_H
#define ARDRONE_SIM_ROS_PARAM_READER_H

#include <ros/node_handle.h>

#include "ardrone_sim/sim_config.h"

namespace ardrone_sim
{
// Reads ardrone_sim_node's private parameters (the layout of config/sim.yaml) and the camera
// calibration files they name. Throws std::invalid_argument naming the key for a missing
// required key, a mistyped or a bad value; warns (named logger "params") about keys it does not
// know.
SimConfig readSimConfig(const ros::NodeHandle& pnh);

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_ROS_PARAM_READER_H
