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
