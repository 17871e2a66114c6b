#ifndef ARDRONE_DRIVER_ROS_PARAM_READER_H
#define ARDRONE_DRIVER_ROS_PARAM_READER_H

#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "ardrone_driver/driver_params.h"

namespace ardrone_driver
{
// Reads DriverParams from the node's private namespace through declareDriverParams' schema
// (ardrone_common::readParams). Throws std::invalid_argument (ardrone_common::ParamError) naming the
// first missing required key or key of the wrong type, then the first validate() failure. An empty
// session_id is replaced by a random one. Unknown keys under the namespace (but `frames`, the
// mounts) are returned in `unknown_keys` (the caller warns).
DriverParams readDriverParams(const ros::NodeHandle& pnh, std::vector<std::string>& unknown_keys);

// Reads the static mounts `<ns>/<child>/{xyz, xyzw}` (config/frames.yaml loaded under the node's
// private namespace). Throws std::invalid_argument if one of `required` is missing or malformed.
std::vector<FrameMount> readFrameMounts(const ros::NodeHandle& pnh, const std::string& ns,
                                        const std::vector<std::string>& required);

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_ROS_PARAM_READER_H
