#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ardrone_driver/ros/conversions.h"
#include "ardrone_protocol/navdata.h"

namespace ardrone_driver
{
namespace
{
constexpr double kDeg = M_PI / 180.0;

ardrone_protocol::NavdataPacket capture()
{
  std::ifstream in(std::string(ARDRONE_DRIVER_TEST_DATA) + "/navdata.bin", std::ios::binary);
  const std::vector<uint8_t> d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ardrone_protocol::NavdataPacket p;
  EXPECT_EQ(ardrone_protocol::decodeNavdata(d.data(), d.size(), p), ardrone_protocol::NavdataStatus::kOk);
  return p;
}

TEST(Conversions, NavdataInSiAndRep103)
{
  const ardrone_protocol::NavdataPacket p = capture();
  const ardrone_msgs::Navdata m = toNavdataMsg(p, ros::Time(100, 5), "base_link");
  EXPECT_EQ(m.header.stamp, ros::Time(100, 5));
  EXPECT_EQ(m.header.frame_id, "base_link");
  EXPECT_EQ(m.sequence, 300711u);
  EXPECT_EQ(m.state, 0x4F8000D0u);
  EXPECT_TRUE(m.command_ack);
  EXPECT_TRUE(m.com_watchdog);
  EXPECT_TRUE(m.altitude_control);
  EXPECT_FALSE(m.flying);
  EXPECT_TRUE(m.vision_defined);
  EXPECT_EQ(m.ctrl_state_major, ardrone_msgs::Navdata::CTRL_LANDED);
  EXPECT_NEAR(m.drone_time, 362.979125, 1e-9);
  EXPECT_FLOAT_EQ(m.battery_percent, 50.0f);
  EXPECT_NEAR(m.battery_voltage, 11.686, 1e-6);
  // Drone phi 0.55 deg, theta 2.974 deg nose up, psi 1.933 deg clockwise -> REP-103 signs.
  EXPECT_NEAR(m.roll, 0.550 * kDeg, 1e-9);
  EXPECT_NEAR(m.pitch, -2.974 * kDeg, 1e-9);
  EXPECT_NEAR(m.yaw, -1.933 * kDeg, 1e-9);
  EXPECT_NEAR(m.altitude, 0.0, 1e-9);
  EXPECT_NEAR(m.velocity.x, 0.05853077e-3, 1e-10);
  EXPECT_NEAR(m.velocity.y, 0.88179791e-3, 1e-10);  // drone y right -> REP-103 y left
  EXPECT_NEAR(m.velocity.z, 0.0, 1e-12);
  // Accelerometer: mg -> m/s^2, z flipped to up: the 0.94 g at rest reads +9.24 m/s^2.
  EXPECT_NEAR(m.linear_acceleration.x, 80.297096 * 9.80665e-3, 1e-6);
  EXPECT_NEAR(m.linear_acceleration.y, 33.318604 * 9.80665e-3, 1e-6);
  EXPECT_NEAR(m.linear_acceleration.z, 942.52832 * 9.80665e-3, 1e-5);
  EXPECT_NEAR(m.angular_velocity.x, -0.11236488 * kDeg, 1e-9);
  EXPECT_NEAR(m.angular_velocity.y, -0.06872135 * kDeg, 1e-9);
  EXPECT_NEAR(m.angular_velocity.z, -0.06200998 * kDeg, 1e-9);
  EXPECT_NEAR(m.accelerometer_temperature, 45.3093 + 273.15, 1e-3);
  EXPECT_NEAR(m.altitude_sonar, 0.243, 1e-6);
  EXPECT_NEAR(m.altitude_vision, 0.243, 1e-6);
  EXPECT_NEAR(m.sonar_distance, 0.243, 1e-6);
  EXPECT_EQ(m.sonar_echo_association, 3758u);
  EXPECT_EQ(m.sonar_echo_sum, 3539193u);
  // Magnetometer: 189 mG = 18.9 uT; y and z flipped.
  EXPECT_EQ(m.magnetometer_raw[0], 30);
  EXPECT_NEAR(m.magnetic_field.x, 189.0e-7, 1e-12);
  EXPECT_NEAR(m.magnetic_field.y, 100.8984375e-7, 1e-12);
  EXPECT_NEAR(m.magnetic_field.z, 278.4375e-7, 1e-12);
  EXPECT_NEAR(m.magneto_heading, -1.9333557 * kDeg, 1e-7);
  EXPECT_NEAR(m.magneto_heading, m.yaw, 1e-4);  // fused heading = demo yaw
  EXPECT_TRUE(m.magneto_calibration_ok);
  EXPECT_FLOAT_EQ(m.pressure, 101586.0f);
  EXPECT_NEAR(m.temperature, 43.5, 1e-5);
  EXPECT_EQ(m.tags_count, 0u);
  EXPECT_TRUE(m.tags_xc.empty());
  EXPECT_EQ(m.motor_pwm[0], 0);
  EXPECT_EQ(m.options_present, p.options_present);
}

TEST(Conversions, TagsAreNormalisedAndInMetres)
{
  ardrone_protocol::NavdataPacket p;
  p.vision_detect = ardrone_protocol::NavdataVisionDetect{};
  p.vision_detect->nb_detected = 7;  // more than the 4 slots: clamped
  p.vision_detect->xc = {500, 250, 0, 1000};
  p.vision_detect->dist_cm = {150, 0, 0, 0};
  p.vision_detect->orientation_angle_deg = {90.0f, 0, 0, 0};
  const ardrone_msgs::Navdata m = toNavdataMsg(p, ros::Time(1), "base_link");
  ASSERT_EQ(m.tags_count, 4u);
  ASSERT_EQ(m.tags_xc.size(), 4u);
  EXPECT_NEAR(m.tags_xc[0], 0.5, 1e-6);
  EXPECT_NEAR(m.tags_xc[3], 1.0, 1e-6);
  EXPECT_NEAR(m.tags_distance[0], 1.5, 1e-6);
  EXPECT_NEAR(m.tags_orientation[0], M_PI / 2, 1e-6);
}

TEST(Conversions, ImuOrientationAgreesWithTheMeasuredGravity)
{
  const ardrone_protocol::NavdataPacket p = capture();
  sensor_msgs::Imu imu;
  ASSERT_TRUE(toImuMsg(p, ros::Time(1), "base_link", {0.01, 0.02, 0.1}, {0.01, 0.01, 0.01}, {0.5, 0.5, 0.5}, imu));
  const double x = imu.orientation.x, y = imu.orientation.y, z = imu.orientation.z, w = imu.orientation.w;
  EXPECT_NEAR(x * x + y * y + z * z + w * w, 1.0, 1e-12);
  // At rest the accelerometer measures R^T (0, 0, g): compare directions (the onboard attitude
  // carries trims, so allow 3 degrees).
  const double gx = 2 * (x * z - w * y), gy = 2 * (y * z + w * x), gz = 1 - 2 * (x * x + y * y);
  const auto& a = imu.linear_acceleration;
  const double cosang = (gx * a.x + gy * a.y + gz * a.z) / std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  EXPECT_LT(std::acos(std::min(1.0, cosang)), 3.0 * kDeg);
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[0], 1e-4);
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[4], 4e-4);
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[8], 1e-2);
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[1], 0.0);
  EXPECT_DOUBLE_EQ(imu.linear_acceleration_covariance[0], 0.25);
  EXPECT_NEAR(imu.angular_velocity.x, -0.11236488 * kDeg, 1e-9);

  ardrone_protocol::NavdataPacket demo_only;
  demo_only.demo = p.demo;
  ASSERT_TRUE(
      toImuMsg(demo_only, ros::Time(1), "base_link", {0.01, 0.01, 0.1}, {0.01, 0.01, 0.01}, {0.5, 0.5, 0.5}, imu));
  EXPECT_EQ(imu.angular_velocity_covariance[0], -1.0);  // "not provided"
  EXPECT_EQ(imu.linear_acceleration_covariance[0], -1.0);
  EXPECT_FALSE(
      toImuMsg(ardrone_protocol::NavdataPacket{}, ros::Time(1), "base_link", {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, imu));
}

