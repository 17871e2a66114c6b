# ardrone_sim_node: the paper's simulation model (Dijkshoorn & Visser 2011, section 3.1) behind
# the driver's topics. Load it into the node's private namespace; every key below is optional
# except world_file and frames_file. Keys the node does not know are reported as warnings.
# Units are in the key names, except ardrone_autonomy's own parameter names, which keep theirs.

# --- files --------------------------------------------------------------------------------------
world_file: worlds/gym.yaml   # world YAML (floor, boxes, landmarks); relative to config_dir. Required.
frames_file: frames.yaml      # sensor mounts (static tf base_link -> cameras, sonar). Required.
config_dir: ""                # directory of relative paths; the launch file sets it to the
                              # absolute path of config/ (e.g. $(dirname)/../config). Default "".

# --- simulation ---------------------------------------------------------------------------------
drone_model: 2                # 1 = AR.Drone 1.0 (bottom 176x144, no magnetometer/pressure), 2 = AR.Drone 2.0. Default 2.
seed: 1                       # random seed (>= 0) of every noise source; same seed = same run, bit for bit. Default 1.
speed: 1.0                    # sim seconds per wall second (/clock); 0 or negative = as fast as possible. Default 1.0.
initial_pose:                 # where the drone stands, landed, at start (world = map frame)
  x: 0.0                      # m. Default 0.
  y: 0.0                      # m. Default 0.
  z: 0.0                      # m, height of the surface it stands on (0 = floor, or a box top). Default 0.
  yaw: 0.0                    # rad, REP-103 (counter-clockwise from map x). Default 0.
video_channel: 1              # 0 = front camera, 1 = bottom camera (AR.Drone 1 also 2, 3: both). Default 1.

# --- publishing ---------------------------------------------------------------------------------
navdata_rate_hz: 200.0        # /ardrone/navdata, imu, velocity, mag (the model steps at 200 Hz). Default 200.
ground_truth_rate_hz: 200.0   # /ground_truth/odometry and tf map -> ground_truth. Default 200.
publish_ground_truth_tf: true # broadcast tf map -> ground_truth (for rviz; never map -> odom). Default true.
cmd_vel_timeout_s: 0.5        # s without cmd_vel -> auto-hover, like the driver; 0 = never. Default 0.5.

# --- lockstep: the simulator waits for the pipeline (reproducible figures on a loaded machine) --
lockstep:
  enabled: false              # true: after publishing a bottom camera frame, sim time stands still until
                              # every topic below that has a publisher (and has carried a frame before)
                              # carries a header stamp at or after that frame's: the frame is done. The
                              # sim's own video latency and frame drops stay as configured. false = real
                              # time: a slow pipeline drops frames (counted in run_summary.json). Default false.
  topics: "visual_map/frame_features visual_map/frame_done localizer/result"
                              # space-separated topics whose messages start with a std_msgs/Header: the
                              # feature extractor's output, the mapper's per-frame ack, the localizer's
                              # result (topics with no publisher, e.g. localization:=false, are skipped).
  timeout_s: 2.0              # s of WALL time to wait for a frame; then it is counted late (diagnostics
                              # key frames_late, run_summary.json's pipeline section) and the sim goes on. Default 2.

# --- drone configuration (ardrone_autonomy names and units) ------------------------------------
euler_angle_max: 0.52         # rad, maximum tilt (control:euler_angle_max); the largest value the drone
                              # accepts (docs/PROTOCOL.md), the paper's 30 deg; the SDK's own default is
                              # 0.21. Default 0.52.
control_vz_max: 700.0         # mm/s, vertical speed at linear.z = 1. Default 700.
control_yaw: 1.745            # rad/s, yaw rate at angular.z = 1 (100 deg/s). Default 1.745.
altitude_max: 3000.0          # mm above the surface below; climbing stops there. Default 3000.
altitude_min: 50.0            # mm above the landed height; descending stops there (except landing). Default 50.

