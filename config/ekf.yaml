# Parameters of ardrone_ekf_node (the EKF of Dijkshoorn & Visser 2011, section 3.2), loaded into the node's
# private namespace by launch/include/ekf.launch. Every key is optional except initial_pose; the value
# written here is the default. Unknown keys are reported with a warning; a mistyped key stops the node.
#
# State (map frame, REP-103): position, velocity, acceleration, attitude (roll, pitch, yaw), as in eq. 2,
# plus yaw_offset (onboard yaw minus map yaw: the onboard yaw has an arbitrary origin and drifts) and
# surface (height of what is under the drone: 0 over the floor, the box top over a box).

# ---- Frames and output ---------------------------------------------------------------------------------
# The fixed frame of the localizer's fixes and of the odometry (REP-105). Default: map.
map_frame: map
# The continuous, drifting dead-reckoning frame; odom -> base_link never jumps, map -> odom takes the
# corrections. Default: odom.
odom_frame: odom
# The drone's body frame (child of the odometry). Default: base_link.
base_frame: base_link
# Rate (Hz) of /ardrone_ekf/odometry and tf. 0 = after every /ardrone/velocity message (200 Hz on the
# drone and the simulator). Default: 0.
publish_rate_hz: 0.0
# Broadcast tf map -> odom -> base_link. Default: true.
publish_tf: true
# Subscribe to /localizer/pose. false = dead reckoning only (the launch argument `localization` sets it).
# Default: true.
localization: true

# ---- Diagnostics ---------------------------------------------------------------------------------------
# An input (imu, velocity, sonar) silent for longer than this is reported stale on /diagnostics (s).
# Default: 0.5.
sensor_timeout_s: 0.5
# No localizer fix for this long is reported as a warning (s). Default: 5.0.
pose_timeout_s: 5.0
# How long to retry the tf lookup base_link -> sonar frame before using sonar_mount_* below (s).
# Default: 2.0.
sonar_tf_wait_s: 2.0

# ---- Initial state --------------------------------------------------------------------------------------
# Pose of base_link in map at start and after ~reset: [x (m), y (m), z (m), yaw (rad)]. REQUIRED. The
# simulator launch passes the true take-off pose, so that map coincides with the world frame.
initial_pose: [0.0, 0.0, 0.0, 0.0]
# Initial standard deviations: horizontal position (m, default 0.01), altitude (m, default 0.01), each
# velocity component (m/s, default 0.05), each acceleration component (m/s^2, default 0.5), roll and
# pitch (rad, default 0.05), yaw (rad, default 0.01), surface height under the drone (m, default 0.005).
initial_sigma_xy_m: 0.01
initial_sigma_z_m: 0.01
initial_sigma_velocity_mps: 0.05
initial_sigma_accel_mps2: 0.5
initial_sigma_tilt_rad: 0.05
initial_sigma_yaw_rad: 0.01
initial_sigma_surface_m: 0.005

# ---- Process noise (prediction, eq. 3) -----------------------------------------------------------------
# p_t = p_t-1 + v dt + a dt^2 / 2 and v_t = v_t-1 + a dt, driven by white jerk of this density
# (m/s^3/sqrt(Hz)), horizontal and vertical. Large values leave the acceleration loose, which is how the
# paper treats the unreliable accelerometer ("a large uncertainty in Q"). Defaults: 4.0, 4.0.
jerk_noise_xy_mps3: 4.0
jerk_noise_z_mps3: 4.0
# Attitude is propagated with the gyro rate; white-noise density of the gyro (rad/s/sqrt(Hz)).
# Default: 0.02.
gyro_noise_radps: 0.02
# Onboard yaw drift. The onboard yaw is the drone's integrated gyro; its error is the integral of a
# slowly varying rate error (a gyro bias). The filter models the offset of the onboard yaw to the map
# yaw as the integral of a first-order Gauss-Markov rate (state yaw_offset_rate) of standard deviation
# yaw_drift_rate_sigma_radps (rad/s; 0 = off) and correlation time yaw_drift_correlation_s (s), plus
# a white random walk of yaw_offset_drift_radps (rad/sqrt(s)). The variance of the offset after t
# seconds without a fix is then 2 sigma^2 tau^2 (t / tau - 1 + exp(-t / tau)) + q^2 t: about (sigma t)^2
# over short stretches and a random walk of sigma sqrt(2 tau) rad/sqrt(s) over long ones. A pure random
# walk (the former model, 0.002 rad/sqrt(s)) is 2.7 times too small after ten rounds of the simulator
# and too large over the first seconds. Values: fitted by calibrate_ekf on the default simulator (whose
# noise.yaw_drift has rate_sigma_radps 0.0005, correlation_s 60; see the README for a real drone).
# Defaults: 0.0 (off), 60.0, 0.002.
yaw_drift_rate_sigma_radps: 0.00053
yaw_drift_correlation_s: 55.0
yaw_offset_drift_radps: 0.0
# Random walk of the surface height under the drone (m/sqrt(s)): an uneven floor. Default: 0.0005.
surface_drift_mps: 0.0005

