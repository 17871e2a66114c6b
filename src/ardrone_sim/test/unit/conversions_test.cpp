// ROS conversions (no master needed): navdata fields and frames, the IMU quaternion, ground truth
// with the twist in the child frame, sonar without echo (+inf), camera_info, and the parameter
// tree's types surviving the trip to YAML (a string is never read as a number).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <ardrone_msgs/FrameFeatures.h>
#include <gtest/gtest.h>
#include <ros/serialization.h>
#include <std_msgs/Header.h>

#include "ardrone_common/ros/param_reader.h"
#include "ardrone_sim/ros/conversions.h"
#include "ardrone_sim/ros/stamp_only.h"
#include "ardrone_sim/sim_config.h"

namespace ardrone_sim
{
namespace
{
TEST(Conversions, NavdataCarriesTheSample)
{
  SensorSample s;
  s.sequence = 42;
  s.state_word = state_bits::kFly | state_bits::kBatteryLow | state_bits::kVideo;
  s.ctrl_state_major = 4;
  s.roll_rad = 0.01;
  s.pitch_rad = -0.02;
  s.yaw_rad = 1.5;
  s.velocity_mps = Eigen::Vector3d(0.3, -0.1, 0.05);
  s.altitude_m = 0.8;
  s.sonar_valid = true;
  s.sonar_range_m = 0.42;
  s.has_magnetometer = true;
  s.magnetic_field_t = Eigen::Vector3d(1e-5, -2e-5, -4e-5);
  s.motor_pwm = {{160, 161, 162, 163}};
  const ardrone_msgs::NavdataPtr m = toNavdataMsg(s, ros::Time(12.5));
  EXPECT_EQ(m->header.frame_id, "base_link");
  EXPECT_DOUBLE_EQ(m->header.stamp.toSec(), 12.5);
  EXPECT_EQ(m->sequence, 42u);
  EXPECT_TRUE(m->flying);
  EXPECT_TRUE(m->battery_low);
  EXPECT_TRUE(m->video_enabled);
  EXPECT_FALSE(m->emergency);
  EXPECT_EQ(m->ctrl_state_major, 4);
  EXPECT_DOUBLE_EQ(m->yaw, 1.5);
  EXPECT_DOUBLE_EQ(m->velocity.y, -0.1);
  EXPECT_FLOAT_EQ(m->altitude, 0.8f);
  EXPECT_FLOAT_EQ(m->altitude_sonar, 0.42f);
  EXPECT_EQ(m->magnetometer_raw[1], -200) << "mG";
  EXPECT_DOUBLE_EQ(m->magnetic_field.z, -4e-5);
  EXPECT_EQ(m->motor_pwm[3], 163);
}

TEST(Conversions, ImuVelocityRangeAndMag)
{
  SensorSample s;
  s.roll_rad = 0.1;
  s.pitch_rad = 0.2;
  s.yaw_rad = -0.3;
  s.linear_acceleration_mps2 = Eigen::Vector3d(0.1, 0.2, 9.8);
  NoiseParams n;
  const sensor_msgs::ImuPtr imu = toImuMsg(s, ros::Time(1.0), n);
  const Eigen::Quaterniond q(imu->orientation.w, imu->orientation.x, imu->orientation.y, imu->orientation.z);
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_TRUE(q.toRotationMatrix().isApprox(R, 1e-12));
  EXPECT_NEAR(imu->linear_acceleration_covariance[0], 0.01, 1e-12);
  EXPECT_NEAR(imu->orientation_covariance[0], 0.003 * 0.003 + 0.005 * 0.005, 1e-12);
  EXPECT_DOUBLE_EQ(imu->linear_acceleration.z, 9.8);

  const geometry_msgs::TwistWithCovarianceStampedPtr v = toVelocityMsg(s, ros::Time(1.0), n);
  EXPECT_EQ(v->header.frame_id, "base_link");
  EXPECT_NEAR(v->twist.covariance[0], 0.5 * (0.0012 + 0.0422 * 0.0422), 1e-12);
  EXPECT_NEAR(v->twist.covariance[7], v->twist.covariance[0], 1e-15);

  NoiseParams off;
  off.enabled = false;
  EXPECT_GT(toImuMsg(s, ros::Time(1.0), off)->orientation_covariance[0], 0.0) << "never exactly 0";

  const sensor_msgs::RangePtr none = toRangeMsg(s, ros::Time(1.0), SonarParams());
  EXPECT_EQ(none->header.frame_id, "sonar_link");
  EXPECT_TRUE(std::isinf(none->range));
  s.sonar_valid = true;
  s.sonar_range_m = 0.77;
  EXPECT_FLOAT_EQ(toRangeMsg(s, ros::Time(1.0), SonarParams())->range, 0.77f);
}

TEST(Conversions, GroundTruthTwistIsInTheBodyFrame)
{
  DroneState t;
  t.flight_state = FlightState::kFlying;
  t.position_m = Eigen::Vector3d(1.0, 2.0, 0.8);
  t.yaw_rad = M_PI / 2.0;
  t.velocity_mps = Eigen::Vector3d(0.0, 0.5, 0.0);  // world +y = forward at yaw 90 deg
  const nav_msgs::OdometryPtr o = toOdometryMsg(t, ros::Time(3.0));
  EXPECT_EQ(o->header.frame_id, "map");
  EXPECT_EQ(o->child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(o->pose.pose.position.y, 2.0);
  EXPECT_NEAR(o->twist.twist.linear.x, 0.5, 1e-12);
  EXPECT_NEAR(o->twist.twist.linear.y, 0.0, 1e-12);
  EXPECT_NEAR(o->pose.pose.orientation.z, std::sqrt(0.5), 1e-12);
}

TEST(Conversions, CameraInfoAndImage)
{
  const visual_map::PinholeCamera cam = resolveCamera(CameraId::kBottom, 2, CameraSetup());
  const sensor_msgs::CameraInfoPtr info = toCameraInfoMsg(cam, ros::Time(2.0), "bottom_camera");
  EXPECT_EQ(info->width, 320u);
  EXPECT_EQ(info->height, 240u);
  EXPECT_DOUBLE_EQ(info->K[0], cam.intrinsics().fx);
  EXPECT_DOUBLE_EQ(info->K[5], cam.intrinsics().cy);
  EXPECT_DOUBLE_EQ(info->P[10], 1.0);
  EXPECT_EQ(info->D.size(), 5u);
  CameraFrame f;
  f.capture_time_s = 4.25;
  f.image_rgb = cv::Mat(2, 3, CV_8UC3, cv::Scalar(1, 2, 3));
  const sensor_msgs::ImagePtr img = toImageMsg(f, "bottom_camera");
  EXPECT_EQ(img->encoding, "rgb8");
  EXPECT_EQ(img->step, 9u);
  EXPECT_DOUBLE_EQ(img->header.stamp.toSec(), 4.25);
  ASSERT_EQ(img->data.size(), 18u);
  EXPECT_EQ(img->data[0], 1);
  EXPECT_EQ(img->data[2], 3);
}

TEST(Conversions, ParameterTypesSurviveTheTripToYaml)
{
  XmlRpc::XmlRpcValue p;
  p["world_file"] = std::string("/abs/w.yaml");
  p["frames_file"] = std::string("/abs/f.yaml");
  p["speed"] = 2;  // an int where a double is expected is fine
  p["seed"] = 7;
  p["noise"]["enabled"] = false;
  p["environment"]["magnetic_field_t"][0] = 1e-5;
  p["environment"]["magnetic_field_t"][1] = 0.0;
  p["environment"]["magnetic_field_t"][2] = -4e-5;
  const SimConfig c = simConfigFromYaml(ardrone_common::toYaml(p), nullptr);
  EXPECT_DOUBLE_EQ(c.node.speed, 2.0);
  EXPECT_EQ(c.sim.seed, 7u);
  EXPECT_FALSE(c.sim.noise.enabled);
  EXPECT_DOUBLE_EQ(c.sim.sensors.magnetic_field_world_t.z(), -4e-5);
  // A number given as a string on the parameter server is refused.
  p["speed"] = std::string("2.0");
  EXPECT_THROW(simConfigFromYaml(ardrone_common::toYaml(p), nullptr), std::invalid_argument);
  p["speed"] = 2.0;
  p["seed"] = 7.5;
  EXPECT_THROW(simConfigFromYaml(ardrone_common::toYaml(p), nullptr), std::invalid_argument);
}

TEST(Conversions, TwistFollowsTheHoverRule)
{
  geometry_msgs::Twist t;
  EXPECT_TRUE(fromTwistMsg(t).command.hover);
  t.angular.x = 1.0;
  EXPECT_FALSE(fromTwistMsg(t).command.hover);
  t.linear.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(fromTwistMsg(t).non_finite);
}

}  // namespace
}  // namespace ardrone_sim

// Lockstep's generic acknowledgement type reads the leading header of any stamped message.
template <typename M>
ardrone_sim::StampOnly readStamp(const M& msg, std::size_t keep_bytes = 0)
{
  std::vector<uint8_t> buffer(ros::serialization::serializationLength(msg));
  ros::serialization::OStream out(buffer.data(), static_cast<uint32_t>(buffer.size()));
  ros::serialization::serialize(out, msg);
  if (keep_bytes > 0)
  {
    buffer.resize(keep_bytes);
  }
  ardrone_sim::StampOnly stamp;
  ros::serialization::IStream in(buffer.data(), static_cast<uint32_t>(buffer.size()));
  ros::serialization::deserialize(in, stamp);
  return stamp;
}

TEST(Conversions, StampOnlyReadsTheHeaderOfAnyStampedMessage)
{
  std_msgs::Header header;
  header.seq = 7;
  header.stamp = ros::Time(12, 345000000);
  header.frame_id = "map";
  const ardrone_sim::StampOnly a = readStamp(header);
  EXPECT_TRUE(a.complete);
  EXPECT_EQ(a.seq, 7u);
  EXPECT_EQ(a.stamp, ros::Time(12, 345000000));

  ardrone_msgs::FrameFeatures features;
  features.header.stamp = ros::Time(3, 500);
  features.image_width = 320;
  features.x = {1.0f, 2.0f};
  const ardrone_sim::StampOnly b = readStamp(features);
  EXPECT_TRUE(b.complete);
  EXPECT_EQ(b.stamp, ros::Time(3, 500));

  // Shorter than a header's seq and stamp: not a frame's acknowledgement.
  EXPECT_FALSE(readStamp(header, 8).complete);
  EXPECT_STREQ(ros::message_traits::md5sum<ardrone_sim::StampOnly>(), "*");
}
