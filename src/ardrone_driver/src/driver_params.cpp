#include "ardrone_driver/driver_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ardrone_protocol/net.h"

namespace ardrone_driver
{
namespace
{
void require(bool ok, const std::string& message)
{
  if (!ok)
  {
    throw std::invalid_argument(message);
  }
}

void requirePort(int port, const char* name, bool allow_zero)
{
  require((allow_zero ? port >= 0 : port >= 1) && port <= 65535, std::string(name) + " must be a UDP/TCP port in [" +
                                                                     (allow_zero ? "0" : "1") + ", 65535], got " +
                                                                     std::to_string(port));
}

void requireIp(const std::string& ip, const char* name)
{
  try
  {
    ardrone_protocol::makeEndpoint(ip, 0);
  }
  catch (const std::invalid_argument&)
  {
    throw std::invalid_argument(std::string(name) + " must be a dotted-quad IPv4 address, got '" + ip + "'");
  }
}

void requireStddev(const std::array<double, 3>& s, const char* name)
{
  for (double v : s)
  {
    require(std::isfinite(v) && v > 0.0, std::string(name) + " must hold three finite values > 0");
  }
}

void requireFrame(const std::string& id, const char* name)
{
  require(!id.empty() && id.find(' ') == std::string::npos && id[0] != '/',
          std::string(name) + " must be a non-empty frame id without spaces or leading '/', got '" + id + "'");
}
}  // namespace

void declareDriverParams(ardrone_common::ParamSchema* schema, DriverParams* p)
{
  ardrone_common::ParamSchema& s = *schema;
  DroneLink::Params& l = p->link;
  s.add("drone_ip", p->drone_ip).required().doc("the drone's IPv4 address");
  s.add("model", l.model).required().doc("AR.Drone 1 or 2");
  s.add("local_ip", p->local_ip).doc("address the driver's sockets bind to");
  s.add("navdata_port", p->navdata_port).doc("drone's navdata port, UDP");
  s.add("at_port", p->at_port).doc("drone's AT port, UDP");
  s.add("video_port", p->video_port).doc("drone's video port, TCP on 2.0, UDP on 1.0");
  s.add("control_port", p->control_port).doc("drone's control port, TCP");
  s.add("navdata_local_port", p->navdata_local_port).doc("local navdata port, 0 = ephemeral");
  s.add("at_local_port", p->at_local_port).doc("local AT port, 0 = ephemeral");
  s.add("video_local_port", p->video_local_port).doc("local UDP video port (1.0), 0 = ephemeral");
  s.add("at_period_s", p->at_period_s).unit("s").doc("AT keep-alive period");
  s.add("link_lost_timeout_s", l.link_lost_timeout_s).unit("s").doc("no navdata this long: link lost");
  s.add("navdata_retrigger_period_s", l.navdata_retrigger_period_s).unit("s").doc("navdata trigger period");
  s.add("cmd_vel_timeout_s", l.cmd_vel_timeout_s).unit("s").doc("no cmd_vel this long: hover");
  s.add("emergency_toggle_timeout_s", l.emergency_toggle_timeout_s).unit("s").doc("REF SELECT held at most");
  s.add("config_ack_timeout_s", l.handshake.ack_timeout_s).unit("s").doc("wait for the config ACK bit");
  s.add("config_max_attempts", l.handshake.max_attempts).doc("sends of one config entry");
  s.add("config_ctrl_resend_period_s", l.handshake.ctrl_resend_period_s).unit("s").doc("AT*CTRL=5 resend period");
  s.add("video_timeout_s", p->video_timeout_s).unit("s").doc("no video bytes this long: reconnect");
  s.add("video_reconnect_period_s", p->video_reconnect_period_s).unit("s").doc("wait between video connections");
  s.add("navdata_latency_s", p->navdata_latency_s).unit("s").doc("subtracted from navdata arrival stamps");
  s.add("video_latency_s", p->video_latency_s).unit("s").doc("subtracted from image arrival stamps");
  s.add("video_max_payload_bytes", p->video_max_payload_bytes).unit("B").doc("larger PaVE payloads refused");
  s.add("read_drone_config", p->read_drone_config).doc("fetch the configuration dump once connected");
  s.add("navdata_demo", l.navdata_demo).doc("general:navdata_demo (true: 15 Hz demo)");
  s.add("navdata_options", l.navdata_options).doc("general:navdata_options bitmask");
  s.add("outdoor", l.outdoor).doc("control:outdoor");
  s.add("flight_without_shell", l.flight_without_shell).doc("control:flight_without_shell");
  s.add("euler_angle_max_rad", l.euler_angle_max_rad).unit("rad").doc("control:euler_angle_max");
  s.add("control_vz_max_mm_s", l.control_vz_max_mm_s).unit("mm/s").doc("control:control_vz_max");
  s.add("control_yaw_rad_s", l.control_yaw_rad_s).unit("rad/s").doc("control:control_yaw");
  s.add("altitude_max_mm", l.altitude_max_mm).unit("mm").doc("control:altitude_max");
  s.add("video_channel", l.video_channel).doc("video:video_channel, 0 front, 1 bottom");
  s.add("video_codec", l.video_codec).doc("video:video_codec");
  s.add("codec_fps", l.codec_fps).unit("fps").doc("video:codec_fps");
  s.add("use_multiconfig", l.use_multiconfig).doc("write the multiconfig ids and the custom keys");
  s.add("session_id", l.session_id).doc("multiconfig session id, \"\" = random");
  s.add("user_id", l.user_id).doc("multiconfig user id");
  s.add("application_id", l.application_id).doc("multiconfig application id");
  s.add("base_frame_id", p->base_frame_id).doc("frame of the IMU, velocity and mounts");
  s.add("front_camera_frame_id", p->front_camera_frame_id).doc("front camera optical frame");
  s.add("bottom_camera_frame_id", p->bottom_camera_frame_id).doc("bottom camera optical frame");
  s.add("sonar_frame_id", p->sonar_frame_id).doc("sonar frame");
  s.add("publish_tf", p->publish_tf).doc("broadcast the static mounts");
  s.add("imu_orientation_stddev_rad", p->imu_orientation_stddev_rad).unit("rad").doc("1-sigma, x y z");
  s.add("imu_angular_velocity_stddev_rad_s", p->imu_angular_velocity_stddev_rad_s).unit("rad/s").doc("1-sigma");
  s.add("imu_linear_acceleration_stddev_m_s2", p->imu_linear_acceleration_stddev_m_s2).unit("m/s^2").doc("1-sigma");
  s.add("velocity_stddev_m_s", p->velocity_stddev_m_s).unit("m/s").doc("1-sigma, x y z");
  s.add("sonar_field_of_view_rad", p->sonar_field_of_view_rad).unit("rad").doc("sensor_msgs/Range field of view");
  s.add("sonar_min_range_m", p->sonar_min_range_m).unit("m").doc("sensor_msgs/Range min_range");
  s.add("sonar_max_range_m", p->sonar_max_range_m).unit("m").doc("sensor_msgs/Range max_range");
  s.add("sonar_rate_hz", p->sonar_rate_hz).unit("Hz").doc("/ardrone/sonar at most this often, 0 = every packet");
  s.add("front_camera_info_url", p->front_camera_info_url).doc("camera_info_manager URL");
  s.add("bottom_camera_info_url", p->bottom_camera_info_url).doc("camera_info_manager URL");
  s.add("diagnostics_period_s", p->diagnostics_period_s).unit("s").doc("/diagnostics period");
  s.add("battery_warn_percent", p->battery_warn_percent).unit("%").doc("battery diagnostics warn below");
}

void DriverParams::validate() const
{
  requireIp(drone_ip, "drone_ip");
  requireIp(local_ip, "local_ip");
  requirePort(navdata_port, "navdata_port", false);
  requirePort(at_port, "at_port", false);
  requirePort(video_port, "video_port", false);
  requirePort(control_port, "control_port", false);
  requirePort(navdata_local_port, "navdata_local_port", true);
  requirePort(at_local_port, "at_local_port", true);
  requirePort(video_local_port, "video_local_port", true);
  require(at_period_s >= 0.005 && at_period_s <= 0.03,
          "at_period_s must be in [0.005, 0.03] s (the drone wants AT traffic at least every 30 ms), got " +
              std::to_string(at_period_s));
  require(video_timeout_s > 0.0 && video_timeout_s <= 30.0,
          "video_timeout_s must be in (0, 30] s, got " + std::to_string(video_timeout_s));
  require(video_reconnect_period_s > 0.0 && video_reconnect_period_s <= 30.0,
          "video_reconnect_period_s must be in (0, 30] s, got " + std::to_string(video_reconnect_period_s));
  require(navdata_latency_s >= 0.0 && navdata_latency_s <= 1.0,
          "navdata_latency_s must be in [0, 1] s, got " + std::to_string(navdata_latency_s));
  require(video_latency_s >= 0.0 && video_latency_s <= 1.0,
          "video_latency_s must be in [0, 1] s, got " + std::to_string(video_latency_s));
  require(video_max_payload_bytes >= 1024 && video_max_payload_bytes <= (64 << 20),
          "video_max_payload_bytes must be in [1024, 67108864], got " + std::to_string(video_max_payload_bytes));
  requireFrame(base_frame_id, "base_frame_id");
  requireFrame(front_camera_frame_id, "front_camera_frame_id");
  requireFrame(bottom_camera_frame_id, "bottom_camera_frame_id");
  requireFrame(sonar_frame_id, "sonar_frame_id");
  requireStddev(imu_orientation_stddev_rad, "imu_orientation_stddev_rad");
  requireStddev(imu_angular_velocity_stddev_rad_s, "imu_angular_velocity_stddev_rad_s");
  requireStddev(imu_linear_acceleration_stddev_m_s2, "imu_linear_acceleration_stddev_m_s2");
  requireStddev(velocity_stddev_m_s, "velocity_stddev_m_s");
  require(sonar_field_of_view_rad > 0.0 && sonar_field_of_view_rad < M_PI,
          "sonar_field_of_view_rad must be in (0, pi) rad, got " + std::to_string(sonar_field_of_view_rad));
  require(sonar_min_range_m >= 0.0 && sonar_min_range_m < sonar_max_range_m && sonar_max_range_m <= 20.0,
          "sonar ranges must satisfy 0 <= sonar_min_range_m < sonar_max_range_m <= 20 m, got " +
              std::to_string(sonar_min_range_m) + " and " + std::to_string(sonar_max_range_m));
  require(sonar_rate_hz >= 0.0 && sonar_rate_hz <= 200.0,
          "sonar_rate_hz must be in [0, 200] Hz (0 = every navdata packet), got " + std::to_string(sonar_rate_hz));
  require(diagnostics_period_s >= 0.05 && diagnostics_period_s <= 5.0,
          "diagnostics_period_s must be in [0.05, 5] s, got " + std::to_string(diagnostics_period_s));
  require(battery_warn_percent >= 0.0 && battery_warn_percent <= 100.0,
          "battery_warn_percent must be in [0, 100], got " + std::to_string(battery_warn_percent));
  link.validate();
}

void FrameMount::validate() const
{
  require(!child_frame_id.empty(), "frame mount without a child frame id");
  double n2 = 0.0;
  for (double v : xyz_m)
  {
    require(std::isfinite(v), "frames/" + child_frame_id + "/xyz must be finite");
  }
  for (double v : xyzw)
  {
    require(std::isfinite(v), "frames/" + child_frame_id + "/xyzw must be finite");
    n2 += v * v;
  }
  require(std::fabs(std::sqrt(n2) - 1.0) < 1e-3,
          "frames/" + child_frame_id + "/xyzw must be a unit quaternion, norm is " + std::to_string(std::sqrt(n2)));
}

}  // namespace ardrone_driver