# ---- Measurement noise ---------------------------------------------------------------------------------
# Standard deviations used when a message has no usable covariance (all zeros, or -1 in element 0; zero
# variances are also replaced): body velocity (m/s, default 0.05), roll and pitch (rad, default 0.01),
# onboard yaw (rad, default 0.01), accelerometer (m/s^2, default 1.5: large, the paper finds it
# unreliable; this is also a floor on the variance the messages claim, since a tilt error of a few mrad
# alone makes gravity look like 0.05 m/s^2 of acceleration), sonar range (m, default 0.02;
# sensor_msgs/Range has no covariance, so always this), fix x and y (m, default 0.05), fix yaw (rad,
# default 0.03).
# Fitted by calibrate_ekf on the default simulator (a 20000 s hover; README "Noise parameters"):
# velocity_sigma_mps 0.0381 (per-axis error, only used when /ardrone/velocity carries no covariance; the
# simulator's own messages say 0.0386), velocity_xy_correlation_s 0.0500, sonar_sigma_m 0.0100 (the echo
# against this filter's sonar model, cone included, at the true pose above 0.3 m).
velocity_sigma_mps: 0.0381
# Correlation time of the horizontal velocity error (s). The onboard optical-flow velocity is filtered on
# the drone, so its error is far from white; each horizontal velocity variance is inflated by
# (1 + phi) / (1 - phi), phi = exp(-dt / tau) (about 1 + 2 tau / dt), dt the interval between velocity
# messages: the white noise with the same low-frequency power, so that the integrated position gets the
# uncertainty it really has (and fixes their proper weight). 0 = white noise. Default: 0.05.
velocity_xy_correlation_s: 0.05
# true = carry that correlated error as two states (velocity_error_x, _y: first-order Gauss-Markov of
# correlation time velocity_xy_correlation_s and the message's variance; the reading is velocity + error
# + a white floor of 1 % of the variance) instead of the inflation above. The inflation has the error's
# low-frequency power, which is all the velocity's own integration needs, but 1 + 2 tau / dt (20) times
# its power above 1 / tau, so the filter cannot tell a smooth error from motion; the states are the exact
# model at every frequency. Shipped: true, with the accelerometer fused (ardrone_ekf README
# "Consistency over ten rounds": 24 runs per world, every round at least 99 % within 3 sigma, at most
# 80 % within 1 sigma, NEES 1.5-1.9). Default: false.
velocity_error_state: true
tilt_sigma_rad: 0.01
imu_yaw_sigma_rad: 0.01
# true = the onboard yaw's variance is the message's when it carries one, as for the other inputs; false =
# always imu_yaw_sigma_rad. This filter carries the onboard yaw's drift in its yaw_offset and
# yaw_offset_rate states, so its measurement noise must be the white part of the error only, while a
# message's yaw variance is the publisher's whole uncertainty of the yaw, drift included (the simulator
# reports a minute of drift, the driver config/driver.yaml's sigma): the drift would count twice. A
# variance at or above unused_variance still means "not measured". Default: false.
imu_yaw_sigma_from_message: false
accel_sigma_mps2: 1.5
sonar_sigma_m: 0.01
pose_sigma_xy_m: 0.05
pose_sigma_yaw_rad: 0.03
# A message variance at or above this marks that component as not measured (e.g. the fix's z, roll and
# pitch, or an onboard yaw given 1e5 as ardrone_autonomy does). Units of the component squared.
# Default: 1000.0.
unused_variance: 1000.0

# ---- What is fused -------------------------------------------------------------------------------------
# Onboard roll and pitch (the paper writes them into the state; here they are fused with their small
# variance, which amounts to the same). Default: true.
fuse_tilt: true
# Onboard yaw, through the yaw-offset state (the localizer's fixes correct the map yaw). Default: true.
fuse_imu_yaw: true
# Accelerometer (specific force in base_link, +g on z at rest), with accel_sigma_mps2. Default: true.
fuse_accel: true
# Vertical component of /ardrone/velocity. Default: true.
fuse_velocity_z: true
# Absolute fixes from /localizer/pose (x, y and yaw; z, roll and pitch are never used). Default: true.
fuse_pose: true
# Let the velocity and accelerometer updates correct the heading (yaw, yaw offset, drift rate). Without
# fixes the heading is unobservable from them (turning the whole track turns velocity and acceleration
# alike), yet an EKF linearised at successive estimates draws spurious heading information from them:
# over ten 8-shape rounds of dead reckoning its yaw sigma stalled at 0.05 rad while the error reached
# 0.4 rad. false = the velocity and the accelerometer measure the motion in the frame of the estimated
# yaw (their models have no yaw column, and the heading states are not corrected by them), and the yaw
# error enters where the motion is integrated: the displacement v dt + a dt^2 / 2 is turned by it
# (position-yaw terms of the prediction). The former way, the heading as a consider state of those
# updates (Schmidt-Kalman), still drew the spurious information into the position through the
# position-yaw covariance: with the yaw sigma at 0.1 rad and no yaw error at all, ten rounds ended 1.1 m
# (3.0 m with the velocity-error states and the accelerometer) off instead of 0.35 m. Fixes still
# correct the heading. Default: false.
heading_from_motion: false
# Frame of /ardrone/velocity: "heading" = horizontal body frame (x forward, y left, rotated by the yaw
# only), which is what the AR.Drone reports; "body" = base_link, rotated by the full attitude.
# Default: heading.
velocity_frame: heading