# --- motion model (section 3.1.1) --------------------------------------------------------------
motion:
  mass_kg: 1.0                          # kg; the paper's inertia is a homogeneous 1 kg box. Default 1.0.
  dimensions_m: [0.525, 0.515, 0.115]   # m, as the paper; base_link sits z/2 above the surface when landed.
  inertia_kgm2: [0.0241, 0.0232, 0.0451]  # kg m^2, principal moments (the yaw dynamics use the third).
  drag_coefficient_nspm: 2.0            # N s/m, linear drag D_b; velocity time constant m / D_b = 0.5 s. Default 2.0.
  rotational_drag_factor: 20.0          # D_r = factor * D_b (the paper: 20). Default 20.
  p_theta_rad_per_mps: 0.057            # rad per m/s, angle of attack P_theta. Default 0.057.
  velocity_gain_mps_per_deg: 0.2967     # m/s per degree, eq. 18: v = gain * s * theta_max. Default 0.2967.
  takeoff_altitude_m: 0.8               # m, base_link height above the surface after take-off. Default 0.8.
  takeoff_climb_rate_mps: 0.5           # m/s during take-off. Default 0.5.
  landing_descent_rate_mps: 0.4         # m/s during landing. Default 0.4.
  vertical_accel_max_mps2: 4.0          # m/s^2, limit of the vertical acceleration. Default 4.0.
battery:
  flight_time_s: 1080.0                 # s of flight on a full battery (AR.Drone 2 HD battery ~18 min). Default 1080.
  initial_percent: 100.0                # % at start. Default 100.
  low_percent: 20.0                     # %: low-battery bit, take-off refused; at 0 % the drone lands. Default 20.
  full_voltage_v: 12.6                  # V reported at 100 %. Default 12.6.
  empty_voltage_v: 9.0                  # V reported at 0 % (general:vbat_min). Default 9.0.

# --- sensor model (section 3.1.2) --------------------------------------------------------------
sonar:
  rate_hz: 25.0                         # Hz, echo rate (pic:ultrasound_freq 8); /ardrone/sonar at this rate. Default 25.
  cone_half_angle_rad: 0.26             # rad, half angle of the trace cone. Default 0.26.
  rings: 2                              # cones of traces around the beam. Default 2.
  traces_per_ring: 8                    # traces per cone. Default 8.
  max_incidence_rad: 1.0                # rad, alpha_maxIncidence: traces hitting a surface more obliquely return nothing. Default 1.0.
  min_range_m: 0.0                      # m, shorter echoes are dropped. Default 0.
  max_range_m: 6.0                      # m, longer echoes are dropped (reading +inf). Default 6.
environment:
  magnetic_field_t: [0.0, 1.83e-5, -4.46e-5]  # T, Earth's field in the world frame (Amsterdam; x east, y north).
  sea_level_pressure_pa: 101325.0       # Pa at z = 0. Default 101325.
  temperature_c: 25.0                   # deg C reported by the pressure sensor. Default 25.

# --- cameras (rendered from the floor texture through visual_map's pinhole geometry) ---------
bottom_camera:
  fps: 15.0                   # frames/s published (the AR.Drone 2 sensor does 60; the SDK streams ~15-20). Default 15.
  width_px: 0                 # px; 0 = model default (176 on AR.Drone 1, 320 on AR.Drone 2). Default 0.
  height_px: 0                # px; 0 = model default (144 / 240). Default 0.
  hfov_rad: 0.0               # rad, horizontal field of view; 0 = the paper's 64 deg. Default 0.
  calibration_file: ""        # camera_info YAML (camera_calibration format) replacing size/fov; "" = none.
front_camera:
  fps: 15.0                   # frames/s while the front channel is selected. Default 15.
  width_px: 0                 # px; 0 = model default (320 on AR.Drone 1, 640 on AR.Drone 2). Default 0.
  height_px: 0                # px; 0 = model default (240 / 360). Default 0.
  hfov_rad: 0.0               # rad; 0 = model default (80.3 deg / 84.1 deg, from 93 / 92 deg diagonal lenses).
  calibration_file: ""        # camera_info YAML replacing size/fov; "" = none.
