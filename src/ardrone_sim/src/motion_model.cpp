#include "ardrone_sim/motion_model.h"

#include <algorithm>
#include <cmath>

#include "ardrone_common/angles.h"
#include "validation.h"
#include "visual_map/camera_model.h"

namespace ardrone_sim
{
namespace
{
constexpr double kRadToDeg = 180.0 / M_PI;
// Tilt above which tan() is not used any more (the firmware never tilts that far).
constexpr double kMaxTiltRad = 1.2;

Eigen::Matrix2d yawRotation(double yaw)
{
  Eigen::Matrix2d R;
  R << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
  return R;
}
}  // namespace

const char* toString(FlightState state)
{
  switch (state)
  {
    case FlightState::kLanded:
      return "landed";
    case FlightState::kTakingOff:
      return "taking off";
    case FlightState::kHovering:
      return "hovering";
    case FlightState::kFlying:
      return "flying";
    case FlightState::kLanding:
      return "landing";
    case FlightState::kEmergency:
      return "emergency";
  }
  return "unknown";
}

uint16_t ctrlStateMajor(FlightState state)
{
  switch (state)
  {
    case FlightState::kLanded:
      return 2;
    case FlightState::kTakingOff:
      return 6;
    case FlightState::kHovering:
      return 4;
    case FlightState::kFlying:
      return 3;
    case FlightState::kLanding:
      return 8;
    case FlightState::kEmergency:
      return 0;
  }
  return 0;
}

bool motorsOn(FlightState state)
{
  return state == FlightState::kTakingOff || state == FlightState::kHovering || state == FlightState::kFlying ||
         state == FlightState::kLanding;
}

void MotionParams::validate() const
{
  using detail::requirePositive;
  const std::string w = "MotionParams";
  requirePositive(w, "mass_kg", mass_kg);
  for (int i = 0; i < 3; ++i)
  {
    requirePositive(w, "dimensions_m[" + std::to_string(i) + "]", dimensions_m[i]);
    requirePositive(w, "inertia_kgm2[" + std::to_string(i) + "]", inertia_kgm2[i]);
  }
  requirePositive(w, "drag_coefficient_nspm", drag_coefficient_nspm);
  requirePositive(w, "rotational_drag_factor", rotational_drag_factor);
  requirePositive(w, "p_theta_rad_per_mps", p_theta_rad_per_mps);
  requirePositive(w, "velocity_gain_mps_per_deg", velocity_gain_mps_per_deg);
  detail::requireRange(w, "euler_angle_max_rad", euler_angle_max_rad, 1e-3, 0.9, "must be in [0.001, 0.9] rad");
  requirePositive(w, "control_vz_max_mps", control_vz_max_mps);
  requirePositive(w, "control_yaw_radps", control_yaw_radps);
  detail::requireNonNegative(w, "altitude_min_m", altitude_min_m);
  requirePositive(w, "altitude_max_m", altitude_max_m);
  if (altitude_max_m <= altitude_min_m)
  {
    detail::fail(w, "altitude_max_m", altitude_max_m, "must be > altitude_min_m");
  }
  requirePositive(w, "takeoff_altitude_m", takeoff_altitude_m);
  if (takeoff_altitude_m > altitude_max_m || takeoff_altitude_m <= landedHeight())
  {
    detail::fail(w, "takeoff_altitude_m", takeoff_altitude_m,
                 "must be above the landed height dimensions_m.z / 2 and at most altitude_max_m");
  }
  requirePositive(w, "takeoff_climb_rate_mps", takeoff_climb_rate_mps);
  requirePositive(w, "landing_descent_rate_mps", landing_descent_rate_mps);
  requirePositive(w, "vertical_accel_max_mps2", vertical_accel_max_mps2);
  requirePositive(w, "battery_flight_time_s", battery_flight_time_s);
  detail::requireRange(w, "battery_initial_percent", battery_initial_percent, 0.0, 100.0, "must be in [0, 100]");
  detail::requireRange(w, "battery_low_percent", battery_low_percent, 0.0, 100.0, "must be in [0, 100]");
  requirePositive(w, "battery_empty_voltage_v", battery_empty_voltage_v);
  if (battery_full_voltage_v <= battery_empty_voltage_v)
  {
    detail::fail(w, "battery_full_voltage_v", battery_full_voltage_v, "must be > battery_empty_voltage_v");
  }
  // The horizontal dynamics are integrated with the 5 ms step: keep the time constant above it.
  if (velocityTimeConstant() < 0.02)
  {
    detail::fail(w, "drag_coefficient_nspm", drag_coefficient_nspm,
                 "mass_kg / drag_coefficient_nspm must be >= 0.02 s");
  }
}

double MotionParams::steadyVelocity(double s) const
{
  return velocity_gain_mps_per_deg * s * euler_angle_max_rad * kRadToDeg;
}

bool DroneState::airborne() const
{
  return motorsOn(flight_state) || (flight_state == FlightState::kEmergency && velocity_mps.norm() > 0.0);
}

Eigen::Matrix3d DroneState::rotation() const
{
  return visual_map::rotationFromRpy(roll_rad, pitch_rad, yaw_rad);
}

Eigen::Isometry3d DroneState::pose() const
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation();
  T.translation() = position_m;
  return T;
}

