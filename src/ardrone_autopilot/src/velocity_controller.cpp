#include "ardrone_autopilot/velocity_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ardrone_autopilot
{
namespace
{
double clampAbs(double v, double limit)
{
  return std::max(-limit, std::min(limit, v));
}

void requirePositive(double v, const char* name)
{
  if (!(std::isfinite(v) && v > 0.0))
  {
    throw std::invalid_argument(std::string("controller params: ") + name + " must be a finite number > 0");
  }
}

void requireNonNegative(double v, const char* name)
{
  if (!(std::isfinite(v) && v >= 0.0))
  {
    throw std::invalid_argument(std::string("controller params: ") + name + " must be a finite number >= 0");
  }
}

void requireFraction(double v, const char* name)
{
  if (!(std::isfinite(v) && v > 0.0 && v <= 1.0))
  {
    throw std::invalid_argument(std::string("controller params: ") + name + " must be in (0, 1]");
  }
}
}  // namespace

bool DroneState::isFinite() const
{
  return std::isfinite(stamp_s) && p_map_m.allFinite() && v_map_mps.allFinite() && std::isfinite(yaw_rad);
}

void ControllerParams::validate() const
{
  requirePositive(speed_per_tilt_mps, "speed_per_tilt_mps");
  requireNonNegative(velocity_kp, "velocity_kp");
  requireNonNegative(velocity_ki, "velocity_ki");
  requireNonNegative(integral_limit_mps, "integral_limit_mps");
  requireFraction(max_tilt, "max_tilt");
  requireNonNegative(position_kp, "position_kp");
  requireNonNegative(max_correction_mps, "max_correction_mps");
  requireNonNegative(altitude_kp, "altitude_kp");
  requirePositive(vz_max_mps, "vz_max_mps");
  requireFraction(max_climb, "max_climb");
  requireNonNegative(yaw_kp, "yaw_kp");
  requirePositive(yaw_rate_max_rad_s, "yaw_rate_max_rad_s");
  requireFraction(max_turn, "max_turn");
}

double wrapAngle(double angle_rad)
{
  double a = std::fmod(angle_rad + M_PI, 2.0 * M_PI);
  if (a <= 0.0)
  {
    a += 2.0 * M_PI;
  }
  return a - M_PI;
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