render:
  sky_rgb: [196, 206, 214]    # RGB 0-255 of the plain wall / sky above the front camera's horizon.
  box_rgb: [150, 112, 74]     # RGB 0-255 of box tops (sides shaded darker).
  mipmaps: true               # sample a pre-filtered floor when it is minified (high altitude). Default true.

# --- noise (each source switchable; all off = the paper's noise-free simulator) ---------------
# On the true motion acts only `wander`; everything else changes what the drone reports.
noise:
  enabled: true               # master switch. Default true.
  velocity:                   # onboard velocity estimate error, calibrated to section 4.1.1
    enabled: true
    mean_abs_mps: 0.0422      # m/s, mean of the 2-D error norm in hover (paper: 0.0422). Default 0.0422.
    norm_variance_m2ps2: 0.0012  # m^2/s^2, variance of that norm (paper: 0.0012); >= 0.273 mean^2. Default 0.0012.
    correlation_s: 0.05       # s, correlation time of the error (integrated over 35 s: ~0.07 m drift). Default 0.05.
    intensity_correlation_s: 2.0  # s, correlation time of the error's slowly drifting intensity. Default 2.0.
    vertical_sigma_mps: 0.01  # m/s, white noise on the reported vertical speed. Default 0.01.
  wander:                     # the TRUE hover drift (stationary, smooth)
    enabled: true
    position_sigma_m: 0.03    # m, standard deviation of the horizontal position offset. Default 0.03.
    vertical_position_sigma_m: 0.01  # m, vertical. Default 0.01.
    angular_frequency_radps: 0.5     # rad/s, natural frequency of the offset (velocity sd = sigma * omega). Default 0.5.
  attitude:                   # reported roll, pitch, yaw
    enabled: true
    sigma_rad: 0.003          # rad, Gauss-Markov noise. Default 0.003.
    correlation_s: 0.1        # s. Default 0.1.
    trim_sigma_rad: 0.005     # rad, constant roll/pitch trim error, removed by /ardrone/flattrim. Default 0.005.
  yaw_drift:                  # reported yaw drifts with a slowly varying rate error (a z gyro bias: also on the reported gyro)
    enabled: true
    rate_sigma_radps: 0.0005  # rad/s, standard deviation of the rate error. Default 0.0005.
    correlation_s: 60.0       # s. Default 60.
  imu:
    enabled: true
    gyro_sigma_radps: 0.002   # rad/s, white gyro noise. Default 0.002.
    accel_sigma_mps2: 0.1     # m/s^2, white accelerometer noise. Default 0.1.
  sonar:
    enabled: true
    sigma_m: 0.01             # m, white noise on the sonar echo. Default 0.01.
    altitude_sigma_m: 0.005   # m, white noise on the fused altitude estimate. Default 0.005.
  magnetometer:
    enabled: true
    sigma_t: 3.0e-7           # T, white noise per axis. Default 3e-7.
  barometer:
    enabled: true
    sigma_pa: 10.0            # Pa, white noise. Default 10.
  image:
    enabled: true
    sigma: 2.0                # 8-bit levels, Gaussian pixel noise. Default 2.
  white_balance:
    enabled: true
    time_constant_s: 0.5      # s, lag of the gray-world gains. Default 0.5.
    strength: 0.5             # 0..1, fraction (as exponent) of the gray-world correction. Default 0.5.
  motion_blur:
    enabled: true
    exposure_s: 0.008         # s, blur along the image motion over this exposure. Default 0.008.
  video_latency:
    enabled: true
    latency_s: 0.1            # s from capture (the image stamp) to publication. Default 0.1.
    jitter_s: 0.01            # s, uniform jitter of the latency (order is kept). Default 0.01.
  frame_drops:
    enabled: true
    probability: 0.02         # probability that a frame is lost. Default 0.02.