Eigen::Vector3d DroneState::bodyVelocity() const
{
  return rotation().transpose() * velocity_mps;
}

Eigen::Vector3d DroneState::headingVelocity() const
{
  const Eigen::Vector2d v = yawRotation(yaw_rad).transpose() * velocity_mps.head<2>();
  return Eigen::Vector3d(v.x(), v.y(), velocity_mps.z());
}

MotionModel::MotionModel(const MotionParams& params, double x_m, double y_m, double surface_z_m, double yaw_rad)
    : params_(params)
{
  params_.validate();
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(surface_z_m) || !std::isfinite(yaw_rad))
  {
    throw std::invalid_argument("MotionModel: the initial pose must be finite");
  }
  state_.position_m = Eigen::Vector3d(x_m, y_m, surface_z_m + params_.landedHeight());
  state_.yaw_rad = ardrone_common::wrapAngle(yaw_rad);
  state_.ground_height_m = surface_z_m;
  state_.battery_percent = params_.battery_initial_percent;
  state_.battery_low = state_.battery_percent <= params_.battery_low_percent;
  const double frac = state_.battery_percent / 100.0;
  state_.battery_voltage_v =
      params_.battery_empty_voltage_v + frac * (params_.battery_full_voltage_v - params_.battery_empty_voltage_v);
}

void MotionModel::setParams(const MotionParams& params)
{
  params.validate();
  params_ = params;
}

bool MotionModel::takeoff()
{
  if (state_.flight_state != FlightState::kLanded || state_.battery_low)
  {
    return false;
  }
  state_.flight_state = FlightState::kTakingOff;
  return true;
}

bool MotionModel::land()
{
  const FlightState s = state_.flight_state;
  if (s == FlightState::kTakingOff || s == FlightState::kHovering || s == FlightState::kFlying)
  {
    state_.flight_state = FlightState::kLanding;
    return true;
  }
  return false;
}

bool MotionModel::toggleEmergency()
{
  if (state_.flight_state != FlightState::kEmergency)
  {
    state_.flight_state = FlightState::kEmergency;
    return true;
  }
  const double rest_z = state_.ground_height_m + params_.landedHeight();
  if (state_.position_m.z() > rest_z + 1e-9 || model_velocity_mps_.norm() > 0.0)
  {
    return false;  // still falling: the firmware recovers only on the ground
  }
  state_.flight_state = FlightState::kLanded;
  return true;
}

