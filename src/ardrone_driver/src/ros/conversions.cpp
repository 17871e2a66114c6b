#include "ardrone_driver/ros/conversions.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <sensor_msgs/image_encodings.h>

#include "ardrone_protocol/ardrone1_camera.h"

namespace ardrone_driver
{
namespace
{
constexpr double kDegToRad = M_PI / 180.0;
constexpr double kMilliGaussToTesla = 1e-7;  // 1 G = 1e-4 T
constexpr double kUnknownVariance = 1e6;

double mdegToRad(double mdeg)
{
  return mdeg * 1e-3 * kDegToRad;
}

void setVector(geometry_msgs::Vector3& v, double x, double y, double z)
{
  v.x = x;
  v.y = y;
  v.z = z;
}

// Drone (x fwd, y right, z down) vector -> REP-103, scaled.
void fromDroneAxes(geometry_msgs::Vector3& v, const std::array<float, 3>& d, double scale)
{
  setVector(v, d[0] * scale, -d[1] * scale, -d[2] * scale);
}

template <size_t N>
void setDiagonal(boost::array<double, N * N>& cov, const std::array<double, N>& stddev)
{
  std::fill(cov.begin(), cov.end(), 0.0);
  for (size_t i = 0; i < N; ++i)
  {
    cov[i * N + i] = stddev[i] * stddev[i];
  }
}
}  // namespace

std::array<double, 4> quaternionFromRpy(double roll, double pitch, double yaw)
{
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
          cr * cp * cy + sr * sp * sy};
}

