# Parameters of the ardrone_autonomy bag bridge (ardrone_tools' autonomy_bridge node, loaded under
# its private `bridge` key by launch/bag.launch, and convert_autonomy_bag's --config). It turns bags
# recorded with ardrone_autonomy (ardrone_autonomy/Navdata and friends, its frame names) into this
# suite's topics, frames and SI units. Every key is optional; the value written here is the default.
# An unknown or mistyped key stops the bridge with a message naming it.
bridge:
  # ---- Frames: ardrone_autonomy's ardrone_base_link, _bottomcam, _frontcam become these. The mounts
  # themselves come from config/frames.yaml (published on /tf_static); ardrone_autonomy's own tf
  # (odom -> ardrone_base_link, its camera mounts) is not carried over.
  base_frame: base_link
  bottom_camera_frame: bottom_camera
  front_camera_frame: front_camera
  sonar_frame: sonar_link
  # Frame of ardrone_autonomy's own dead reckoning, republished on /ardrone_autonomy/odometry for
  # comparison (not used by the stack). Default: ardrone_autonomy/odom.
  onboard_odom_frame: ardrone_autonomy/odom

  # ---- Units.
  # Metres per unit of Navdata.altd. ardrone_autonomy's .msg comment says cm, but its documentation,
  # its own odometry (altitude / 1000) and the SDK's practice say mm. Default: 0.001 (mm).
  altd_unit_m: 0.001
  # Gravity (m/s^2) for Navdata.ax/ay/az (in g) and to rescale the Imu's accelerations, which
  # ardrone_autonomy multiplies by 9.8. Default: 9.80665.
  gravity_mps2: 9.80665

  # ---- Sonar (/ardrone/sonar, sensor_msgs/Range). The legacy Navdata has no raw echo: the range is
  # made from altd, the onboard fused altitude (blind to boxes, unlike this suite's driver's raw
  # echo), taken as base_link's height above the floor (as the suite's simulator reports it; 0 when
  # landed, then no range is published). The range is the first echo of the sonar's cone over a flat
  # floor: the sonar's height (altd + sonar_mount_z_m cos tilt) over cos(max(0, tilt - fov / 2)), tilt
  # the beam's angle to the vertical (cos tilt = cos roll cos pitch): what the simulator's sonar returns
  # and the EKF's cone model (sonar_cone_half_angle_rad) expects; a pencil beam (altd / cos tilt) reads
  # 1.6 cm more at 0.2 rad and 0.8 m.
  # Height of the sonar in base_link (m, <= 0: below), as config/frames.yaml's sonar_link.
  # Default: -0.03.
  sonar_mount_z_m: -0.03
  # Highest rate, Hz: the sonar pings at 25 Hz while 200 Hz navdata repeats it. 0 = every navdata
  # message. Default: 25.0.
  sonar_rate_hz: 25.0
  # Beam width (rad): the published field_of_view, and twice the half angle of the cone above. 0.52 =
  # twice the EKF's sonar_cone_half_angle_rad (and the simulator's cone), so that the EKF reads altd
  # back at any tilt. No public data sheet gives the AR.Drone's beam width (src/ardrone_tools/README.md,
  # "ardrone_autonomy bags"); for a real drone measure it and set it here and in config/ekf.yaml alike.
  # Valid range (m) as config/driver.yaml. Defaults: 0.52, 0.2, 6.0.
  sonar_field_of_view_rad: 0.52
  sonar_min_range_m: 0.2
  sonar_max_range_m: 6.0

  # ---- Noise written where ardrone_autonomy's covariances are all zero (its default), 1-sigma per
  # axis of base_link; as config/driver.yaml. Orientation (rad), gyros (rad/s), accelerometers (m/s^2),
  # onboard velocity (m/s). Defaults: [0.01, 0.01, 0.1], [0.01, 0.01, 0.01], [0.5, 0.5, 0.5], [0.1, 0.1, 0.1].
  imu_orientation_stddev_rad: [0.01, 0.01, 0.1]
  imu_angular_velocity_stddev_rad_s: [0.01, 0.01, 0.01]
  imu_linear_acceleration_stddev_m_s2: [0.5, 0.5, 0.5]
  velocity_stddev_m_s: [0.1, 0.1, 0.1]

  # ---- Calibrations. A camera_info_manager YAML file replacing the bag's camera_info; '' = keep the
  # bag's. ardrone_autonomy publishes an all-zero camera matrix when it had no calibration file: such
  # camera_info is dropped with a message unless a file is given here (e.g.
  # config/camera_info/ardrone2_bottom.yaml for a 2.0's 640x360 stream). Default: ''.
  bottom_calibration: ''
  front_calibration: ''
