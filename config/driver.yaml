# ardrone_driver_node parameters (private namespace). Loaded by launch/include/driver.launch; every
# key is optional except drone_ip and model. Unknown keys are reported at start-up. Protocol facts
# behind the values: docs/PROTOCOL.md (sections cited as "§").

# --- network -------------------------------------------------------------------------------------
# IPv4 address of the drone (its own access point hands out .2-.5 and sits at .1). Required.
# Default 192.168.1.1; 127.0.0.1 for the emulator.
drone_ip: "192.168.1.1"
# AR.Drone generation, 1 or 2. Required. Selects the video transport (1.0: UDP, not decoded;
# 2.0: TCP PaVE + H.264), the camera channel count and the allowed codecs. Default 2.
model: 2
# Local address the driver's sockets bind to. Default "0.0.0.0" (any interface).
local_ip: "0.0.0.0"
# Drone ports (§1.1): navdata UDP (drone -> driver), AT commands UDP, video (TCP on 2.0, UDP on
# 1.0), control TCP (configuration dump). Defaults 5554, 5556, 5555, 5559.
navdata_port: 5554
at_port: 5556
video_port: 5555
control_port: 5559
# Local source ports; 0 = ephemeral (the drone answers to the trigger's source port). Set 5554 /
# 5556 if a firmware insists on the SDK's fixed ports. Defaults 0, 0, 0.
navdata_local_port: 0
at_local_port: 0
video_local_port: 0      # AR.Drone 1.0 UDP video only

# --- timing --------------------------------------------------------------------------------------
# AT keep-alive period, s: REF + PCMD go out every tick (the drone wants traffic at least every
# 30 ms, §1.4). Range [0.005, 0.03]. Default 0.03.
at_period_s: 0.03
# No navdata for this long -> link lost: diagnostics ERROR, hover, navdata re-triggered, video
# reconnected, and motion resumes only on a cmd_vel received after the link is back. s. Default 0.5.
link_lost_timeout_s: 0.5
# While no navdata arrives, re-send the navdata trigger (01 00 00 00 to navdata_port) this often,
# s. The SDK uses 1 s, node-ar-drone 0.1 s. Default 0.25.
navdata_retrigger_period_s: 0.25
# No cmd_vel for this long -> hover (PCMD flag 0). s. Default 0.5.
cmd_vel_timeout_s: 0.5
# /ardrone/reset holds the REF emergency bit until the drone's emergency state flips, at most this
# long, s. Default 1.0.
emergency_toggle_timeout_s: 1.0
# Config ACK handshake (§2.4): wait this long for state bit 6 after an AT*CONFIG before re-sending
# it, s (node-ar-drone: 0.5). Default 0.5.
config_ack_timeout_s: 0.5
# AT*CONFIG sends per key before it is reported as not acknowledged. Default 4.
config_max_attempts: 4
# AT*CTRL=5 repeat period while waiting for bit 6 to clear, s (node-ar-drone: 0.05). Default 0.05.
config_ctrl_resend_period_s: 0.05
# No video bytes for this long -> close and reconnect the video stream, s. Default 2.0.
video_timeout_s: 2.0
# Wait between video connection attempts, s. Default 0.5.
video_reconnect_period_s: 0.5
# Stamps are arrival time minus these latencies, s. Measure them for your link; the video delay
# is 75-100 ms according to tum_ardrone's estimator. Defaults 0.0 (stamp = arrival).
navdata_latency_s: 0.0
video_latency_s: 0.0
# PaVE frames whose payload_size exceeds this are refused (an H.264 720p IDR is < 200 kB), bytes.
# Default 1048576.
video_max_payload_bytes: 1048576
# Fetch the drone's configuration dump (AT*CTRL=4 over TCP control_port) once connected, to log
# its name and firmware version. Default true.
read_drone_config: true

