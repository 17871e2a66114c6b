#include "ardrone_autopilot/ros/param_reader.h"

#include "ardrone_common/ros/param_reader.h"

namespace ardrone_autopilot
{
AutopilotConfig readConfig(const ros::NodeHandle& private_nh, std::vector<std::string>* unknown)
{
  AutopilotConfig config;
  ardrone_common::ParamSchema schema("ardrone_autopilot");
  declareConfig(schema, config, true);
  const std::vector<std::string> keys = ardrone_common::readParams(schema, private_nh, false);
  if (unknown != nullptr)
  {
    for (const std::string& key : keys)
    {
      unknown->push_back(private_nh.getNamespace() + "/" + key);
    }
  }
  config.validate();
  return config;
}

}  // namespace ardrone_autopilot