void MotionModel::step(double dt_s, const PilotCommand& command, const Eigen::Vector3d& disturbance_mps,
                       double ground_height_m)
{
  const MotionParams& p = params_;
  DroneState& s = state_;
  const PilotCommand cmd = sanitizeCommand(command).command;
  const Eigen::Vector3d v_true_prev = s.velocity_mps;
  s.time_s += dt_s;
  s.ground_height_m = std::isfinite(ground_height_m) ? ground_height_m : s.ground_height_m;
  const double rest_z = s.ground_height_m + p.landedHeight();

  if (motorsOn(s.flight_state))
  {
    s.battery_percent = std::max(0.0, s.battery_percent - 100.0 * dt_s / p.battery_flight_time_s);
    if (s.battery_percent <= 0.0 && s.flight_state != FlightState::kLanding)
    {
      s.flight_state = FlightState::kLanding;  // the firmware lands on an empty battery
    }
  }
  s.battery_low = s.battery_percent <= p.battery_low_percent;
  s.battery_voltage_v =
      p.battery_empty_voltage_v + s.battery_percent / 100.0 * (p.battery_full_voltage_v - p.battery_empty_voltage_v);

  if (s.flight_state == FlightState::kLanded)
  {
    model_velocity_mps_.setZero();
    s.velocity_mps.setZero();
    s.acceleration_mps2.setZero();
    s.yaw_rate_radps = 0.0;
    s.position_m.z() = rest_z;
    s.target_velocity_mps.setZero();
    s.target_yaw_rate_radps = 0.0;
    s.hover_mode = true;
    updateAttitude(dt_s);
    return;
  }

  // Targets in the heading frame.
  Eigen::Vector3d v_target = Eigen::Vector3d::Zero();
  double yaw_rate_target = 0.0;
  double tilt_cmd_rad = 0.0;
  const double height = s.position_m.z() - s.ground_height_m;
  // Altitude set-points (take-off altitude, altitude limits): the climb or descent command is
  // released once the remaining distance equals what the first-order velocity response still
  // travels (v tau), so the set-point is reached without overshoot.
  const double tau_z = p.velocityTimeConstant();
  const double vz = model_velocity_mps_.z();
  const double h_min = p.altitude_min_m + p.landedHeight();
  switch (s.flight_state)
  {
    case FlightState::kTakingOff:
      v_target.z() = p.takeoff_altitude_m - height > std::max(0.0, vz) * tau_z ? p.takeoff_climb_rate_mps : 0.0;
      s.hover_mode = true;
      break;
    case FlightState::kLanding:
      v_target.z() = -p.landing_descent_rate_mps;
      s.hover_mode = true;
      break;
    case FlightState::kHovering:
    case FlightState::kFlying:
      s.flight_state = cmd.hover ? FlightState::kHovering : FlightState::kFlying;
      s.hover_mode = cmd.hover;
      if (!cmd.hover)
      {
        v_target.x() = p.steadyVelocity(cmd.forward);
        v_target.y() = p.steadyVelocity(cmd.left);
        v_target.z() = cmd.up * p.control_vz_max_mps;
        yaw_rate_target = cmd.yaw_left * p.control_yaw_radps;
        tilt_cmd_rad = std::min(1.0, std::hypot(cmd.forward, cmd.left)) * p.euler_angle_max_rad;
      }
      if (v_target.z() > 0.0 && p.altitude_max_m - height <= std::max(0.0, vz) * tau_z)
      {
        v_target.z() = 0.0;
      }
      if (v_target.z() < 0.0 && height - h_min <= std::max(0.0, -vz) * tau_z)
      {
        v_target.z() = 0.0;
      }
      break;
    case FlightState::kLanded:
    case FlightState::kEmergency:
      break;
  }
  s.target_velocity_mps = v_target;
  s.target_yaw_rate_radps = yaw_rate_target;

  const double tau_v = p.velocityTimeConstant();
  const double tau_r = p.yawTimeConstant();
  const double decay_r = std::exp(-dt_s / tau_r);
  if (s.flight_state == FlightState::kEmergency)
  {
    // Motors cut: drag and gravity only, m dv/dt = -D_b v + m g.
    const double decay_v = std::exp(-dt_s / tau_v);
    model_velocity_mps_.head<2>() *= decay_v;
    const double vz_inf = -kGravityMps2 * tau_v;
    model_velocity_mps_.z() = vz_inf + (model_velocity_mps_.z() - vz_inf) * decay_v;
    s.yaw_rate_radps *= decay_r;
  }
  else
  {
    // Horizontal: m dv/dt = D_b (v_target - v), limited to the acceleration the tilt can give.
    const Eigen::Vector2d v_target_world = yawRotation(s.yaw_rad) * v_target.head<2>();
    Eigen::Vector2d accel = (v_target_world - model_velocity_mps_.head<2>()) / tau_v;
    const double tilt_avail =
        std::min(kMaxTiltRad, std::max(tilt_cmd_rad, p.p_theta_rad_per_mps * model_velocity_mps_.head<2>().norm()));
    const double accel_limit = kGravityMps2 * std::tan(tilt_avail);
    const double accel_norm = accel.norm();
    if (accel_norm > accel_limit)
    {
      accel *= accel_limit / accel_norm;
    }
    model_velocity_mps_.head<2>() += accel * dt_s;
    // Vertical: thrust m g + D_b v_z,target against gravity and drag.
    const double accel_z = std::clamp((v_target.z() - model_velocity_mps_.z()) / tau_v, -p.vertical_accel_max_mps2,
                                      p.vertical_accel_max_mps2);
    model_velocity_mps_.z() += accel_z * dt_s;
    // Holding still: once the residual motion is below 1 mm/s the hover is exact again (the
    // firmware's position hold; the paper's model hovers perfectly without noise).
    if (v_target.isZero(0.0) && yaw_rate_target == 0.0 && model_velocity_mps_.norm() < 1e-3)
    {
      model_velocity_mps_.setZero();
    }
    // Yaw: I_zz dr/dt = D_r (r_target - r), integrated exactly (tau_r is ~1 ms).
    const double r0 = s.yaw_rate_radps;
    s.yaw_rate_radps = yaw_rate_target + (r0 - yaw_rate_target) * decay_r;
    s.yaw_rad = ardrone_common::wrapAngle(s.yaw_rad + yaw_rate_target * dt_s +
                                          (r0 - yaw_rate_target) * tau_r * (1.0 - decay_r));
  }

  Eigen::Vector3d v_true = model_velocity_mps_;
  if (motorsOn(s.flight_state) && disturbance_mps.allFinite())
  {
    v_true += disturbance_mps;
  }
  s.position_m += 0.5 * (v_true_prev + v_true) * dt_s;
  if (s.position_m.z() <= rest_z)
  {
    s.position_m.z() = rest_z;
    if (s.flight_state == FlightState::kLanding || s.flight_state == FlightState::kEmergency)
    {
      if (s.flight_state == FlightState::kLanding)
      {
        s.flight_state = FlightState::kLanded;
      }
      model_velocity_mps_.setZero();
      v_true.setZero();
      s.yaw_rate_radps = 0.0;
    }
    else if (v_true.z() < 0.0)
    {
      model_velocity_mps_.z() = std::max(0.0, model_velocity_mps_.z());
      v_true.z() = 0.0;
    }
  }
  if (s.flight_state == FlightState::kTakingOff && s.position_m.z() - s.ground_height_m >= p.takeoff_altitude_m - 0.01)
  {
    s.flight_state = FlightState::kHovering;
  }
  s.velocity_mps = v_true;
  s.acceleration_mps2 = (v_true - v_true_prev) / dt_s;
  updateAttitude(dt_s);
}

