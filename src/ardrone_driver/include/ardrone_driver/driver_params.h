#ifndef ARDRONE_DRIVER_DRIVER_PARAMS_H
#define ARDRONE_DRIVER_DRIVER_PARAMS_H

#include <array>
#include <string>

#include "ardrone_common/param_schema.h"
#include "ardrone_driver/drone_link.h"

namespace ardrone_driver
{
// Every parameter of ardrone_driver_node (documented key by key in config/driver.yaml). The
// protocol-session part lives in `link` (DroneLink::Params); declareDriverParams() maps the flat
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

// Declares every parameter of ardrone_driver_node once on `schema` (ardrone_common's parameter
// schema): key, type (the field's), unit, whether it is required (no safe default), bound to p's
// fields; config/driver.yaml documents each key with its range. The accepted ranges are
// DriverParams::validate()'s and DroneLink::Params::validate()'s (the protocol's, docs/PROTOCOL.md
// §3.2). The schema holds references to p: it must not outlive it.
void declareDriverParams(ardrone_common::ParamSchema* schema, DriverParams* p);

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