TEST(Conversions, QuaternionFromRpy)
{
  const std::array<double, 4> q = quaternionFromRpy(0.0, 0.0, M_PI / 2);
  EXPECT_NEAR(q[0], 0.0, 1e-12);
  EXPECT_NEAR(q[1], 0.0, 1e-12);
  EXPECT_NEAR(q[2], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q[3], std::sqrt(0.5), 1e-12);
  const std::array<double, 4> r = quaternionFromRpy(M_PI / 2, 0.0, 0.0);
  EXPECT_NEAR(r[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(r[3], std::sqrt(0.5), 1e-12);
}

TEST(Conversions, VelocityRangeMagneticFieldImage)
{
  const ardrone_protocol::NavdataPacket p = capture();
  geometry_msgs::TwistWithCovarianceStamped v;
  ASSERT_TRUE(toVelocityMsg(p, ros::Time(2), "base_link", {0.1, 0.2, 0.3}, v));
  EXPECT_NEAR(v.twist.twist.linear.y, 0.88179791e-3, 1e-10);
  EXPECT_DOUBLE_EQ(v.twist.covariance[0], 0.01);
  EXPECT_DOUBLE_EQ(v.twist.covariance[7], 0.04);
  EXPECT_NEAR(v.twist.covariance[14], 0.09, 1e-15);
  EXPECT_DOUBLE_EQ(v.twist.covariance[21], 1e6);
  EXPECT_DOUBLE_EQ(v.twist.covariance[1], 0.0);

  sensor_msgs::Range r;
  ASSERT_TRUE(toRangeMsg(p, ros::Time(2), "sonar_link", 0.45, 0.2, 6.0, r));
  EXPECT_EQ(r.radiation_type, sensor_msgs::Range::ULTRASOUND);
  EXPECT_EQ(r.header.frame_id, "sonar_link");
  EXPECT_NEAR(r.range, 0.243, 1e-6);
  EXPECT_FLOAT_EQ(r.field_of_view, 0.45f);
  EXPECT_FLOAT_EQ(r.min_range, 0.2f);
  EXPECT_FLOAT_EQ(r.max_range, 6.0f);
  ardrone_protocol::NavdataPacket raw_only;
  raw_only.raw_measures = p.raw_measures;
  raw_only.raw_measures->alt_temp_raw_mm = 812;
  ASSERT_TRUE(toRangeMsg(raw_only, ros::Time(2), "sonar_link", 0.45, 0.2, 6.0, r));
  EXPECT_NEAR(r.range, 0.812, 1e-6);
  EXPECT_FALSE(toRangeMsg(ardrone_protocol::NavdataPacket{}, ros::Time(2), "sonar_link", 0.45, 0.2, 6.0, r));

  sensor_msgs::MagneticField mf;
  ASSERT_TRUE(toMagneticFieldMsg(p, ros::Time(2), "base_link", mf));
  EXPECT_NEAR(mf.magnetic_field.z, 278.4375e-7, 1e-12);
  EXPECT_NEAR(std::sqrt(mf.magnetic_field.x * mf.magnetic_field.x + mf.magnetic_field.y * mf.magnetic_field.y +
                        mf.magnetic_field.z * mf.magnetic_field.z),
              35.13e-6, 0.01e-6);  // Earth's field: 25..65 uT

  DecodedImage img;
  img.width = 4;
  img.height = 2;
  img.rgb.assign(24, 7);
  const uint8_t* buffer = img.rgb.data();
  sensor_msgs::Image msg;
  toImageMsg(img, ros::Time(3), "bottom_camera", msg);
  EXPECT_EQ(msg.encoding, "rgb8");
  EXPECT_EQ(msg.step, 12u);
  EXPECT_EQ(msg.data.size(), 24u);
  EXPECT_EQ(msg.data.data(), buffer);  // moved, not copied
  EXPECT_TRUE(img.rgb.empty());
}

// camera_info of the AR.Drone 1.0's picture-in-picture views from the full cameras' calibrations
// (config/camera_info/ardrone1_*.yaml's pinhole estimates): the size of the published image, K and P
// shifted for the crops and scaled for the insets; D untouched; refused for a calibration of
// another size.
TEST(Conversions, Ardrone1ViewCameraInfo)
{
  auto calibration = [](uint32_t w, uint32_t h, double f, double cx, double cy)
  {
    sensor_msgs::CameraInfo info;
    info.width = w;
    info.height = h;
    info.distortion_model = "plumb_bob";
    info.D = {0.01, -0.02, 0.0, 0.0, 0.0};
    info.K = {f, 0.0, cx, 0.0, f, cy, 0.0, 0.0, 1.0};
    info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    info.P = {f, 0.0, cx, 0.0, 0.0, f, cy, 0.0, 0.0, 0.0, 1.0, 0.0};
    return info;
  };
  const sensor_msgs::CameraInfo bottom = calibration(176, 144, 140.8, 88.0, 72.0);
  const sensor_msgs::CameraInfo front = calibration(320, 240, 200.0, 160.0, 120.0);

  sensor_msgs::CameraInfo info = bottom;  // channel 2: the bottom inset, 176x144 halved to 88x72
  ASSERT_TRUE(toArdrone1ViewCameraInfo(2, true, 320, 240, info));
  EXPECT_EQ(info.width, 88u);
  EXPECT_EQ(info.height, 72u);
  EXPECT_NEAR(info.K[0], 70.4, 1e-9);
  EXPECT_NEAR(info.K[4], 70.4, 1e-9);
  EXPECT_NEAR(info.K[2], 43.75, 1e-9);
  EXPECT_NEAR(info.K[5], 35.75, 1e-9);
  EXPECT_NEAR(info.P[0], 70.4, 1e-9);
  EXPECT_NEAR(info.P[2], 43.75, 1e-9);
  EXPECT_NEAR(info.P[6], 35.75, 1e-9);
  EXPECT_EQ(info.D, bottom.D);

  info = front;  // channel 2: the front image right of the inset's 88 columns
  ASSERT_TRUE(toArdrone1ViewCameraInfo(2, false, 320, 240, info));
  EXPECT_EQ(info.width, 232u);
  EXPECT_EQ(info.height, 240u);
  EXPECT_NEAR(info.K[0], 200.0, 1e-9);
  EXPECT_NEAR(info.K[2], 72.0, 1e-9);
  EXPECT_NEAR(info.K[5], 120.0, 1e-9);

  info = bottom;  // channel 3: the bottom image right of the front inset's 58 columns
  ASSERT_TRUE(toArdrone1ViewCameraInfo(3, true, 176, 144, info));
  EXPECT_EQ(info.width, 118u);
  EXPECT_EQ(info.height, 144u);
  EXPECT_NEAR(info.K[2], 30.0, 1e-9);
  EXPECT_NEAR(info.P[2], 30.0, 1e-9);

  info = front;  // channel 3: the front inset, 320x240 shrunk to 58x42
  ASSERT_TRUE(toArdrone1ViewCameraInfo(3, false, 176, 144, info));
  EXPECT_EQ(info.width, 58u);
  EXPECT_EQ(info.height, 42u);
  EXPECT_NEAR(info.K[0], 36.25, 1e-9);
  EXPECT_NEAR(info.K[4], 35.0, 1e-9);
  EXPECT_NEAR(info.K[2], 28.590625, 1e-9);
  EXPECT_NEAR(info.K[5], 20.5875, 1e-9);

  info = bottom;  // channel 1: the whole bottom image, unchanged
  ASSERT_TRUE(toArdrone1ViewCameraInfo(1, true, 176, 144, info));
  EXPECT_EQ(info.width, 176u);
  EXPECT_EQ(info.K, bottom.K);

  sensor_msgs::CameraInfo uncalibrated;  // no calibration: only the size
  ASSERT_TRUE(toArdrone1ViewCameraInfo(2, true, 320, 240, uncalibrated));
  EXPECT_EQ(uncalibrated.width, 88u);
  EXPECT_EQ(uncalibrated.height, 72u);
  EXPECT_EQ(uncalibrated.K[0], 0.0);

  info = calibration(640, 360, 512.0, 319.5, 179.5);  // a 2.0 calibration: refused, left alone
  EXPECT_FALSE(toArdrone1ViewCameraInfo(2, true, 320, 240, info));
  EXPECT_EQ(info.width, 640u);
  EXPECT_EQ(info.K[0], 512.0);
  info = bottom;  // no bottom view on the front channel
  EXPECT_FALSE(toArdrone1ViewCameraInfo(0, true, 320, 240, info));
  EXPECT_EQ(info.width, 176u);
}

}  // namespace
}  // namespace ardrone_driver
