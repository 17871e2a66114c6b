#ifndef ARDRONE_COMMON_ROS_PARAM_READER_H
#define ARDRONE_COMMON_ROS_PARAM_READER_H

#include <string>
#include <vector>

#include <XmlRpcValue.h>
#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include "ardrone_common/param_schema.h"

namespace ardrone_common
{
// A rosparam value as YAML: ints, doubles and bools as plain scalars (a double always with its '.', so that
// it is not taken for an integer), strings as quoted scalars (never a number or a bool), lists as sequences,
// namespaces as maps.
YAML::Node toYaml(const XmlRpc::XmlRpcValue& value);

// Every parameter under the node handle's namespace, as one YAML map (empty when there are none).
YAML::Node namespaceToYaml(const ros::NodeHandle& nh);

// Reads the parameters under nh's namespace into the schema's fields (ParamSchema::read). A missing required,
// mistyped or out-of-range key throws ParamError whose message names the full parameter
// ("parameter /ns/key must be ..."). Returns the unknown keys relative to the namespace, levels joined by '/';
// with warn_unknown each is also logged once (ROS_WARN, named logger "params").
std::vector<std::string> readParams(const ParamSchema& schema, const ros::NodeHandle& nh, bool warn_unknown = true);

}  // namespace ardrone_common

#endif  // ARDRONE_COMMON_ROS_PARAM_READER_H
