#ifndef ARDRONE_DRIVER_DRIVER_PARAMS_H
#define ARDRONE_DRIVER_DRIVER_PARAMS_H

#include <array>
#include <string>

#include "ardrone_driver/drone_link.h"

namespace ardrone_driver
{
// Every parameter of ardrone_driver_node (documented key by key in config/driver.yaml). The
// protocol-session part lives in `link` (DroneLink::Params); visitDriverParams() maps the flat
// parameter names onto the fields, so the ROS reader and the YAML test read the same key list.
struct DriverParams
{
  // Network (defaults: a real drone on its own access point).
  std::string drone_ip = "192.168.1.1";
  std::string local_ip = "0.0.0.0";  // address the driver's sockets bind to
  int navdata_port = 5554;           // UDP, drone -> driver
  int at_port = 5556;                // UDP, driver -> drone
  int video_port = 5555;             // TCP on 2.0, UDP on 1.0
  int control_port = 5559;           // TCP, configuration dump (AT*CTRL=4)
  int navdata_local_port = 0;        // 0 = ephemeral; the drone answers to the trigger's source port
  int at_local_port = 0;
  int video_local_port = 0;  // AR.Drone 1.0 UDP video only

  // Timing.
  double at_period_s = 0.03;              // AT keep-alive period (REF + PCMD every tick), <= 30 ms
  double video_timeout_s = 2.0;           // no video bytes this long -> reconnect
  double video_reconnect_period_s = 0.5;  // wait between video connection attempts
  double navdata_latency_s = 0.0;         // subtracted from navdata arrival stamps
  double video_latency_s = 0.0;           // subtracted from image arrival stamps
  int video_max_payload_bytes = 1 << 20;  // PaVE payloads above this are refused
  bool read_drone_config = true;          // fetch the config dump on TCP control_port once connected

  // Frames and static tf (mounts come from the `frames` parameters, config/frames.yaml).
  std::string base_frame_id = "base_link";
  std::string front_camera_frame_id = "front_camera";
  std::string bottom_camera_frame_id = "bottom_camera";
  std::string sonar_frame_id = "sonar_link";
  bool publish_tf = true;

  // Noise (1-sigma, per axis x y z of base_link; covariance = diag(sigma^2)).
  std::array<double, 3> imu_orientation_stddev_rad{{0.01, 0.01, 0.1}};
  std::array<double, 3> imu_angular_velocity_stddev_rad_s{{0.01, 0.01, 0.01}};
  std::array<double, 3> imu_linear_acceleration_stddev_m_s2{{0.5, 0.5, 0.5}};
  std::array<double, 3> velocity_stddev_m_s{{0.1, 0.1, 0.1}};

  // Sonar (sensor_msgs/Range).
  double sonar_field_of_view_rad = 0.45;
  double sonar_min_range_m = 0.2;
  double sonar_max_range_m = 6.0;
  // The sonar pings at pic:ultrasound_freq (25 Hz at the default 8), while navdata repeats its last
  // echo at 200 Hz: /ardrone/sonar is published at most this often, so each echo reaches the EKF
  // about once. 0 publishes on every navdata packet.
  double sonar_rate_hz = 25.0;

  // camera_info_manager URLs ("" = ~/.ros/camera_info/<name>.yaml).
  std::string front_camera_info_url;
  std::string bottom_camera_info_url;

  // Diagnostics.
  double diagnostics_period_s = 0.25;
  double battery_warn_percent = 20.0;

  DroneLink::Params link;

