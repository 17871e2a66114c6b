#ifndef ARDRONE_EKF_STATE_H
#define ARDRONE_EKF_STATE_H

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ardrone_common/angles.h"

namespace ardrone_ekf
{
// The state of eq. 2, x = [p v a q], all in map (REP-103, z up), plus three states this suite adds:
// - yaw_offset: onboard yaw minus map yaw. The onboard yaw has an arbitrary origin and drifts; the
//   localizer's fixes correct the map yaw, the onboard yaw keeps yaw + offset.
// - surface: height of the surface under the drone in map (0 over the floor, the box top over a box).
//   The sonar measures z - surface, so a box under the drone steps the surface, not z.
// - yaw_offset_rate: rate of change of yaw_offset (rad/s), the onboard yaw's drift rate: a first-order
//   Gauss-Markov process (EkfParams::yaw_drift_rate_sigma_radps, yaw_drift_correlation_s), so that the
//   yaw uncertainty grows as the onboard yaw's error does: ~ sigma t for t << tau, a random walk of
//   sigma sqrt(2 tau) for t >> tau.
// - velocity_error_x, _y: the horizontal error of the onboard velocity (in the frame it is reported in), a
//   first-order Gauss-Markov process of correlation time EkfParams::velocity_xy_correlation_s and the
//   message's variance, when EkfParams::velocity_error_state is set (otherwise unused, held at zero).
// Attitude q is roll, pitch, yaw (rad, Z-Y-X Euler angles of base_link in map).
enum StateIndex : int
{
  kPx = 0,
  kPy,
  kPz,
  kVx,
  kVy,
  kVz,
  kAx,
  kAy,
  kAz,
  kRoll,
  kPitch,
  kYaw,
  kYawOffset,
  kSurface,
  kYawOffsetRate,
  kVelErrX,  // velocity_error_x, _y: the onboard velocity's correlated error (heading frame), see below
  kVelErrY,
  kStateSize
};

using StateVector = Eigen::Matrix<double, kStateSize, 1>;
using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;

// The filter at one instant: estimate, covariance, and the inputs the prediction needs.
struct FilterState
{
  double stamp_s = 0.0;
  StateVector x = StateVector::Zero();
  StateMatrix P = StateMatrix::Identity();
  // Latest gyro rate in base_link (rad/s), held between IMU messages; drives the attitude prediction.
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  // The yaw offset is set from the first onboard yaw after a start, reset or set_pose.
  bool yaw_offset_initialized = false;
  // Per sensor input (imu, accel, velocity, sonar): stamp of the first of the current run of gate
  // rejections, or a negative value when the last one passed.
  std::array<double, 4> rejected_since_s{{-1.0, -1.0, -1.0, -1.0}};
  // Stamp of the last velocity measurement (negative: none yet), for its correlation correction.
  double last_velocity_stamp_s = -1.0;
  // Variance of the horizontal velocity error of the latest velocity message (m^2/s^2; negative: none
  // yet, velocity_sigma_mps), the stationary variance of the velocity_error states.
  double velocity_error_var = -1.0;

  Eigen::Vector3d position() const
  {
    return x.segment<3>(kPx);
  }
  Eigen::Vector3d velocity() const
  {
    return x.segment<3>(kVx);
  }
  Eigen::Vector3d rpy() const
  {
    return x.segment<3>(kRoll);
  }
  // Orientation of base_link in map.
  Eigen::Quaterniond orientation() const;
  // Forgets what the filter knew of state i: no covariance with any other state, variance `variance`.
  void release(int i, double variance);
};

// Wraps an angle to (-pi, pi].
using ardrone_common::wrapAngle;

// Rotation of base_link in map from Z-Y-X Euler angles: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationFromRpy(double roll_rad, double pitch_rad, double yaw_rad);

// Derivatives of rotationFromRpy() with respect to roll, pitch and yaw.
void rotationDerivatives(double roll_rad, double pitch_rad, double yaw_rad, Eigen::Matrix3d* d_roll,
                         Eigen::Matrix3d* d_pitch, Eigen::Matrix3d* d_yaw);

// Z-Y-X Euler angles (roll, pitch, yaw) of a unit quaternion.
Eigen::Vector3d rpyFromQuaternion(const Eigen::Quaterniond& q);

}  // namespace ardrone_ekf

#endif  // ARDRONE_EKF_STATE_H
