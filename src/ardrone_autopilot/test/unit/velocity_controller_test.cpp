#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "ardrone_autopilot/velocity_controller.h"
#include "test_drone.h"

namespace ardrone_autopilot
{
namespace
{
DroneState stateAt(double yaw_rad, const Eigen::Vector2d& v_map = Eigen::Vector2d::Zero(), double z_m = 0.8)
{
  DroneState s;
  s.yaw_rad = yaw_rad;
  s.p_map_m = Eigen::Vector3d(0.0, 0.0, z_m);
  s.v_map_mps = Eigen::Vector3d(v_map.x(), v_map.y(), 0.0);
  return s;
}

TEST(VelocityController, FeedForwardIsEq18Inverted)
{
  ControllerParams p;
  p.velocity_kp = 0.0;
  p.velocity_ki = 0.0;
  VelocityController c(p);
  // At the set-point the command is exactly v / speed_per_tilt (eq. 18: v = 0.2967 s theta_max).
  const DriveCommand cmd = c.compute(Eigen::Vector2d(0.5, -0.25), 0.8, 0.0, stateAt(0.0, {0.5, -0.25}), 0.02);
  EXPECT_NEAR(cmd.tilt_forward, 0.5 / p.speed_per_tilt_mps, 1e-12);
  EXPECT_NEAR(cmd.tilt_left, -0.25 / p.speed_per_tilt_mps, 1e-12);
  EXPECT_NEAR(cmd.climb, 0.0, 1e-12);
  EXPECT_FALSE(cmd.hover);
}

TEST(VelocityController, ActsInTheHeadingFrame)
{
  ControllerParams p;
  VelocityController c(p);
  // Facing +y (yaw 90 deg): a map +y set-point is straight ahead, map +x is to the right.
  DriveCommand cmd = c.compute(Eigen::Vector2d(0.0, 0.5), 0.8, M_PI / 2, stateAt(M_PI / 2), 0.0);
  EXPECT_GT(cmd.tilt_forward, 0.1);
  EXPECT_NEAR(cmd.tilt_left, 0.0, 1e-12);
  c.reset();
  cmd = c.compute(Eigen::Vector2d(0.5, 0.0), 0.8, M_PI / 2, stateAt(M_PI / 2), 0.0);
  EXPECT_NEAR(cmd.tilt_forward, 0.0, 1e-12);
  EXPECT_LT(cmd.tilt_left, -0.1);
}

TEST(VelocityController, ConvergesOnAMismatchedFirstOrderDrone)
{
  // The test drone's gain is 8.0 m/s per unit tilt, the controller assumes 8.9: the integral
  // must remove the resulting steady-state error.
  ControllerParams p;
  VelocityController c(p);
  test::TestDrone drone;
  drone.p_m.z() = 0.8;
  drone.takeoff();
  drone.step(DriveCommand::hoverCommand(), 0.0);
  const Eigen::Vector2d v_des(0.5, -0.3);
  const double dt = 1.0 / 30.0;
  double worst_late_error = 0.0;
  for (int i = 0; i < 30 * 12; ++i)
  {
    const DroneState s = drone.state(i * dt);
    const DriveCommand cmd = c.compute(v_des, 0.8, 0.0, s, dt);
    drone.step(cmd, dt);
    if (i * dt > 8.0)
    {
      worst_late_error = std::max(worst_late_error, (drone.v_mps - v_des).norm());
    }
  }
  EXPECT_LT(worst_late_error, 0.01);
}

TEST(VelocityController, SaturatesTiltClimbAndTurn)
{
  ControllerParams p;
  VelocityController c(p);
  const DriveCommand cmd = c.compute(Eigen::Vector2d(20.0, -20.0), 5.0, 3.0, stateAt(0.0), 0.02);
  EXPECT_DOUBLE_EQ(cmd.tilt_forward, p.max_tilt);
  EXPECT_DOUBLE_EQ(cmd.tilt_left, -p.max_tilt);
  EXPECT_DOUBLE_EQ(cmd.climb, p.max_climb);
  EXPECT_DOUBLE_EQ(cmd.turn_left, p.max_turn);
}

TEST(VelocityController, AltitudeAndYawLoopsAreProportional)
{
  ControllerParams p;
  VelocityController c(p);
  DriveCommand cmd = c.compute(Eigen::Vector2d::Zero(), 0.9, 0.1, stateAt(0.0, {0, 0}, 0.8), 0.0);
  EXPECT_NEAR(cmd.climb, p.altitude_kp * 0.1 / p.vz_max_mps, 1e-12);
  EXPECT_NEAR(cmd.turn_left, p.yaw_kp * 0.1 / p.yaw_rate_max_rad_s, 1e-12);
  // Across the +-pi seam the short way round is taken: from -179 deg to +179 deg is -2 deg.
  cmd = c.compute(Eigen::Vector2d::Zero(), 0.8, 179.0 * M_PI / 180.0, stateAt(-179.0 * M_PI / 180.0), 0.0);
  EXPECT_NEAR(cmd.turn_left, p.yaw_kp * (-2.0 * M_PI / 180.0) / p.yaw_rate_max_rad_s, 1e-9);
}

TEST(VelocityController, ZeroSetPointIsNotHover)
{
  VelocityController c{ControllerParams()};
  const DriveCommand cmd = c.compute(Eigen::Vector2d::Zero(), 0.8, 0.0, stateAt(0.0), 0.02);
  EXPECT_FALSE(cmd.hover);
  EXPECT_DOUBLE_EQ(cmd.tilt_forward, 0.0);
}

TEST(VelocityController, WrapAngle)
{
  EXPECT_NEAR(wrapAngle(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(-3.0 * M_PI / 2.0), M_PI / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-12);
}

TEST(ControllerParams, ValidateNamesTheBadParameter)
{
  ControllerParams p;
  p.velocity_kp = -1.0;
  try
  {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("velocity_kp"), std::string::npos) << e.what();
  }
  ControllerParams q;
  q.max_tilt = 1.5;
  EXPECT_THROW(q.validate(), std::invalid_argument);
  ControllerParams r;
  r.speed_per_tilt_mps = std::nan("");
  EXPECT_THROW(VelocityController{r}, std::invalid_argument);
}

}  // namespace
}  // namespace ardrone_autopilot