void MotionModel::updateAttitude(double dt_s)
{
  DroneState& s = state_;
  const double roll_prev = s.roll_rad;
  const double pitch_prev = s.pitch_rad;
  if (s.flight_state == FlightState::kLanded)
  {
    s.roll_rad = 0.0;
    s.pitch_rad = 0.0;
  }
  else
  {
    // Angle of attack: the body tilts with the horizontal motion (P_theta).
    const Eigen::Vector3d v_h = s.headingVelocity();
    s.pitch_rad = params_.p_theta_rad_per_mps * v_h.x();
    s.roll_rad = -params_.p_theta_rad_per_mps * v_h.y();
  }
  // Body rates from the Euler-angle rates (ZYX).
  const double droll = (s.roll_rad - roll_prev) / dt_s;
  const double dpitch = (s.pitch_rad - pitch_prev) / dt_s;
  const double dyaw = s.yaw_rate_radps;
  const double sr = std::sin(s.roll_rad);
  const double cr = std::cos(s.roll_rad);
  const double sp = std::sin(s.pitch_rad);
  const double cp = std::cos(s.pitch_rad);
  s.angular_velocity_radps =
      Eigen::Vector3d(droll - sp * dyaw, cr * dpitch + sr * cp * dyaw, -sr * dpitch + cr * cp * dyaw);
}

}  // namespace ardrone_sim
