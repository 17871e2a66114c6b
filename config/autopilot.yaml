# ardrone_autopilot's autopilot_node: maneuver-script player and waypoint follower.
# Loaded into the node's private namespace (<rosparam command="load" ns="autopilot" .../>).
# The launch sets flight_file (required, no default here: an absolute path) and usually
# overrides rounds and pose_source. Unknown keys under the namespace are warned about.
# Times are seconds of ROS time (simulated time under use_sim_time), lengths metres.

rounds: 1                                   # times a waypoint flight is flown (>= 1); required; default 1
pose_source: ground_truth                   # ground_truth | ekf: which odometry the follower flies on; required
ground_truth_topic: /ground_truth/odometry  # nav_msgs/Odometry in map (simulator); default /ground_truth/odometry
ekf_topic: /ardrone_ekf/odometry            # nav_msgs/Odometry in map (ardrone_ekf); default /ardrone_ekf/odometry
rate_hz: 30.0                               # control loop and cmd_vel rate, Hz (5..200); default 30
wait_for_start: false                       # true: take off only after a message on ~start (std_msgs/Empty); default false
start_delay_s: 2.0                          # else take off this long after the first tick, s; default 2
use_navdata: true                           # also use /ardrone/navdata's control state (landed/flying); default true

# Refused before take-off: waypoints outside this box or altitude band, speeds outside (0, max],
# holds outside [0, max]. Maneuver scripts (open loop) are landed if the pose leaves the box.
limits:
  x_min_m: -10.0            # geofence in map, m; default -10
  x_max_m: 10.0             # m; default 10
  y_min_m: -5.0             # m; default -5
  y_max_m: 5.0              # m; default 5
  z_min_m: 0.3              # lowest waypoint altitude, m; default 0.3
  z_max_m: 3.0              # highest waypoint altitude (the drone's altitude_max is 3 m), m; default 3
  max_speed_mps: 2.0        # highest waypoint speed, m/s; default 2
  max_hold_s: 600.0         # longest hold at a waypoint, s; default 600
  max_maneuver_ms: 3600000  # longest maneuver script (time of its last step), ms; default 3600000

follower:
  acceptance_radius_m: 0.12         # waypoint reached within this horizontal distance, m; default 0.12
  altitude_tolerance_m: 0.2         # ... and within this altitude error, m; default 0.2
  approach_acceleration_mps2: 0.35  # braking into a waypoint: speed <= sqrt(2 a distance), m/s^2; default 0.35
  takeoff_altitude_m: 0.4           # take-off is over above this altitude, m; default 0.4
  takeoff_timeout_s: 15.0           # land and fail if not above takeoff_altitude_m by then, s; default 15
  pose_timeout_s: 0.5               # hover (drone's own position hold) when the pose is older, s; default 0.5
  pose_loss_land_s: 5.0             # land and fail when the pose has been missing this long, s; default 5
  landed_altitude_m: 0.12           # on the ground below this altitude, m; default 0.12
  landing_timeout_s: 15.0           # done this long after "land" even without a landed signal, s; default 15
  final_hold_s: 1.0                 # hold at the last waypoint at least this long before landing, s; default 1
  settle_speed_mps: 0.05            # ... and until slower than this and within acceptance_radius_m, m/s; default 0.05
  settle_timeout_s: 10.0            # ... but land at most this long after final_hold_s, s; default 10
  leg_timeout_margin_s: 20.0        # a leg not flown within 2 x length / speed + this is unreachable: land
                                    # and fail, s; default 20

# Velocity-tracking controller. cmd_vel's linear.x/y are tilt set-points (fractions of the
# drone's euler_angle_max), so the controller inverts eq. 18 (v = 0.2967 s theta_max) as a
# feed-forward and adds a PI on the velocity error, in the drone's heading frame:
# tilt = (v_des + velocity_kp e + velocity_ki integral(e)) / speed_per_tilt_mps, e = v_des - v.
controller:
  speed_per_tilt_mps: 8.840   # steady speed per unit tilt, m/s: 0.2967 * euler_angle_max in deg; 0.52 rad
                              # (the paper's 30 deg as the drone accepts it, the simulator) gives 8.840; a drone
                              # set to 12 deg needs 3.56; default 8.840
  velocity_kp: 3.0            # extra velocity set-point per m/s of velocity error (dimensionless); default 3.0
  velocity_ki: 0.5            # extra velocity set-point per m of integrated velocity error, 1/s; default 0.5
  integral_limit_mps: 0.3     # cap on the integral term, m/s; default 0.3
  max_tilt: 0.25              # |tilt| limit, fraction of euler_angle_max (0..1]; default 0.25
  position_kp: 1.2            # correcting velocity per m of cross-track / hold error, 1/s; default 1.2
  max_correction_mps: 0.4     # cap on the correcting velocity, m/s; default 0.4
  altitude_kp: 1.5            # climb rate per m of altitude error, 1/s; default 1.5
  vz_max_mps: 0.7             # the drone's control_vz_max, m/s per unit climb; default 0.7
  max_climb: 0.6              # |climb| limit, fraction (0..1]; default 0.6
  yaw_kp: 1.5                 # yaw rate per rad of heading error, 1/s; default 1.5
  yaw_rate_max_rad_s: 1.745   # the drone's control_yaw, rad/s per unit turn; default 1.745
  max_turn: 0.5               # |turn| limit, fraction (0..1]; default 0.5
