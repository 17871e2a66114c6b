#include "ardrone_ekf/ros/param_reader.h"

#include "ardrone_common/ros/param_reader.h"

namespace ardrone_ekf
{
EkfConfig readConfig(const ros::NodeHandle& private_nh, std::vector<std::string>* unknown_keys)
{
  EkfConfig config;
  ardrone_common::ParamSchema schema("ardrone_ekf");
  declareConfig(schema, config);
  schema.ignore("diagnostic_period");  // read by diagnostic_updater
  const std::vector<std::string> unknown = ardrone_common::readParams(schema, private_nh, false);
  config.ekf.validate();
  config.node.validate();
  if (unknown_keys != nullptr)
  {
    unknown_keys->insert(unknown_keys->end(), unknown.begin(), unknown.end());
  }
  return config;
}

}  // namespace ardrone_ekf
