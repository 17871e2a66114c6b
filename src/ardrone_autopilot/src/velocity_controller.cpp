#include "ardrone_autopilot/velocity_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ardrone_common/validation.h"

namespace ardrone_autopilot
{
namespace
{
double clampAbs(double v, double limit)
{
  return std::max(-limit, std::min(limit, v));
}

}  // namespace

bool DroneState::isFinite() const
{
  return std::isfinite(stamp_s) && p_map_m.allFinite() && v_map_mps.allFinite() && std::isfinite(yaw_rad);
}

void ControllerParams::validate() const
{
  try
  {
    ardrone_common::requirePositive("speed_per_tilt_mps", speed_per_tilt_mps);
    ardrone_common::requireNonNegative("velocity_kp", velocity_kp);
    ardrone_common::requireNonNegative("velocity_ki", velocity_ki);
    ardrone_common::requireNonNegative("integral_limit_mps", integral_limit_mps);
    ardrone_common::requireFraction("max_tilt", max_tilt);
    ardrone_common::requireNonNegative("position_kp", position_kp);
    ardrone_common::requireNonNegative("max_correction_mps", max_correction_mps);
    ardrone_common::requireNonNegative("altitude_kp", altitude_kp);
    ardrone_common::requirePositive("vz_max_mps", vz_max_mps);
    ardrone_common::requireFraction("max_climb", max_climb);
    ardrone_common::requireNonNegative("yaw_kp", yaw_kp);
    ardrone_common::requirePositive("yaw_rate_max_rad_s", yaw_rate_max_rad_s);
    ardrone_common::requireFraction("max_turn", max_turn);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string("controller params: ") + e.what());
  }
}

VelocityController::VelocityController(const ControllerParams& params) : params_(params)
{
  params_.validate();
}

void VelocityController::reset()
{
  integral_.setZero();
}

DriveCommand VelocityController::compute(const Eigen::Vector2d& v_des_map_mps, double z_des_m, double yaw_des_rad,
                                         const DroneState& state, double dt_s)
{
  const double c = std::cos(state.yaw_rad);
  const double s = std::sin(state.yaw_rad);
  // map -> heading frame (x forward, y left), where the tilt commands act.
  auto toHeading = [c, s](double x, double y) { return Eigen::Vector2d(c * x + s * y, -s * x + c * y); };
  const Eigen::Vector2d v_des = toHeading(v_des_map_mps.x(), v_des_map_mps.y());
  const Eigen::Vector2d v = toHeading(state.v_map_mps.x(), state.v_map_mps.y());
  const Eigen::Vector2d error = v_des - v;

  if (dt_s > 0.0 && std::isfinite(dt_s) && params_.velocity_ki > 0.0)
  {
    integral_ += error * dt_s;
    const double cap = params_.integral_limit_mps / params_.velocity_ki;
    integral_.x() = clampAbs(integral_.x(), cap);
    integral_.y() = clampAbs(integral_.y(), cap);
  }
  const Eigen::Vector2d tilt =
      (v_des + params_.velocity_kp * error + params_.velocity_ki * integral_) / params_.speed_per_tilt_mps;

  DriveCommand cmd;
  cmd.hover = false;
  cmd.tilt_forward = clampAbs(tilt.x(), params_.max_tilt);
  cmd.tilt_left = clampAbs(tilt.y(), params_.max_tilt);
  cmd.climb = clampAbs(params_.altitude_kp * (z_des_m - state.p_map_m.z()) / params_.vz_max_mps, params_.max_climb);
  cmd.turn_left =
      clampAbs(params_.yaw_kp * wrapAngle(yaw_des_rad - state.yaw_rad) / params_.yaw_rate_max_rad_s, params_.max_turn);
  return cmd.clamped();
}

}  // namespace ardrone_autopilot
