#ifndef ARDRONE_AUTOPILOT_AUTOPILOT_CONFIG_H
#define ARDRONE_AUTOPILOT_AUTOPILOT_CONFIG_H

#include <string>
#include <vector>

#include "ardrone_autopilot/flight_plan.h"
#include "ardrone_autopilot/velocity_controller.h"
#include "ardrone_autopilot/waypoint_follower.h"

namespace YAML
{
class Node;
}

namespace ardrone_common
{
class ParamSchema;
}

namespace ardrone_autopilot
{
// Everything the autopilot node is configured with (config/autopilot.yaml, plus the launch's
// flight_file, rounds and pose_source). Keys are the names in declareConfig().
struct AutopilotConfig
{
  std::string flight_file;                   // path of the flight YAML
  int rounds = 1;                            // times a waypoint flight is flown
  std::string pose_source = "ground_truth";  // ground_truth | ekf
  std::string ground_truth_topic = "/ground_truth/odometry";
  std::string ekf_topic = "/ardrone_ekf/odometry";
  double rate_hz = 30.0;        // control loop rate, Hz of ROS time
  bool wait_for_start = false;  // wait for a message on ~start before take-off
  double start_delay_s = 2.0;   // settle time before take-off, s of ROS time
  bool use_navdata = true;      // also use /ardrone/navdata's flight state
  FlightLimits limits;
  FollowerParams follower;
  ControllerParams controller;

  // The pose topic that pose_source selects.
  const std::string& poseTopic() const;
  void validate() const;
};

// Declares every key of AutopilotConfig into `schema` (nested keys joined by '/': controller/velocity_kp), bound
// to `config`; flight_file, rounds and pose_source are required when with_required (a launch supplies them).
void declareConfig(ardrone_common::ParamSchema& schema, AutopilotConfig& config, bool with_required);

// Applies a YAML map (the layout of config/autopilot.yaml) to `config`. Throws
// std::invalid_argument naming the key for mistyped values and unknown keys; missing required
// keys are reported only when require_all_required is true (a launch supplies some of them).
void applyYaml(const YAML::Node& root, AutopilotConfig* config, bool require_all_required);

}  // namespace ardrone_autopilot

#endif  // ARDRONE_AUTOPILOT_AUTOPILOT_CONFIG_H
