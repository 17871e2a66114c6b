#ifndef ARDRONE_EKF_PARAMS_H
#define ARDRONE_EKF_PARAMS_H

#include <array>
#include <string>

namespace ardrone_common
{
class ParamSchema;
}

namespace ardrone_ekf
{
// Parameters of the filter core (state of eq. 2, prediction of eq. 3, measurement models, gates,
// history). Every field is also a key of config/ekf.yaml with the same name; declareParams() lists them.
// Noise "densities" are the square roots of white-noise power spectral densities.
struct EkfParams
{
  // Initial pose of base_link in map: x_m, y_m, z_m, yaw_rad (required key; the simulator launch
  // passes the true take-off pose so that map coincides with the world frame).
  std::array<double, 4> initial_pose{{0.0, 0.0, 0.0, 0.0}};
  double initial_sigma_xy_m = 0.01;
  double initial_sigma_z_m = 0.01;
  double initial_sigma_velocity_mps = 0.05;
  double initial_sigma_accel_mps2 = 0.5;
  double initial_sigma_tilt_rad = 0.05;
  double initial_sigma_yaw_rad = 0.01;
  // Standard deviation of the surface height under the drone at start (the floor, z = 0 of map).
  double initial_sigma_surface_m = 0.005;

  // Process noise. Position/velocity/acceleration follow eq. 3 driven by white jerk (m/s^3/sqrt(Hz)).
  // The accelerometer is unreliable (paper, 3.2): acceleration is left loose by a large jerk noise,
  // and the accelerometer measurement gets a large variance (accel_sigma_mps2).
  double jerk_noise_xy_mps3 = 4.0;
  double jerk_noise_z_mps3 = 4.0;
  // Attitude is propagated with the gyro rate; this is the gyro white-noise density (rad/s/sqrt(Hz)).
  double gyro_noise_radps = 0.02;
  // Random walk of the offset between the onboard yaw and the map yaw (rad/sqrt(s)): white onboard yaw
  // drift, added to the correlated drift below.
  double yaw_offset_drift_radps = 0.002;
  // Onboard yaw drift rate (the yaw_offset_rate state): a first-order Gauss-Markov process of this
  // standard deviation (rad/s; 0 = no such drift, the state stays at zero) and correlation time (s).
  double yaw_drift_rate_sigma_radps = 0.0;
  double yaw_drift_correlation_s = 60.0;
  // Random walk of the surface height under the drone (m/sqrt(s)): an uneven floor.
  double surface_drift_mps = 0.0005;

  // Measurement standard deviations used when a message carries no usable covariance
  // (all zeros, or -1 in element 0). A variance at or above unused_variance is "not measured".
  double velocity_sigma_mps = 0.05;
  // Correlation time of the horizontal velocity error (s): the onboard optical-flow estimate is filtered,
  // so its error is not white. Each horizontal velocity variance is inflated by (1 + phi) / (1 - phi),
  // phi = exp(-dt / tau) (about 1 + 2 tau / dt), dt the interval between velocity messages: white noise of
  // the same low-frequency power, so that integrated positions get the right uncertainty. 0 = white.
  double velocity_xy_correlation_s = 0.05;
  // true = that correlated error is carried as two states (velocity_error_x, _y: Gauss-Markov with that
  // correlation time and the message's variance) and the message's horizontal variance is not inflated:
  // the exact model, right at every frequency. false = the white-noise inflation above, right only for
  // the low-frequency power (what the integrated position needs), 1 + 2 tau / dt times too large above.
  bool velocity_error_state = false;
  double tilt_sigma_rad = 0.01;
  double imu_yaw_sigma_rad = 0.01;
  // true = the onboard yaw's variance is the message's (when it carries one); false = always
  // imu_yaw_sigma_rad. The filter carries the onboard yaw's drift in its yaw-offset states, so the
  // measurement noise must be the white part of the error only; a message's yaw variance is the
  // publisher's whole uncertainty of the yaw (drift included), which would count the drift twice. A
  // variance at or above unused_variance still means "not measured" either way.
  bool imu_yaw_sigma_from_message = false;
  // The accelerometer's sigma is also a floor on the variance its messages claim (the paper's
  // unreliable accelerometer; an onboard tilt error makes gravity look like motion).
  double accel_sigma_mps2 = 1.5;
  double sonar_sigma_m = 0.02;
  double pose_sigma_xy_m = 0.05;
  double pose_sigma_yaw_rad = 0.03;
  double unused_variance = 1.0e3;