ardrone_msgs::Navdata toNavdataMsg(const ardrone_protocol::NavdataPacket& p, const ros::Time& stamp,
                                   const std::string& frame_id)
{
  ardrone_msgs::Navdata m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id;
  m.sequence = p.sequence;
  m.options_present = p.options_present;
  if (p.time)
  {
    m.drone_time_raw = p.time->time_raw;
    m.drone_time = ardrone_protocol::droneTimeSeconds(p.time->time_raw);
  }
  m.state = p.state;
  m.flying = p.hasState(ardrone_protocol::kStateFlying);
  m.video_enabled = p.hasState(ardrone_protocol::kStateVideo);
  m.vision_enabled = p.hasState(ardrone_protocol::kStateVision);
  m.altitude_control = p.hasState(ardrone_protocol::kStateAltitude);
  m.command_ack = p.hasState(ardrone_protocol::kStateCommandAck);
  m.camera_ready = p.hasState(ardrone_protocol::kStateCamera);
  m.navdata_demo = p.hasState(ardrone_protocol::kStateNavdataDemo);
  m.navdata_bootstrap = p.hasState(ardrone_protocol::kStateNavdataBootstrap);
  m.motors_problem = p.hasState(ardrone_protocol::kStateMotors);
  m.com_lost = p.hasState(ardrone_protocol::kStateComLost);
  m.software_fault = p.hasState(ardrone_protocol::kStateSoftwareFault);
  m.battery_low = p.hasState(ardrone_protocol::kStateVbatLow);
  m.user_emergency = p.hasState(ardrone_protocol::kStateUserEmergency);
  m.magneto_needs_calibration = p.hasState(ardrone_protocol::kStateMagnetoNeedsCalib);
  m.angles_out_of_range = p.hasState(ardrone_protocol::kStateAnglesOutOfRange);
  m.wind_too_strong = p.hasState(ardrone_protocol::kStateWind);
  m.ultrasound_deaf = p.hasState(ardrone_protocol::kStateUltrasound);
  m.cutout = p.hasState(ardrone_protocol::kStateCutout);
  m.com_watchdog = p.hasState(ardrone_protocol::kStateComWatchdog);
  m.emergency = p.hasState(ardrone_protocol::kStateEmergency);
  m.vision_defined = p.vision_defined != 0;

  if (p.demo)
  {
    const ardrone_protocol::NavdataDemo& d = *p.demo;
    m.ctrl_state_major = static_cast<uint16_t>(d.ctrl_state >> 16);
    m.ctrl_state_minor = static_cast<uint16_t>(d.ctrl_state & 0xFFFF);
    m.battery_percent = static_cast<float>(d.battery_percent);
    m.roll = mdegToRad(d.phi_mdeg);
    m.pitch = -mdegToRad(d.theta_mdeg);
    m.yaw = -mdegToRad(d.psi_mdeg);
    m.altitude = static_cast<float>(d.altitude_mm * 1e-3);
    setVector(m.velocity, d.vx_mm_s * 1e-3, -d.vy_mm_s * 1e-3, -d.vz_mm_s * 1e-3);
  }
  if (p.raw_measures)
  {
    const ardrone_protocol::NavdataRawMeasures& r = *p.raw_measures;
    m.battery_voltage = static_cast<float>(r.vbat_raw_mv * 1e-3);
    m.sonar_echo_start = r.us_debut_echo;
    m.sonar_echo_end = r.us_fin_echo;
    m.sonar_echo_association = r.us_association_echo;
    m.sonar_echo_distance = r.us_distance_echo;
    m.sonar_curve_time = r.us_courbe_temps;
    m.sonar_curve_value = r.us_courbe_valeur;
    m.sonar_curve_reference = r.us_courbe_ref;
    m.sonar_flag_echo_ini = r.flag_echo_ini;
    m.sonar_echo_count = r.nb_echo;
    m.sonar_echo_sum = r.sum_echo;
    m.sonar_distance = static_cast<float>(r.alt_temp_raw_mm * 1e-3);
  }
  if (p.phys_measures)
  {
    const ardrone_protocol::NavdataPhysMeasures& ph = *p.phys_measures;
    fromDroneAxes(m.linear_acceleration, ph.phys_accs_mg, kGravity * 1e-3);
    fromDroneAxes(m.angular_velocity, ph.phys_gyros_deg_s, kDegToRad);
    // The field is labelled K by node-ar-drone, but the capture reads 45.3 next to the
    // barometer's 43.5 deg C: it is deg C, converted here to the message's K.
    m.accelerometer_temperature = static_cast<float>(ph.accs_temp_k + 273.15);
  }
  if (p.altitude)
  {
    const ardrone_protocol::NavdataAltitude& a = *p.altitude;
    m.altitude_vision = static_cast<float>(a.altitude_vision_mm * 1e-3);
    m.altitude_vz = static_cast<float>(a.altitude_vz_mm_s * 1e-3);
    m.altitude_reference = static_cast<float>(a.altitude_ref_mm * 1e-3);
    m.altitude_sonar = static_cast<float>(a.altitude_raw_mm * 1e-3);
  }
  if (p.magneto)
  {
    const ardrone_protocol::NavdataMagneto& g = *p.magneto;
    for (size_t i = 0; i < 3; ++i)
    {
      m.magnetometer_raw[i] = g.m_raw[i];
    }
    fromDroneAxes(m.magnetic_field, g.magneto_raw_mg, kMilliGaussToTesla);
    fromDroneAxes(m.magnetic_field_rectified, g.magneto_rectified_mg, kMilliGaussToTesla);
    m.magneto_heading = static_cast<float>(-g.heading_fusion_unwrapped_deg * kDegToRad);
    m.magneto_calibration_ok = g.magneto_calibration_ok != 0;
  }
  if (p.pressure_raw)
  {
    m.pressure = static_cast<float>(p.pressure_raw->pressure_pa);
    m.temperature = static_cast<float>(p.pressure_raw->temperature_0p1_c * 0.1);
  }
  if (p.wind_speed)
  {
    m.wind_speed = p.wind_speed->wind_speed_m_s;
    m.wind_angle = p.wind_speed->wind_angle_rad;
    m.wind_compensation_pitch = -p.wind_speed->wind_compensation_theta_rad;
    m.wind_compensation_roll = p.wind_speed->wind_compensation_phi_rad;
  }
  if (p.pwm)
  {
    for (size_t i = 0; i < 4; ++i)
    {
      m.motor_pwm[i] = p.pwm->motor[i];
      m.motor_current[i] = static_cast<float>(p.pwm->current_motor_ma[i] * 1e-3);
    }
  }
  if (p.vision_detect)
  {
    const ardrone_protocol::NavdataVisionDetect& v = *p.vision_detect;
    const size_t n = std::min<size_t>(v.nb_detected, ardrone_protocol::NavdataVisionDetect::kMaxDetections);
    m.tags_count = static_cast<uint32_t>(n);
    for (size_t i = 0; i < n; ++i)
    {
      m.tags_type.push_back(v.type[i]);
      m.tags_xc.push_back(static_cast<float>(v.xc[i] * 1e-3));
      m.tags_yc.push_back(static_cast<float>(v.yc[i] * 1e-3));
      m.tags_width.push_back(static_cast<float>(v.width[i] * 1e-3));
      m.tags_height.push_back(static_cast<float>(v.height[i] * 1e-3));
      m.tags_orientation.push_back(static_cast<float>(v.orientation_angle_deg[i] * kDegToRad));
      m.tags_distance.push_back(static_cast<float>(v.dist_cm[i] * 1e-2));
    }
  }
  if (p.wifi)
  {
    m.wifi_link_quality = static_cast<float>(p.wifi->link_quality);
  }
  if (p.hdvideo_stream)
  {
    m.video_frame_number = p.hdvideo_stream->frame_number;
  }
  return m;
}

