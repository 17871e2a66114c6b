#include "ardrone_ekf/params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ardrone_ekf
{
namespace
{
void requireFinite(const char* name, double v)
{
  if (!std::isfinite(v))
  {
    std::ostringstream ss;
    ss << name << " must be finite, got " << v;
    throw std::invalid_argument(ss.str());
  }
}

void requirePositive(const char* name, double v)
{
  if (!(v > 0.0) || !std::isfinite(v))
  {
    std::ostringstream ss;
    ss << name << " must be > 0 and finite, got " << v;
    throw std::invalid_argument(ss.str());
  }
}

void requireNonNegative(const char* name, double v)
{
  if (!(v >= 0.0) || !std::isfinite(v))
  {
    std::ostringstream ss;
    ss << name << " must be >= 0 and finite, got " << v;
    throw std::invalid_argument(ss.str());
  }
}

// Gates may be .inf in YAML (no gate), but must be positive.
void requireGate(const char* name, double v)
{
  if (!(v > 0.0))
  {
    std::ostringstream ss;
    ss << name << " must be > 0 (sigmas; use .inf for no gate), got " << v;
    throw std::invalid_argument(ss.str());
  }
}

void requireFrame(const char* name, const std::string& frame)
{
  if (frame.empty() || frame.front() == '/' || frame.find(' ') != std::string::npos)
  {
    throw std::invalid_argument(std::string(name) + " must be a tf frame id without leading '/' or spaces, got '" +
                                frame + "'");
  }
}
}  // namespace

void EkfParams::validate() const
{
  for (double v : initial_pose)
  {
    requireFinite("initial_pose", v);
  }
  requirePositive("initial_sigma_xy_m", initial_sigma_xy_m);
  requirePositive("initial_sigma_z_m", initial_sigma_z_m);
  requirePositive("initial_sigma_velocity_mps", initial_sigma_velocity_mps);
  requirePositive("initial_sigma_accel_mps2", initial_sigma_accel_mps2);
  requirePositive("initial_sigma_tilt_rad", initial_sigma_tilt_rad);
  requirePositive("initial_sigma_yaw_rad", initial_sigma_yaw_rad);
  requirePositive("initial_sigma_surface_m", initial_sigma_surface_m);
  requirePositive("jerk_noise_xy_mps3", jerk_noise_xy_mps3);
  requirePositive("jerk_noise_z_mps3", jerk_noise_z_mps3);
  requirePositive("gyro_noise_radps", gyro_noise_radps);
  requireNonNegative("yaw_offset_drift_radps", yaw_offset_drift_radps);
  requireNonNegative("yaw_drift_rate_sigma_radps", yaw_drift_rate_sigma_radps);
  requirePositive("yaw_drift_correlation_s", yaw_drift_correlation_s);
  requireNonNegative("surface_drift_mps", surface_drift_mps);
  requirePositive("velocity_sigma_mps", velocity_sigma_mps);
  requireNonNegative("velocity_xy_correlation_s", velocity_xy_correlation_s);
  requirePositive("tilt_sigma_rad", tilt_sigma_rad);
  requirePositive("imu_yaw_sigma_rad", imu_yaw_sigma_rad);
  requirePositive("accel_sigma_mps2", accel_sigma_mps2);
  requirePositive("sonar_sigma_m", sonar_sigma_m);
  requirePositive("pose_sigma_xy_m", pose_sigma_xy_m);
  requirePositive("pose_sigma_yaw_rad", pose_sigma_yaw_rad);
  requirePositive("unused_variance", unused_variance);
  if (velocity_frame != "heading" && velocity_frame != "body")
  {
    throw std::invalid_argument("velocity_frame must be 'heading' or 'body', got '" + velocity_frame + "'");
  }
  requireGate("gate_velocity_sigma", gate_velocity_sigma);
  requireGate("gate_attitude_sigma", gate_attitude_sigma);
  requireGate("gate_accel_sigma", gate_accel_sigma);
  requireGate("gate_sonar_sigma", gate_sonar_sigma);
  requireGate("gate_pose_sigma", gate_pose_sigma);
  requirePositive("gate_recovery_s", gate_recovery_s);
  if (!(pose_recovery_fixes >= 0.0 && pose_recovery_fixes <= 20.0) ||
      pose_recovery_fixes != std::floor(pose_recovery_fixes))
  {
    std::ostringstream ss;
    ss << "pose_recovery_fixes must be a whole number from 0 (never) to 20, got " << pose_recovery_fixes;
    throw std::invalid_argument(ss.str());
  }
  requirePositive("pose_recovery_spread_m", pose_recovery_spread_m);
  requirePositive("pose_recovery_spread_yaw_rad", pose_recovery_spread_yaw_rad);
  requirePositive("sonar_step_min_m", sonar_step_min_m);
  for (double v : sonar_mount_xyz_m)
  {
    requireFinite("sonar_mount_xyz_m", v);
  }
  double norm_sq = 0.0;
  for (double v : sonar_mount_xyzw)
  {
    requireFinite("sonar_mount_xyzw", v);
    norm_sq += v * v;
  }
  if (std::abs(std::sqrt(norm_sq) - 1.0) > 1e-3)
  {
    std::ostringstream ss;
    ss << "sonar_mount_xyzw must be a unit quaternion, its norm is " << std::sqrt(norm_sq);
    throw std::invalid_argument(ss.str());
  }
  if (!(sonar_max_tilt_rad > 0.0 && sonar_max_tilt_rad < 1.5))
  {
    std::ostringstream ss;
    ss << "sonar_max_tilt_rad must be in (0, 1.5) rad, got " << sonar_max_tilt_rad;
    throw std::invalid_argument(ss.str());
  }
  requirePositive("history_length_s", history_length_s);
  if (history_length_s > 60.0)
  {
    std::ostringstream ss;
    ss << "history_length_s must be <= 60 s (memory grows with it), got " << history_length_s;
    throw std::invalid_argument(ss.str());
  }
  requirePositive("max_gap_s", max_gap_s);
  requirePositive("gravity_mps2", gravity_mps2);
}

void NodeParams::validate() const
{
  requireFrame("map_frame", map_frame);
  requireFrame("odom_frame", odom_frame);
  requireFrame("base_frame", base_frame);
  if (map_frame == odom_frame || odom_frame == base_frame || map_frame == base_frame)
  {
    throw std::invalid_argument("map_frame, odom_frame and base_frame must differ, got '" + map_frame + "', '" +
                                odom_frame + "', '" + base_frame + "'");
  }
  requireNonNegative("publish_rate_hz", publish_rate_hz);
  if (publish_rate_hz > 1000.0)
  {
    std::ostringstream ss;
    ss << "publish_rate_hz must be <= 1000 Hz (0 = at the velocity rate), got " << publish_rate_hz;
    throw std::invalid_argument(ss.str());
  }
  requirePositive("sensor_timeout_s", sensor_timeout_s);
  requirePositive("pose_timeout_s", pose_timeout_s);
  requireNonNegative("sonar_tf_wait_s", sonar_tf_wait_s);
}

}  // namespace ardrone_ekf
