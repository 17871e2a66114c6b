# One decoded AR.Drone navdata packet, every field the driver decodes, in SI units.
# Vectors and angles are converted to REP-103 (x forward, y left, z up; roll about x, pitch about y,
# yaw about z, counter-clockwise positive seen from above). The drone itself reports x forward,
# y right, z down; the driver negates y, z, pitch and yaw (as ardrone_autonomy does).
# A field whose option block was absent from the packet keeps its zero value; `options_present`
# says which blocks arrived (bit n = option tag n, see docs/PROTOCOL.md §4.3).

Header header                   # stamp: arrival time minus the configured latency; frame_id: base_link

# --- packet ---
uint32 sequence                 # navdata sequence number (restarts after a com-watchdog event)
uint32 options_present          # bit n set = option block with tag n was decoded
float64 drone_time              # s, drone clock since boot (option 1; wraps every 2048 s)
uint32 drone_time_raw           # raw option-1 word: upper 11 bits seconds, lower 21 bits microseconds

# --- drone state word (docs/PROTOCOL.md §4.2) ---
uint32 state                    # raw 32-bit drone state bit field
bool flying                     # bit 0
bool video_enabled              # bit 1
bool vision_enabled             # bit 2
bool altitude_control           # bit 4
bool command_ack                # bit 6: config/control command acknowledged
bool camera_ready               # bit 7
bool navdata_demo               # bit 10: only demo navdata is sent
bool navdata_bootstrap          # bit 11: no options sent yet (bootstrap mode)
bool motors_problem             # bit 12
bool com_lost                   # bit 13
bool software_fault             # bit 14
bool battery_low                # bit 15
bool user_emergency             # bit 16
bool magneto_needs_calibration  # bit 18
bool angles_out_of_range        # bit 19
bool wind_too_strong            # bit 20
bool ultrasound_deaf            # bit 21
bool cutout                     # bit 22
bool com_watchdog               # bit 30: no AT traffic for 50 ms
bool emergency                  # bit 31
bool vision_defined             # header vision flag

# --- control state (demo block ctrl_state; docs/PROTOCOL.md §4.4) ---
uint8 CTRL_DEFAULT=0
uint8 CTRL_INIT=1
uint8 CTRL_LANDED=2
uint8 CTRL_FLYING=3
uint8 CTRL_HOVERING=4
uint8 CTRL_TEST=5
uint8 CTRL_TRANS_TAKEOFF=6
uint8 CTRL_TRANS_GOTOFIX=7
uint8 CTRL_TRANS_LANDING=8
uint8 CTRL_TRANS_LOOPING=9
uint16 ctrl_state_major         # upper 16 bits of ctrl_state, one of CTRL_*
uint16 ctrl_state_minor         # lower 16 bits (meaning depends on the major state)

# --- battery ---
float32 battery_percent         # %, 0..100 (demo vbat_flying_percentage)
float32 battery_voltage         # V (raw_measures vbat_raw)

# --- attitude and altitude (demo block) ---
float64 roll                    # rad, REP-103 (drone phi)
float64 pitch                   # rad, REP-103 (drone -theta), positive = nose down
float64 yaw                     # rad, REP-103 (drone -psi), counter-clockwise positive
float32 altitude                # m, onboard fused altitude estimate (demo altitude, mm on the wire)

# --- velocities, accelerations, gyros ---
geometry_msgs/Vector3 velocity              # m/s, onboard optical-flow + inertial estimate, horizontal body frame
geometry_msgs/Vector3 linear_acceleration   # m/s^2, body frame (phys_measures phys_accs, mg on the wire)
geometry_msgs/Vector3 angular_velocity      # rad/s, body frame (phys_measures phys_gyros, deg/s on the wire)
float32 accelerometer_temperature           # K (phys_measures accs_temp)

# --- altitude block (tag 10) ---
float32 altitude_vision         # m
float32 altitude_vz             # m/s, vertical speed estimate (up positive)
float32 altitude_reference      # m, altitude set-point
float32 altitude_sonar          # m, raw sonar altitude (altitude_raw); sees obstacles, unlike `altitude`

# --- raw sonar (raw_measures, tag 2) ---
uint16 sonar_echo_start         # raw echo start (samples)
uint16 sonar_echo_end           # raw echo end (samples)
uint16 sonar_echo_association   # raw echo association
uint16 sonar_echo_distance      # raw echo distance (samples)
uint16 sonar_curve_time         # echo curve time (samples)
uint16 sonar_curve_value        # echo curve value
uint16 sonar_curve_reference    # echo curve reference
uint16 sonar_flag_echo_ini      # echo init flag
uint16 sonar_echo_count         # number of echoes (nb_echo)
uint32 sonar_echo_sum           # sum of echoes (sum_echo)
float32 sonar_distance          # m, raw sonar altitude (alt_temp_raw, mm on the wire)

# --- magnetometer (tag 22, AR.Drone 2 only) ---
int16[3] magnetometer_raw                       # raw LSB (mx, my, mz as sent)
geometry_msgs/Vector3 magnetic_field            # T, body frame REP-103 (magneto_raw, mG on the wire; 1 mG = 1e-7 T)
geometry_msgs/Vector3 magnetic_field_rectified  # T, body frame REP-103
float32 magneto_heading                         # rad, fused heading, REP-103 (counter-clockwise positive)
bool magneto_calibration_ok                     # magneto_calibration_ok

# --- pressure and temperature (tag 21, AR.Drone 2 only) ---
float32 pressure                # Pa
float32 temperature             # deg C

# --- wind (tag 23, AR.Drone 2 only) ---
float32 wind_speed              # m/s
float32 wind_angle              # rad
float32 wind_compensation_pitch # rad
float32 wind_compensation_roll  # rad

# --- motors (pwm, tag 9) ---
uint8[4] motor_pwm              # 0..255 per motor
float32[4] motor_current        # A per motor (current_motor, mA on the wire)

# --- vision tag detections (vision_detect, tag 16) ---
uint32 tags_count               # number of detections (0..4)
uint32[] tags_type              # (camera source << 16) | tag type
float32[] tags_xc               # centre x, fraction of image width (0..1)
float32[] tags_yc               # centre y, fraction of image height (0..1)
float32[] tags_width            # fraction of image width (0..1)
float32[] tags_height           # fraction of image height (0..1)
float32[] tags_orientation      # rad (oriented roundels)
float32[] tags_distance         # m (as reported, cm on the wire)

# --- link ---
float32 wifi_link_quality       # raw link-quality word from the wifi block (tag 26), firmware-dependent
uint32 video_frame_number       # last PaVE frame number reported by hdvideo_stream (tag 25)