bool toImuMsg(const ardrone_protocol::NavdataPacket& p, const ros::Time& stamp, const std::string& frame_id,
              const std::array<double, 3>& orientation_stddev_rad, const std::array<double, 3>& gyro_stddev_rad_s,
              const std::array<double, 3>& accel_stddev_m_s2, sensor_msgs::Imu& out)
{
  if (!p.demo)
  {
    return false;
  }
  out.header.stamp = stamp;
  out.header.frame_id = frame_id;
  const std::array<double, 4> q =
      quaternionFromRpy(mdegToRad(p.demo->phi_mdeg), -mdegToRad(p.demo->theta_mdeg), -mdegToRad(p.demo->psi_mdeg));
  out.orientation.x = q[0];
  out.orientation.y = q[1];
  out.orientation.z = q[2];
  out.orientation.w = q[3];
  setDiagonal<3>(out.orientation_covariance, orientation_stddev_rad);
  if (p.phys_measures)
  {
    fromDroneAxes(out.angular_velocity, p.phys_measures->phys_gyros_deg_s, kDegToRad);
    fromDroneAxes(out.linear_acceleration, p.phys_measures->phys_accs_mg, kGravity * 1e-3);
    setDiagonal<3>(out.angular_velocity_covariance, gyro_stddev_rad_s);
    setDiagonal<3>(out.linear_acceleration_covariance, accel_stddev_m_s2);
  }
  else
  {
    setVector(out.angular_velocity, 0, 0, 0);
    setVector(out.linear_acceleration, 0, 0, 0);
    std::fill(out.angular_velocity_covariance.begin(), out.angular_velocity_covariance.end(), 0.0);
    std::fill(out.linear_acceleration_covariance.begin(), out.linear_acceleration_covariance.end(), 0.0);
    out.angular_velocity_covariance[0] = -1.0;
    out.linear_acceleration_covariance[0] = -1.0;
  }
  return true;
}

bool toVelocityMsg(const ardrone_protocol::NavdataPacket& p, const ros::Time& stamp, const std::string& frame_id,
                   const std::array<double, 3>& stddev_m_s, geometry_msgs::TwistWithCovarianceStamped& out)
{
  if (!p.demo)
  {
    return false;
  }
  out.header.stamp = stamp;
  out.header.frame_id = frame_id;
  setVector(out.twist.twist.linear, p.demo->vx_mm_s * 1e-3, -p.demo->vy_mm_s * 1e-3, -p.demo->vz_mm_s * 1e-3);
  setVector(out.twist.twist.angular, 0, 0, 0);
  std::fill(out.twist.covariance.begin(), out.twist.covariance.end(), 0.0);
  for (size_t i = 0; i < 3; ++i)
  {
    out.twist.covariance[i * 6 + i] = stddev_m_s[i] * stddev_m_s[i];
    out.twist.covariance[(i + 3) * 6 + (i + 3)] = kUnknownVariance;
  }
  return true;
}

bool toRangeMsg(const ardrone_protocol::NavdataPacket& p, const ros::Time& stamp, const std::string& frame_id,
                double field_of_view_rad, double min_range_m, double max_range_m, sensor_msgs::Range& out)
{
  double range_m = 0.0;
  if (p.altitude)
  {
    range_m = p.altitude->altitude_raw_mm * 1e-3;
  }
  else if (p.raw_measures)
  {
    range_m = p.raw_measures->alt_temp_raw_mm * 1e-3;
  }
  else
  {
    return false;
  }
  out.header.stamp = stamp;
  out.header.frame_id = frame_id;
  out.radiation_type = sensor_msgs::Range::ULTRASOUND;
  out.field_of_view = static_cast<float>(field_of_view_rad);
  out.min_range = static_cast<float>(min_range_m);
  out.max_range = static_cast<float>(max_range_m);
  out.range = static_cast<float>(range_m);
  return true;
}

bool toMagneticFieldMsg(const ardrone_protocol::NavdataPacket& p, const ros::Time& stamp, const std::string& frame_id,
                        sensor_msgs::MagneticField& out)
{
  if (!p.magneto)
  {
    return false;
  }
  out.header.stamp = stamp;
  out.header.frame_id = frame_id;
  fromDroneAxes(out.magnetic_field, p.magneto->magneto_raw_mg, kMilliGaussToTesla);
  std::fill(out.magnetic_field_covariance.begin(), out.magnetic_field_covariance.end(), 0.0);
  return true;
}

void toImageMsg(DecodedImage& image, const ros::Time& stamp, const std::string& frame_id, sensor_msgs::Image& out)
{
  out.header.stamp = stamp;
  out.header.frame_id = frame_id;
  out.width = image.width;
  out.height = image.height;
  out.encoding = sensor_msgs::image_encodings::RGB8;
  out.is_bigendian = 0;
  out.step = image.width * 3;
  out.data = std::move(image.rgb);
  image.rgb.clear();
}

bool toArdrone1ViewCameraInfo(int channel, bool bottom, int picture_width, int picture_height,
                              sensor_msgs::CameraInfo& info)
{
  ardrone_protocol::Ardrone1ViewGeometry g;
  if (!ardrone_protocol::ardrone1ViewGeometry(channel, bottom, picture_width, picture_height, g))
  {
    return false;
  }
  if (info.width == 0 || info.height == 0)
  {
    info.width = static_cast<uint32_t>(g.width);
    info.height = static_cast<uint32_t>(g.height);
    return true;
  }
  if (info.width != static_cast<uint32_t>(g.camera_width) || info.height != static_cast<uint32_t>(g.camera_height))
  {
    return false;
  }
  ardrone_protocol::ardrone1ViewIntrinsics(g, info.K.data(), info.P.data(), info.K.data(), info.P.data());
  info.width = static_cast<uint32_t>(g.width);
  info.height = static_cast<uint32_t>(g.height);
  info.roi = sensor_msgs::RegionOfInterest();  // the whole (new) image
  return true;
}

}  // namespace ardrone_driver
