#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "ardrone_autopilot/ros/conversions.h"

namespace ardrone_autopilot
{
namespace
{
TEST(Conversions, HoverIsTheAllZeroTwist)
{
  const geometry_msgs::Twist t = toTwist(DriveCommand::hoverCommand());
  EXPECT_EQ(t.linear.x, 0.0);
  EXPECT_EQ(t.linear.y, 0.0);
  EXPECT_EQ(t.linear.z, 0.0);
  EXPECT_EQ(t.angular.x, 0.0);
  EXPECT_EQ(t.angular.y, 0.0);
  EXPECT_EQ(t.angular.z, 0.0);
}

TEST(Conversions, ZeroTiltIsNeverSentAsHover)
{
  DriveCommand zero;
  zero.hover = false;
  const geometry_msgs::Twist t = toTwist(zero);
  EXPECT_EQ(t.linear.x, 0.0);
  // ardrone_autonomy hovers only if angular.x and angular.y are both zero.
  EXPECT_NE(t.angular.x, 0.0);
}

TEST(Conversions, CmdVelFollowsArdroneAutonomySemantics)
{
  // Native pitch -0.2 = nose down = forward: cmd_vel linear.x = +0.2 (the driver sends pitch = -linear.x).
  const geometry_msgs::Twist t = toTwist(DriveCommand::fromNative(-0.1, -0.2, 0.3, 0.4));
  EXPECT_DOUBLE_EQ(t.linear.x, 0.2);
  EXPECT_DOUBLE_EQ(t.linear.y, 0.1);
  EXPECT_DOUBLE_EQ(t.linear.z, 0.3);
  EXPECT_DOUBLE_EQ(t.angular.z, -0.4);
  DriveCommand big;
  big.hover = false;
  big.tilt_forward = 3.0;
  big.turn_left = std::nan("");
  const geometry_msgs::Twist c = toTwist(big);
  EXPECT_DOUBLE_EQ(c.linear.x, 1.0);
  EXPECT_DOUBLE_EQ(c.angular.z, 0.0);
}

nav_msgs::Odometry odometry(double yaw_rad, double vx_body, double vy_body)
{
  nav_msgs::Odometry o;
  o.header.frame_id = "map";
  o.header.stamp.fromSec(12.5);
  o.child_frame_id = "base_link";
  o.pose.pose.position.x = 1.0;
  o.pose.pose.position.y = -2.0;
  o.pose.pose.position.z = 0.8;
  o.pose.pose.orientation.z = std::sin(yaw_rad / 2.0);
  o.pose.pose.orientation.w = std::cos(yaw_rad / 2.0);
  o.twist.twist.linear.x = vx_body;
  o.twist.twist.linear.y = vy_body;
  return o;
}

TEST(Conversions, OdometryTwistIsRotatedIntoMap)
{
  DroneState s;
  std::string why;
  ASSERT_TRUE(fromOdometry(odometry(M_PI / 2.0, 0.5, 0.0), &s, &why)) << why;
  EXPECT_DOUBLE_EQ(s.stamp_s, 12.5);
  EXPECT_NEAR(s.yaw_rad, M_PI / 2.0, 1e-12);
  EXPECT_NEAR(s.p_map_m.x(), 1.0, 1e-12);
  EXPECT_NEAR(s.p_map_m.z(), 0.8, 1e-12);
  // Forward at 0.5 m/s while facing map +y.
  EXPECT_NEAR(s.v_map_mps.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.v_map_mps.y(), 0.5, 1e-12);

  nav_msgs::Odometry in_map = odometry(M_PI / 2.0, 0.5, 0.0);
  in_map.child_frame_id = "map";
  ASSERT_TRUE(fromOdometry(in_map, &s, &why));
  EXPECT_NEAR(s.v_map_mps.x(), 0.5, 1e-12);
}

TEST(Conversions, BadOdometryIsRefused)
{
  DroneState s;
  std::string why;
  nav_msgs::Odometry nan = odometry(0.0, 0.1, 0.0);
  nan.twist.twist.linear.y = std::nan("");
  EXPECT_FALSE(fromOdometry(nan, &s, &why));
  EXPECT_NE(why.find("non-finite"), std::string::npos) << why;
  nav_msgs::Odometry zero_q = odometry(0.0, 0.1, 0.0);
  zero_q.pose.pose.orientation.w = 0.0;
  EXPECT_FALSE(fromOdometry(zero_q, &s, &why));
  EXPECT_NE(why.find("unit quaternion"), std::string::npos) << why;
}

TEST(Conversions, NavdataControlState)
{
  ardrone_msgs::Navdata n;
  n.ctrl_state_major = ardrone_msgs::Navdata::CTRL_LANDED;
  EXPECT_EQ(fromNavdata(n), ReportedFlightState::kLanded);
  n.ctrl_state_major = ardrone_msgs::Navdata::CTRL_HOVERING;
  EXPECT_EQ(fromNavdata(n), ReportedFlightState::kFlying);
  n.ctrl_state_major = ardrone_msgs::Navdata::CTRL_TRANS_TAKEOFF;
  EXPECT_EQ(fromNavdata(n), ReportedFlightState::kTakingOff);
  n.ctrl_state_major = ardrone_msgs::Navdata::CTRL_TRANS_LANDING;
  EXPECT_EQ(fromNavdata(n), ReportedFlightState::kLanding);
  n.ctrl_state_major = ardrone_msgs::Navdata::CTRL_INIT;
  EXPECT_EQ(fromNavdata(n), ReportedFlightState::kUnknown);
}

}  // namespace
}  // namespace ardrone_autopilot
