#include "ardrone_autopilot/autopilot_config.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <type_traits>

#include <yaml-cpp/yaml.h>

namespace ardrone_autopilot
{
namespace
{
void flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, YAML::Node>* out)
{
  for (const auto& kv : node)
  {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap())
    {
      flatten(kv.second, key + "/", out);
    }
    else
    {
      (*out)[key] = kv.second;
    }
  }
}

template <typename T>
T scalarAs(const YAML::Node& value, const std::string& key, const char* type_name)
{
  if (!value.IsScalar())
  {
    throw std::invalid_argument("autopilot config: key '" + key + "' must be a " + type_name);
  }
  try
  {
    return value.as<T>();
  }
  catch (const YAML::Exception&)
  {
    throw std::invalid_argument("autopilot config: key '" + key + "' = '" + value.Scalar() + "' is not a " + type_name);
  }
}
}  // namespace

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

std::vector<ParamSpec> paramTable(AutopilotConfig* c)
{
  return {
      {"flight_file", true, &c->flight_file},
      {"rounds", true, &c->rounds},
      {"pose_source", true, &c->pose_source},
      {"ground_truth_topic", false, &c->ground_truth_topic},
      {"ekf_topic", false, &c->ekf_topic},
      {"rate_hz", false, &c->rate_hz},
      {"wait_for_start", false, &c->wait_for_start},
      {"start_delay_s", false, &c->start_delay_s},
      {"use_navdata", false, &c->use_navdata},
      {"limits/x_min_m", false, &c->limits.x_min_m},
      {"limits/x_max_m", false, &c->limits.x_max_m},
      {"limits/y_min_m", false, &c->limits.y_min_m},
      {"limits/y_max_m", false, &c->limits.y_max_m},
      {"limits/z_min_m", false, &c->limits.z_min_m},
      {"limits/z_max_m", false, &c->limits.z_max_m},
      {"limits/max_speed_mps", false, &c->limits.max_speed_mps},
      {"limits/max_hold_s", false, &c->limits.max_hold_s},
      {"limits/max_maneuver_ms", false, &c->limits.max_maneuver_ms},
      {"follower/acceptance_radius_m", false, &c->follower.acceptance_radius_m},
      {"follower/altitude_tolerance_m", false, &c->follower.altitude_tolerance_m},
      {"follower/approach_acceleration_mps2", false, &c->follower.approach_acceleration_mps2},
      {"follower/takeoff_altitude_m", false, &c->follower.takeoff_altitude_m},
      {"follower/takeoff_timeout_s", false, &c->follower.takeoff_timeout_s},
      {"follower/pose_timeout_s", false, &c->follower.pose_timeout_s},
      {"follower/pose_loss_land_s", false, &c->follower.pose_loss_land_s},
      {"follower/landed_altitude_m", false, &c->follower.landed_altitude_m},
      {"follower/landing_timeout_s", false, &c->follower.landing_timeout_s},
      {"follower/final_hold_s", false, &c->follower.final_hold_s},
      {"follower/settle_speed_mps", false, &c->follower.settle_speed_mps},
      {"follower/settle_timeout_s", false, &c->follower.settle_timeout_s},
      {"follower/leg_timeout_margin_s", false, &c->follower.leg_timeout_margin_s},
      {"controller/speed_per_tilt_mps", false, &c->controller.speed_per_tilt_mps},
      {"controller/velocity_kp", false, &c->controller.velocity_kp},
      {"controller/velocity_ki", false, &c->controller.velocity_ki},
      {"controller/integral_limit_mps", false, &c->controller.integral_limit_mps},
      {"controller/max_tilt", false, &c->controller.max_tilt},
      {"controller/position_kp", false, &c->controller.position_kp},
      {"controller/max_correction_mps", false, &c->controller.max_correction_mps},
      {"controller/altitude_kp", false, &c->controller.altitude_kp},
      {"controller/vz_max_mps", false, &c->controller.vz_max_mps},
      {"controller/max_climb", false, &c->controller.max_climb},
      {"controller/yaw_kp", false, &c->controller.yaw_kp},
      {"controller/yaw_rate_max_rad_s", false, &c->controller.yaw_rate_max_rad_s},
      {"controller/max_turn", false, &c->controller.max_turn},
  };
}

void applyYaml(const YAML::Node& root, AutopilotConfig* config, bool require_all_required)
{
  if (!root.IsMap())
  {
    throw std::invalid_argument("autopilot config: the top level must be a map of keys");
  }
  std::map<std::string, YAML::Node> values;
  flatten(root, "", &values);
  const std::vector<ParamSpec> table = paramTable(config);
  for (const auto& kv : values)
  {
    bool known = false;
    for (const auto& spec : table)
    {
      known = known || spec.key == kv.first;
    }
    if (!known)
    {
      throw std::invalid_argument("autopilot config: unknown key '" + kv.first + "'");
    }
  }
  for (const auto& spec : table)
  {
    const auto it = values.find(spec.key);
    if (it == values.end())
    {
      if (spec.required && require_all_required)
      {
        throw std::invalid_argument("autopilot config: missing required key '" + spec.key + "'");
      }
      continue;
    }
    const YAML::Node& v = it->second;
    const std::string& key = spec.key;
    std::visit(
        [&v, &key](auto* field)
        {
          using Field = std::remove_pointer_t<decltype(field)>;
          if constexpr (std::is_same_v<Field, double>)
          {
            *field = scalarAs<double>(v, key, "number");
          }
          else if constexpr (std::is_same_v<Field, bool>)
          {
            *field = scalarAs<bool>(v, key, "boolean");
          }
          else if constexpr (std::is_same_v<Field, std::string>)
          {
            *field = scalarAs<std::string>(v, key, "string");
          }
          else
          {
            *field = scalarAs<Field>(v, key, "whole number");
          }
        },
        spec.target);
  }
}

}  // namespace ardrone_autopilot
