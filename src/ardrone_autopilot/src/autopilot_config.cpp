#include "ardrone_autopilot/autopilot_config.h"

#include <cmath>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "ardrone_common/param_schema.h"

namespace ardrone_autopilot
{
const std::string& AutopilotConfig::poseTopic() const
{
  return pose_source == "ekf" ? ekf_topic : ground_truth_topic;
}

void AutopilotConfig::validate() const
{
  if (flight_file.empty())
  {
    throw std::invalid_argument("autopilot config: flight_file is empty");
  }
  if (rounds < 1)
  {
    throw std::invalid_argument("autopilot config: rounds = " + std::to_string(rounds) + " must be >= 1");
  }
  if (pose_source != "ground_truth" && pose_source != "ekf")
  {
    throw std::invalid_argument("autopilot config: pose_source = '" + pose_source +
                                "' must be 'ground_truth' or 'ekf'");
  }
  if (ground_truth_topic.empty() || ekf_topic.empty())
  {
    throw std::invalid_argument("autopilot config: ground_truth_topic and ekf_topic must not be empty");
  }
  if (!(std::isfinite(rate_hz) && rate_hz >= 5.0 && rate_hz <= 200.0))
  {
    throw std::invalid_argument("autopilot config: rate_hz must be in [5, 200] Hz");
  }
  if (!(std::isfinite(start_delay_s) && start_delay_s >= 0.0))
  {
    throw std::invalid_argument("autopilot config: start_delay_s must be >= 0");
  }
  limits.validate();
  follower.validate();
  controller.validate();
}

void declareConfig(ardrone_common::ParamSchema& s, AutopilotConfig& c, bool with_required)
{
  s.add("flight_file", c.flight_file).required(with_required).doc("path of the flight YAML (the launch gives it)");
  s.add("rounds", c.rounds).required(with_required).doc("times a waypoint flight is flown");
  s.add("pose_source", c.pose_source).required(with_required).doc("ground_truth | ekf");
  s.add("ground_truth_topic", c.ground_truth_topic);
  s.add("ekf_topic", c.ekf_topic);
  s.add("rate_hz", c.rate_hz);
  s.add("wait_for_start", c.wait_for_start);
  s.add("start_delay_s", c.start_delay_s);
  s.add("use_navdata", c.use_navdata);
  s.add("limits/x_min_m", c.limits.x_min_m);
  s.add("limits/x_max_m", c.limits.x_max_m);
  s.add("limits/y_min_m", c.limits.y_min_m);
  s.add("limits/y_max_m", c.limits.y_max_m);
  s.add("limits/z_min_m", c.limits.z_min_m);
  s.add("limits/z_max_m", c.limits.z_max_m);
  s.add("limits/max_speed_mps", c.limits.max_speed_mps);
  s.add("limits/max_hold_s", c.limits.max_hold_s);
  s.add("limits/max_maneuver_ms", c.limits.max_maneuver_ms);
  s.add("follower/acceptance_radius_m", c.follower.acceptance_radius_m);
  s.add("follower/altitude_tolerance_m", c.follower.altitude_tolerance_m);
  s.add("follower/approach_acceleration_mps2", c.follower.approach_acceleration_mps2);
  s.add("follower/takeoff_altitude_m", c.follower.takeoff_altitude_m);
  s.add("follower/takeoff_timeout_s", c.follower.takeoff_timeout_s);
  s.add("follower/pose_timeout_s", c.follower.pose_timeout_s);
  s.add("follower/pose_loss_land_s", c.follower.pose_loss_land_s);
  s.add("follower/landed_altitude_m", c.follower.landed_altitude_m);
  s.add("follower/landing_timeout_s", c.follower.landing_timeout_s);
  s.add("follower/final_hold_s", c.follower.final_hold_s);
  s.add("follower/settle_speed_mps", c.follower.settle_speed_mps);
  s.add("follower/settle_timeout_s", c.follower.settle_timeout_s);
  s.add("follower/leg_timeout_margin_s", c.follower.leg_timeout_margin_s);
  s.add("controller/speed_per_tilt_mps", c.controller.speed_per_tilt_mps);
  s.add("controller/velocity_kp", c.controller.velocity_kp);
  s.add("controller/velocity_ki", c.controller.velocity_ki);
  s.add("controller/integral_limit_mps", c.controller.integral_limit_mps);
  s.add("controller/max_tilt", c.controller.max_tilt);
  s.add("controller/position_kp", c.controller.position_kp);
  s.add("controller/max_correction_mps", c.controller.max_correction_mps);
  s.add("controller/altitude_kp", c.controller.altitude_kp);
  s.add("controller/vz_max_mps", c.controller.vz_max_mps);
  s.add("controller/max_climb", c.controller.max_climb);
  s.add("controller/yaw_kp", c.controller.yaw_kp);
  s.add("controller/yaw_rate_max_rad_s", c.controller.yaw_rate_max_rad_s);
  s.add("controller/max_turn", c.controller.max_turn);
}

void applyYaml(const YAML::Node& root, AutopilotConfig* config, bool require_all_required)
{
  if (!root.IsMap())
  {
    throw std::invalid_argument("autopilot config: the top level must be a map of keys");
  }
  ardrone_common::ParamSchema schema("autopilot config");
  declareConfig(schema, *config, require_all_required);
  const std::vector<std::string> unknown = schema.read(root);
  if (!unknown.empty())
  {
    throw std::invalid_argument("autopilot config: unknown key '" + unknown.front() + "'");
  }
}

}  // namespace ardrone_autopilot
