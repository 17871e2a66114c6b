#include "ardrone_sim/ros/param_reader.h"

#include <string>
#include <vector>

#include <ros/console.h>

#include "ardrone_common/ros/param_reader.h"

namespace ardrone_sim
{
SimConfig readSimConfig(const ros::NodeHandle& pnh)
{
  std::vector<std::string> unknown;
  SimConfig config = simConfigFromYaml(ardrone_common::namespaceToYaml(pnh), &unknown);
  for (const std::string& key : unknown)
  {
    ROS_WARN_NAMED("params", "ardrone_sim: unknown parameter %s/%s (ignored; see config/sim.yaml)",
                   pnh.getNamespace().c_str(), key.c_str());
  }
  loadCalibrations(&config);
  return config;
}

}  // namespace ardrone_sim
