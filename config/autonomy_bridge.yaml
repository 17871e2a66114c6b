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
  # landed, then no range is published): range = altd / (cos roll cos pitch) + sonar_mount_z_m.
  # Height of the sonar in base_link (m, <= 0: below), as config/frames.yaml's sonar_link.
  # Default: -0.03.
  sonar_mount_z_m: -0.03
  # Highest rate, Hz: the sonar pings at 25 Hz while 200 Hz navdata repeats it. 0 = every navdata
  # message. Default: 25.0.
  sonar_rate_hz: 25.0
  # Beam width (rad), valid range (m); as config/driver.yaml. Defaults: 0.45, 0.2, 6.0.
  sonar_field_of_view_rad: 0.45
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