# ---- Gates ---------------------------------------------------------------------------------------------
# Mahalanobis gates in sigmas: a measurement whose innovation y has y' S^-1 y > gate^2 is rejected and
# counted on /diagnostics. .inf disables a gate. Defaults: velocity 6, attitude 6, accelerometer 6,
# sonar 5, fix 5.
gate_velocity_sigma: 6.0
gate_attitude_sigma: 6.0
gate_accel_sigma: 6.0
gate_sonar_sigma: 5.0
gate_pose_sigma: 5.0
# A sensor input (imu, accelerometer, velocity, sonar) rejected without a break for this long means the
# filter is off, not the sensor (e.g. a reset while moving): its measurements are then fused without the
# gate until one passes it again, and counted as "forced" on /diagnostics (s). Fixes bypass their gate
# only through pose recovery below. Default: 0.5.
gate_recovery_s: 0.5
# Pose recovery. This many consecutive fixes rejected by their gate, whose innovations (fix minus filter
# at each fix's stamp) agree with each other within the spreads below, mean the filter is off, not the
# localizer (a wrong initial_pose, a long stretch of dead reckoning): the filter is re-anchored on the
# last of them (x, y and yaw released and the fix fused; map -> odom jumps, odom -> base_link does not).
# Scattered outliers never agree and stay rejected. Logged as a warning and counted as "forced" fixes
# and "re-anchored on fixes" on /diagnostics. A whole number; 0 = never. Default: 3.
pose_recovery_fixes: 3
# Largest distance between the horizontal innovations of those fixes (m). Default: 0.3.
pose_recovery_spread_m: 0.3
# Largest difference between their yaw innovations (rad). Default: 0.15.
pose_recovery_spread_yaw_rad: 0.15

# ---- Sonar ---------------------------------------------------------------------------------------------
# A sonar reading outside its gate that differs from the predicted range by at least this much (m) is a
# step of the surface under the drone (a box), not of the drone's altitude: the surface state steps and
# z stays. Smaller outliers are rejected. A real climb changes the reading gradually and moves z.
# Default: 0.08.
sonar_step_min_m: 0.08
# After a step, put the surface back on the floor (z = 0 of map) when the reading agrees with the floor.
# Default: true.
sonar_floor_snap: true
# Sonar mount in base_link, used when tf has no base_link -> <Range frame_id> transform: translation (m)
# and rotation (quaternion x, y, z, w); the beam runs along +x of the sonar frame. Defaults: the
# config/frames.yaml mount, [0.0, 0.0, -0.03] and [0.0, 0.7071067811865476, 0.0, 0.7071067811865476].
sonar_mount_xyz_m: [0.0, 0.0, -0.03]
sonar_mount_xyzw: [0.0, 0.7071067811865476, 0.0, 0.7071067811865476]
# Readings taken with the beam tilted more than this from the vertical are dropped (rad). Default: 0.6.
sonar_max_tilt_rad: 0.6
# Half angle of the sonar's cone (rad). The first echo returns from the part of the cone nearest the
# vertical, so the range is the height above the surface over cos(max(0, tilt - half angle)), not over
# cos(tilt): tilted 0.5 rad at 0.8 m, the pencil-beam model expects 9 cm more than the echo, which the
# sonar gate then rejects, or reads as a surface step. 0 = a pencil beam. The value is the simulator's
# sonar.cone_half_angle_rad; for a real drone, measure it (README "Noise parameters"). Default: 0.0.
sonar_cone_half_angle_rad: 0.26

# ---- Timing --------------------------------------------------------------------------------------------
# Length of the history of states, covariances and measurements (s). A late fix (the localizer's arrive
# 50-300 ms after their camera frame) is fused at its own stamp and the later measurements are replayed;
# a fix older than this is refused. Default: 2.0.
history_length_s: 2.0
# A sensor message (imu, velocity, sonar) stamped earlier than the newest by more than history_length_s
# means time went backwards (a bag restarted, rosbag play -l): reset the filter to initial_pose with a
# warning. false = refuse such messages instead. Default: true.
reset_on_time_jump: true
# Longer silences between measurements are not predicted through: the filter coasts (velocity and
# acceleration forgotten, position uncertainty inflated) (s). Default: 1.0.
max_gap_s: 1.0
# Gravity (m/s^2) in the accelerometer model. Default: 9.80665.
gravity_mps2: 9.80665