  void validate() const;
};

// Visits every parameter as v(name, field, required). Fields are std::string, int, double, bool or
// std::array<double, 3>. Required keys have no safe default and must be given.
template <class V>
void visitDriverParams(DriverParams& p, V& v)
{
  v("drone_ip", p.drone_ip, true);
  v("model", p.link.model, true);
  v("local_ip", p.local_ip, false);
  v("navdata_port", p.navdata_port, false);
  v("at_port", p.at_port, false);
  v("video_port", p.video_port, false);
  v("control_port", p.control_port, false);
  v("navdata_local_port", p.navdata_local_port, false);
  v("at_local_port", p.at_local_port, false);
  v("video_local_port", p.video_local_port, false);
  v("at_period_s", p.at_period_s, false);
  v("link_lost_timeout_s", p.link.link_lost_timeout_s, false);
  v("navdata_retrigger_period_s", p.link.navdata_retrigger_period_s, false);
  v("cmd_vel_timeout_s", p.link.cmd_vel_timeout_s, false);
  v("emergency_toggle_timeout_s", p.link.emergency_toggle_timeout_s, false);
  v("config_ack_timeout_s", p.link.handshake.ack_timeout_s, false);
  v("config_max_attempts", p.link.handshake.max_attempts, false);
  v("config_ctrl_resend_period_s", p.link.handshake.ctrl_resend_period_s, false);
  v("video_timeout_s", p.video_timeout_s, false);
  v("video_reconnect_period_s", p.video_reconnect_period_s, false);
  v("navdata_latency_s", p.navdata_latency_s, false);
  v("video_latency_s", p.video_latency_s, false);
  v("video_max_payload_bytes", p.video_max_payload_bytes, false);
  v("read_drone_config", p.read_drone_config, false);
  v("navdata_demo", p.link.navdata_demo, false);
  v("navdata_options", p.link.navdata_options, false);
  v("outdoor", p.link.outdoor, false);
  v("flight_without_shell", p.link.flight_without_shell, false);
  v("euler_angle_max_rad", p.link.euler_angle_max_rad, false);
  v("control_vz_max_mm_s", p.link.control_vz_max_mm_s, false);
  v("control_yaw_rad_s", p.link.control_yaw_rad_s, false);
  v("altitude_max_mm", p.link.altitude_max_mm, false);
  v("video_channel", p.link.video_channel, false);
  v("video_codec", p.link.video_codec, false);
  v("codec_fps", p.link.codec_fps, false);
  v("use_multiconfig", p.link.use_multiconfig, false);
  v("session_id", p.link.session_id, false);
  v("user_id", p.link.user_id, false);
  v("application_id", p.link.application_id, false);
  v("base_frame_id", p.base_frame_id, false);
  v("front_camera_frame_id", p.front_camera_frame_id, false);
  v("bottom_camera_frame_id", p.bottom_camera_frame_id, false);
  v("sonar_frame_id", p.sonar_frame_id, false);
  v("publish_tf", p.publish_tf, false);
  v("imu_orientation_stddev_rad", p.imu_orientation_stddev_rad, false);
  v("imu_angular_velocity_stddev_rad_s", p.imu_angular_velocity_stddev_rad_s, false);
  v("imu_linear_acceleration_stddev_m_s2", p.imu_linear_acceleration_stddev_m_s2, false);
  v("velocity_stddev_m_s", p.velocity_stddev_m_s, false);
  v("sonar_field_of_view_rad", p.sonar_field_of_view_rad, false);
  v("sonar_min_range_m", p.sonar_min_range_m, false);
  v("sonar_max_range_m", p.sonar_max_range_m, false);
  v("sonar_rate_hz", p.sonar_rate_hz, false);
  v("front_camera_info_url", p.front_camera_info_url, false);
  v("bottom_camera_info_url", p.bottom_camera_info_url, false);
  v("diagnostics_period_s", p.diagnostics_period_s, false);
  v("battery_warn_percent", p.battery_warn_percent, false);
}

// A static sensor mount in base_link (config/frames.yaml): translation in m, unit quaternion xyzw.
struct FrameMount
{
  std::string child_frame_id;
  std::array<double, 3> xyz_m{};
  std::array<double, 4> xyzw{{0.0, 0.0, 0.0, 1.0}};
  // Throws std::invalid_argument for a non-finite value or a quaternion whose norm is not 1 +- 1e-3.
  void validate() const;
};

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_DRIVER_PARAMS_H