# --- drone configuration, sent through the ACK handshake in this order -------------------------
# false: full navdata at 200 Hz (all blocks); true: demo navdata at 15 Hz. Default false.
navdata_demo: false
# general:navdata_options bitmask (bit n = option tag n), sent only in demo mode. Default 268435455
# (0x0FFFFFFF, every SDK tag).
navdata_options: 268435455
# control:outdoor, sent first: it selects which indoor_/outdoor_ copies the next three keys set.
# Default false.
outdoor: false
# control:flight_without_shell: true with the outdoor hull. Default false.
flight_without_shell: false
# control:euler_angle_max: the tilt a PCMD roll/pitch of +-1 commands, rad. (0, 0.52]. Default 0.21.
euler_angle_max_rad: 0.21
# control:control_vz_max: the climb rate a PCMD gaz of +-1 commands, mm/s. [200, 2000]. Default 700.
control_vz_max_mm_s: 700.0
# control:control_yaw: the yaw rate a PCMD yaw of +-1 commands, rad/s. [0.7, 6.11]. Default 1.75.
control_yaw_rad_s: 1.75
# control:altitude_max, mm. [500, 100000] (100000 = no limit). Default 3000.
altitude_max_mm: 3000
# video:video_channel: 0 front, 1 bottom (2.0; 1.0 also has 2/3 picture-in-picture). Images are
# labelled by the channel the drone acknowledged. Default 1 (bottom: the suite maps the floor).
video_channel: 1
# video:video_codec: 129 = H264_360P (640x360, 2.0); 131 = H264_720P; 32 UVLC / 64 P264 on 1.0.
# Default 129.
video_codec: 129
# video:codec_fps, frames per second. [1, 60]. Default 30.
codec_fps: 30
# Use a multiconfig session (AT*CONFIG_IDS before each key): required to write video_codec and
# codec_fps (firmware >= 1.6). Default true.
use_multiconfig: true
# Multiconfig ids, 8 lowercase hex digits. An empty session_id draws a random one per start.
# Defaults: CRC-32 of "ardrone_driver_session", "ardrone_localization", "ardrone_driver:0.1.0".
session_id: "2236dff2"
user_id: "c84c5bf0"
application_id: "a7b2b6c2"

# --- frames and static tf ------------------------------------------------------------------------
# Frame ids. The sensor mounts come from config/frames.yaml, loaded under this node's namespace
# (key `frames`); publish_tf sends base_link -> front_camera, bottom_camera, sonar_link as static tf.
base_frame_id: "base_link"
front_camera_frame_id: "front_camera"
bottom_camera_frame_id: "bottom_camera"
sonar_frame_id: "sonar_link"
publish_tf: true

# --- noise: 1-sigma per axis (x, y, z of base_link); covariance = diag(sigma^2) -----------------
# Onboard attitude (roll, pitch, yaw), rad. Yaw drifts: large. Default [0.01, 0.01, 0.1].
imu_orientation_stddev_rad: [0.01, 0.01, 0.1]
# Gyros, rad/s. Default [0.01, 0.01, 0.01].
imu_angular_velocity_stddev_rad_s: [0.01, 0.01, 0.01]
# Accelerometers, m/s^2 (the spec quotes +-50 mg). Default [0.5, 0.5, 0.5].
imu_linear_acceleration_stddev_m_s2: [0.5, 0.5, 0.5]
# Onboard optical-flow velocity (/ardrone/velocity), m/s. Default [0.1, 0.1, 0.1].
velocity_stddev_m_s: [0.1, 0.1, 0.1]

# --- sonar (/ardrone/sonar, sensor_msgs/Range) ---------------------------------------------------
# Beam width, rad (unverified for the AR.Drone; about 25 deg). Default 0.45.
sonar_field_of_view_rad: 0.45
# Valid range, m: the sonar reads about 0.24 m on the ground (real capture); about 6 m is the
# commonly quoted maximum (unverified). Defaults 0.2 and 6.0.
sonar_min_range_m: 0.2
sonar_max_range_m: 6.0
# Highest /ardrone/sonar rate, Hz. The sonar pings at pic:ultrasound_freq (25 Hz at the default 8)
# while every 200 Hz navdata packet repeats the last echo; publishing each repeat would make the
# EKF count one echo eight times. 0 = publish on every navdata packet. Default 25.0.
sonar_rate_hz: 25.0

# --- cameras -------------------------------------------------------------------------------------
# camera_info_manager URLs (file:///..., package://...). "" = ~/.ros/camera_info/ardrone_front.yaml
# and ardrone_bottom.yaml. drone.launch points them at config/camera_info/ for the model.
front_camera_info_url: ""
bottom_camera_info_url: ""

# --- diagnostics ---------------------------------------------------------------------------------
# /diagnostics publish period, s (link loss shows within link_lost_timeout_s + this). Default 0.25.
diagnostics_period_s: 0.25
# Battery diagnostics turn WARN below this charge, %. Default 20.
battery_warn_percent: 20.0
