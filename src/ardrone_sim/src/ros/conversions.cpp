#include "ardrone_sim/ros/conversions.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <tf2_eigen/tf2_eigen.h>
#include <boost/make_shared.hpp>

#include "visual_map/camera_model.h"

namespace ardrone_sim
{
namespace
{
// Variance reported for a quantity whose noise source is off (never an exact zero, which
// sensor_msgs reads as "unknown").
constexpr double kTinyVariance = 1e-9;

geometry_msgs::Vector3 toVector3Msg(const Eigen::Vector3d& v)
{
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

Eigen::Quaterniond fromRpy(double roll, double pitch, double yaw)
{
  return Eigen::Quaterniond(visual_map::rotationFromRpy(roll, pitch, yaw));
}

template <std::size_t N>
void diagonal(boost::array<double, N>* cov, int dim, const Eigen::VectorXd& variances)
{
  cov->fill(0.0);
  for (int i = 0; i < variances.size(); ++i)
  {
    (*cov)[i * dim + i] = std::max(kTinyVariance, variances[i]);
  }
}

double var(bool on, double sigma)
{
  return on ? sigma * sigma : 0.0;
}
}  // namespace

ros::Time toRosTime(double time_s)
{
  return ros::Time(std::max(0.0, time_s));
}

TwistConversion fromTwistMsg(const geometry_msgs::Twist& t)
{
  return commandFromTwist(t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z);
}

ardrone_msgs::NavdataPtr toNavdataMsg(const SensorSample& s, const ros::Time& stamp)
{
  auto m = boost::make_shared<ardrone_msgs::Navdata>();
  m->header.stamp = stamp;
  m->header.frame_id = kBaseFrame;
  m->sequence = s.sequence;
  m->options_present = s.options_present;
  m->drone_time = s.drone_time_s;
  m->drone_time_raw = s.drone_time_raw;
  const uint32_t w = s.state_word;
  m->state = w;
  m->flying = (w & state_bits::kFly) != 0;
  m->video_enabled = (w & state_bits::kVideo) != 0;
  m->vision_enabled = (w & state_bits::kVision) != 0;
  m->altitude_control = (w & state_bits::kAltitudeControl) != 0;
  m->command_ack = false;
  m->camera_ready = (w & state_bits::kCamera) != 0;
  m->navdata_demo = false;
  m->navdata_bootstrap = false;
  m->battery_low = (w & state_bits::kBatteryLow) != 0;
  m->ultrasound_deaf = (w & state_bits::kUltrasoundDeaf) != 0;
  m->emergency = (w & state_bits::kEmergency) != 0;
  m->vision_defined = true;
  m->ctrl_state_major = s.ctrl_state_major;
  m->ctrl_state_minor = s.ctrl_state_minor;
  m->battery_percent = static_cast<float>(s.battery_percent);
  m->battery_voltage = static_cast<float>(s.battery_voltage_v);
  m->roll = s.roll_rad;
  m->pitch = s.pitch_rad;
  m->yaw = s.yaw_rad;
  m->altitude = static_cast<float>(s.altitude_m);
  m->velocity = toVector3Msg(s.velocity_mps);
  m->linear_acceleration = toVector3Msg(s.linear_acceleration_mps2);
  m->angular_velocity = toVector3Msg(s.angular_velocity_radps);
  m->accelerometer_temperature = static_cast<float>(s.accelerometer_temperature_k);
  m->altitude_vision = static_cast<float>(s.altitude_m);
  m->altitude_vz = static_cast<float>(s.altitude_vz_mps);
  m->altitude_sonar = static_cast<float>(s.sonar_valid ? s.sonar_range_m : 0.0);
  m->sonar_distance = m->altitude_sonar;
  if (s.has_magnetometer)
  {
    // Raw words in mG (the firmware's magneto_raw unit: 1 mG = 1e-7 T).
    for (int i = 0; i < 3; ++i)
    {
      m->magnetometer_raw[i] =
          static_cast<int16_t>(std::lround(std::clamp(s.magnetic_field_t[i] * 1e7, -32768.0, 32767.0)));
    }
    m->magnetic_field = toVector3Msg(s.magnetic_field_t);
    m->magnetic_field_rectified = toVector3Msg(s.magnetic_field_t);
    m->magneto_heading = static_cast<float>(s.magneto_heading_rad);
    m->magneto_calibration_ok = true;
  }
  if (s.has_pressure)
  {
    m->pressure = static_cast<float>(s.pressure_pa);
    m->temperature = static_cast<float>(s.temperature_c);
  }
  for (int i = 0; i < 4; ++i)
  {
    m->motor_pwm[i] = s.motor_pwm[i];
    m->motor_current[i] = static_cast<float>(s.motor_current_a[i]);
  }
  m->tags_count = 0;
  m->wifi_link_quality = 1.0f;
  m->video_frame_number = s.video_frame_number;
  return m;
}

sensor_msgs::ImuPtr toImuMsg(const SensorSample& s, const ros::Time& stamp, const NoiseParams& n)
{
  auto m = boost::make_shared<sensor_msgs::Imu>();
  m->header.stamp = stamp;
  m->header.frame_id = kBaseFrame;
  m->orientation = tf2::toMsg(fromRpy(s.roll_rad, s.pitch_rad, s.yaw_rad));
  const bool att = n.on(n.attitude.enabled);
  const double tilt_var = var(att, n.attitude.sigma_rad) + var(att, n.attitude.trim_sigma_rad);
  // Yaw: its drift grows without bound; report what a minute of drift amounts to.
  const double yaw_var =
      var(att, n.attitude.sigma_rad) + var(n.on(n.yaw_drift.enabled), 60.0 * n.yaw_drift.rate_sigma_radps);
  diagonal(&m->orientation_covariance, 3, Eigen::Vector3d(tilt_var, tilt_var, yaw_var));
  m->angular_velocity = toVector3Msg(s.angular_velocity_radps);
  const double gyro_var = var(n.on(n.imu.enabled), n.imu.gyro_sigma_radps);
  diagonal(&m->angular_velocity_covariance, 3, Eigen::Vector3d::Constant(gyro_var));
  m->linear_acceleration = toVector3Msg(s.linear_acceleration_mps2);
  const double accel_var = var(n.on(n.imu.enabled), n.imu.accel_sigma_mps2);
  diagonal(&m->linear_acceleration_covariance, 3, Eigen::Vector3d::Constant(accel_var));
  return m;
}

geometry_msgs::TwistWithCovarianceStampedPtr toVelocityMsg(const SensorSample& s, const ros::Time& stamp,
                                                           const NoiseParams& n)
{
  auto m = boost::make_shared<geometry_msgs::TwistWithCovarianceStamped>();
  m->header.stamp = stamp;
  m->header.frame_id = kBaseFrame;
  m->twist.twist.linear = toVector3Msg(s.velocity_mps);
  m->twist.twist.angular = toVector3Msg(s.angular_velocity_radps);
  // Per-axis variance of the velocity error: E|e|^2 / 2 = (variance + mean^2) / 2 of the norm.
  const bool vel = n.on(n.velocity.enabled);
  const double vxy_var =
      vel ? 0.5 * (n.velocity.norm_variance_m2ps2 + n.velocity.mean_abs_mps * n.velocity.mean_abs_mps) : 0.0;
  const double vz_var = var(vel, n.velocity.vertical_sigma_mps);
  const double gyro_var = var(n.on(n.imu.enabled), n.imu.gyro_sigma_radps);
  Eigen::VectorXd v(6);
  v << vxy_var, vxy_var, vz_var, gyro_var, gyro_var, gyro_var;
  diagonal(&m->twist.covariance, 6, v);
  return m;
}

sensor_msgs::RangePtr toRangeMsg(const SensorSample& s, const ros::Time& stamp, const SonarParams& sonar)
{
  auto m = boost::make_shared<sensor_msgs::Range>();
  m->header.stamp = stamp;
  m->header.frame_id = kSonarFrame;
  m->radiation_type = sensor_msgs::Range::ULTRASOUND;
  m->field_of_view = static_cast<float>(2.0 * sonar.cone_half_angle_rad);
  m->min_range = static_cast<float>(sonar.min_range_m);
  m->max_range = static_cast<float>(sonar.max_range_m);
  m->range = s.sonar_valid ? static_cast<float>(s.sonar_range_m) : std::numeric_limits<float>::infinity();
  return m;
}

sensor_msgs::MagneticFieldPtr toMagneticFieldMsg(const SensorSample& s, const ros::Time& stamp, const NoiseParams& n)
{
  auto m = boost::make_shared<sensor_msgs::MagneticField>();
  m->header.stamp = stamp;
  m->header.frame_id = kBaseFrame;
  m->magnetic_field = toVector3Msg(s.magnetic_field_t);
  diagonal(&m->magnetic_field_covariance, 3,
           Eigen::Vector3d::Constant(var(n.on(n.magnetometer.enabled), n.magnetometer.sigma_t)));
  return m;
}

nav_msgs::OdometryPtr toOdometryMsg(const DroneState& truth, const ros::Time& stamp)
{
  auto m = boost::make_shared<nav_msgs::Odometry>();
  m->header.stamp = stamp;
  m->header.frame_id = kMapFrame;
  m->child_frame_id = kBaseFrame;
  m->pose.pose.position.x = truth.position_m.x();
  m->pose.pose.position.y = truth.position_m.y();
  m->pose.pose.position.z = truth.position_m.z();
  m->pose.pose.orientation = tf2::toMsg(Eigen::Quaterniond(truth.rotation()));
  m->twist.twist.linear = toVector3Msg(truth.bodyVelocity());
  m->twist.twist.angular = toVector3Msg(truth.angular_velocity_radps);
  return m;
}

geometry_msgs::TransformStamped toTransformMsg(const Eigen::Isometry3d& T, const std::string& parent,
                                               const std::string& child, const ros::Time& stamp)
{
  geometry_msgs::TransformStamped m = tf2::eigenToTransform(T);
  m.header.stamp = stamp;
  m.header.frame_id = parent;
  m.child_frame_id = child;
  return m;
}

sensor_msgs::ImagePtr toImageMsg(const CameraFrame& frame, const std::string& frame_id)
{
  auto m = boost::make_shared<sensor_msgs::Image>();
  m->header.stamp = toRosTime(frame.capture_time_s);
  m->header.frame_id = frame_id;
  m->header.seq = frame.frame_number;
  m->height = static_cast<uint32_t>(frame.image_rgb.rows);
  m->width = static_cast<uint32_t>(frame.image_rgb.cols);
  m->encoding = "rgb8";
  m->is_bigendian = 0;
  m->step = m->width * 3;
  m->data.resize(static_cast<std::size_t>(m->step) * m->height);
  for (int r = 0; r < frame.image_rgb.rows; ++r)
  {
    std::memcpy(&m->data[static_cast<std::size_t>(r) * m->step], frame.image_rgb.ptr(r), m->step);
  }
  return m;
}

sensor_msgs::CameraInfoPtr toCameraInfoMsg(const visual_map::PinholeCamera& camera, const ros::Time& stamp,
                                           const std::string& frame_id)
{
  const visual_map::CameraIntrinsics& in = camera.intrinsics();
  auto m = boost::make_shared<sensor_msgs::CameraInfo>();
  m->header.stamp = stamp;
  m->header.frame_id = frame_id;
  m->width = static_cast<uint32_t>(in.width_px);
  m->height = static_cast<uint32_t>(in.height_px);
  m->distortion_model = "plumb_bob";
  m->D.assign(in.distortion.begin(), in.distortion.end());
  m->K = {in.fx, 0.0, in.cx, 0.0, in.fy, in.cy, 0.0, 0.0, 1.0};
  m->R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  m->P = {in.fx, 0.0, in.cx, 0.0, 0.0, in.fy, in.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return m;
}

}  // namespace ardrone_sim
