#ifndef ARDRONE_AUTOPILOT_VELOCITY_CONTROLLER_H
#define ARDRONE_AUTOPILOT_VELOCITY_CONTROLLER_H

#include <Eigen/Core>

#include "ardrone_autopilot/command.h"

namespace ardrone_autopilot
{
// The drone as the pose source sees it: position and velocity in map (m, m/s), heading (rad,
// counter-clockwise from map x). stamp_s is the pose's own time stamp.
struct DroneState
{
  double stamp_s = 0.0;
  Eigen::Vector3d p_map_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_map_mps = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;

  bool isFinite() const;
};

// Gains of the velocity-tracking controller. The AR.Drone's roll/pitch signals are tilt
// set-points; at a constant tilt s the drone settles at v = speed_per_tilt_mps * s (the paper's
// eq. 18, v = 0.2967 * s * theta_max, theta_max = euler_angle_max in degrees). The gains are in
// velocity units, so they do not change with euler_angle_max.
struct ControllerParams
{
  double speed_per_tilt_mps = 8.840;  // eq. 18 with theta_max = 0.52 rad (the simulator's, docs/PROTOCOL.md §3.2)
  double velocity_kp = 3.0;           // extra velocity set-point per m/s of velocity error (1)
  double velocity_ki = 0.5;           // extra velocity set-point per m of integrated velocity error (1/s)
  double integral_limit_mps = 0.3;    // cap on |velocity_ki * integral|, m/s
  double max_tilt = 0.25;             // |tilt_forward|, |tilt_left| limit, fraction of euler_angle_max
  double position_kp = 1.2;           // 1/s: correcting velocity per m of position error
  double max_correction_mps = 0.4;    // cap on the correcting velocity
  double altitude_kp = 1.5;           // 1/s: climb rate per m of altitude error
  double vz_max_mps = 0.7;            // the drone's control_vz_max (m/s per unit climb)
  double max_climb = 0.6;             // |climb| limit, fraction
  double yaw_kp = 1.5;                // 1/s: yaw rate per rad of heading error
  double yaw_rate_max_rad_s = 1.745;  // the drone's control_yaw (rad/s per unit turn)
  double max_turn = 0.5;              // |turn_left| limit, fraction

  void validate() const;
};

// Tracks a horizontal velocity set-point v_des (map frame) in the heading frame, where the
// drone's tilt acts: tilt = (v_des + kp (v_des - v) + ki integral(v_des - v)) / speed_per_tilt,
// i.e. eq. 18 inverted as feed-forward plus a PI on the velocity error. Altitude and heading are
// proportional loops on climb rate and yaw rate. Never returns a hover command.
class VelocityController
{
public:
  explicit VelocityController(const ControllerParams& params);

  void reset();
  // v_des_map_mps: wanted horizontal velocity in map; z_des_m, yaw_des_rad: wanted altitude and
  // heading; dt_s: time since the previous call (s, > 0; the integrator skips non-positive dt).
  DriveCommand compute(const Eigen::Vector2d& v_des_map_mps, double z_des_m, double yaw_des_rad,
                       const DroneState& state, double dt_s);

  const ControllerParams& params() const
  {
    return params_;
  }

private:
  ControllerParams params_;
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();
};

// Angle wrapped to (-pi, pi].
double wrapAngle(double angle_rad);

}  // namespace ardrone_autopilot

#endif  // ARDRONE_AUTOPILOT_VELOCITY_CONTROLLER_H