  // Which measurements are fused.
  bool fuse_tilt = true;        // onboard roll and pitch
  bool fuse_imu_yaw = true;     // onboard yaw (through the yaw-offset state)
  bool fuse_accel = true;       // accelerometer, with the large variance above
  bool fuse_velocity_z = true;  // vertical component of /ardrone/velocity
  bool fuse_pose = true;        // absolute fixes (/localizer/pose); false = dead reckoning only
  // Let the velocity and accelerometer updates correct the heading (yaw, yaw offset, drift rate).
  // Without fixes the heading is unobservable from them (turning the whole track turns velocity and
  // acceleration alike), and an EKF linearised at successive estimates still draws spurious heading
  // information from them: over ten 8-shape rounds of dead reckoning its yaw sigma stalled at 0.05 rad
  // while the error reached 0.4 rad. false = those updates measure the motion in the frame of the
  // estimated yaw (no yaw column in their models; the heading states are not corrected by them) and the
  // yaw error turns the displacement in the prediction (position-yaw terms of F). The former consider
  // states (a yaw column, zero gain rows) still drew the spurious information into the position through
  // the position-yaw covariance.
  bool heading_from_motion = false;
  // Frame of the velocity measurement: "heading" (horizontal body frame: x forward, y left, rotated by
  // yaw only, as the AR.Drone reports it) or "body" (base_link, rotated by the full attitude).
  std::string velocity_frame = "heading";

  // Mahalanobis gates, in sigmas: a measurement with innovation' S^-1 innovation > gate^2 is rejected.
  double gate_velocity_sigma = 6.0;
  double gate_attitude_sigma = 6.0;
  double gate_accel_sigma = 6.0;
  double gate_sonar_sigma = 5.0;
  double gate_pose_sigma = 5.0;
  // A sensor input (imu, accel, velocity, sonar) rejected continuously for this long means the filter,
  // not the sensor, is off: its measurements are then fused without the gate until one passes it (s).
  // Fixes bypass their gate only through pose recovery below.
  double gate_recovery_s = 0.5;
  // Pose recovery: this many consecutive fixes rejected by their gate whose innovations (fix minus
  // filter, at each fix's stamp) agree within pose_recovery_spread_m / pose_recovery_spread_yaw_rad
  // mean the filter, not the localizer, is off (a wrong initial pose, a long drift): the filter is
  // re-anchored on the last of them (its x, y, yaw released and the fix fused). A whole number; 0 = never.
  double pose_recovery_fixes = 3.0;
  double pose_recovery_spread_m = 0.3;
  double pose_recovery_spread_yaw_rad = 0.15;

  // Sonar. A sonar innovation beyond its gate and at least sonar_step_min_m is a change of the surface
  // under the drone (a box), not of altitude: the surface-height state steps instead of z.
  double sonar_step_min_m = 0.08;
  // After a step, snap the surface back to the floor (z = 0 of map) when the reading agrees with it.
  bool sonar_floor_snap = true;
  // Sonar mount in base_link (fallback when tf has no base_link -> sonar frame): translation and
  // rotation (quaternion x y z w); the beam runs along +x of the sonar frame (sensor_msgs/Range).
  std::array<double, 3> sonar_mount_xyz_m{{0.0, 0.0, -0.03}};
  std::array<double, 4> sonar_mount_xyzw{{0.0, 0.7071067811865476, 0.0, 0.7071067811865476}};
  // Readings whose beam is tilted further than this from the vertical are dropped.
  double sonar_max_tilt_rad = 0.6;
  // Half angle of the sonar's cone (rad). The first echo comes from the part of the cone nearest the
  // vertical, so the range is the height over cos(max(0, tilt - half angle)); 0 = a pencil beam.
  double sonar_cone_half_angle_rad = 0.0;

  // History kept for late measurements (state, covariance and measurements), seconds.
  double history_length_s = 2.0;
  // A sensor stamp earlier than the newest by more than history_length_s resets the filter.
  bool reset_on_time_jump = true;
  // A gap between measurements longer than this is not predicted through: the filter coasts
  // (velocity and acceleration reset to zero with their initial uncertainty, position inflated).
  double max_gap_s = 1.0;
  double gravity_mps2 = 9.80665;

  // Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

// Parameters of the ROS node (no ROS types: the config test validates them without a roscore).
struct NodeParams
{
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  // Odometry and tf are published after every velocity message when 0, else at this rate (Hz).
  double publish_rate_hz = 0.0;
  bool publish_tf = true;
  // false = do not subscribe to /localizer/pose (dead reckoning only).
  bool localization = true;
  // An input silent for longer than this is reported stale on /diagnostics (s).
  double sensor_timeout_s = 0.5;
  // Fixes are occasional: no fix for this long is reported as a warning (s).
  double pose_timeout_s = 5.0;
  // How long to retry the tf lookup of the sonar mount before settling on the fallback (s).
  double sonar_tf_wait_s = 2.0;

  void validate() const;
};

// Declares every field of p as a key of config/ekf.yaml (the same name), with its unit, range and meaning; the
// in-class values are the defaults. validate() checks these ranges and the rules that involve several fields.
void declareParams(ardrone_common::ParamSchema& schema, EkfParams& p);
void declareParams(ardrone_common::ParamSchema& schema, NodeParams& p);

}  // namespace ardrone_ekf

#endif  // ARDRONE_EKF_PARAMS_H
