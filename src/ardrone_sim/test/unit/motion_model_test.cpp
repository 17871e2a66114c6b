// Motion model (paper 3.1.1): eq. 18 steady velocities, angle of attack, the Figure 9 response,
// perfect hover without noise, yaw with D_r = 20 D_b, vertical motion, the take-off / landing /
// emergency state machine, battery drain and refusal of bad commands.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "ardrone_sim/motion_model.h"

namespace ardrone_sim
{
namespace
{
constexpr double kDt = 0.005;
constexpr double kDeg = M_PI / 180.0;
// theta_max of eq. 18: the simulator's default euler_angle_max, the drone's largest accepted value
// 0.52 rad (docs/PROTOCOL.md §3.2), about the paper's 30 deg.
const double kThetaMaxDeg = MotionParams().euler_angle_max_rad / kDeg;

PilotCommand tilt(double forward, double left = 0.0)
{
  PilotCommand c;
  c.hover = false;
  c.forward = forward;
  c.left = left;
  return c;
}

void run(MotionModel* m, const PilotCommand& c, double seconds)
{
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < steps; ++i)
  {
    m->step(kDt, c, Eigen::Vector3d::Zero(), 0.0);
  }
}

// Takes off and waits in hover until the take-off altitude is reached.
MotionModel airborne(const MotionParams& p = MotionParams(), double yaw = 0.0)
{
  MotionModel m(p, 0.0, 0.0, 0.0, yaw);
  EXPECT_TRUE(m.takeoff());
  run(&m, PilotCommand(), 5.0);
  EXPECT_EQ(m.state().flight_state, FlightState::kHovering);
  return m;
}

TEST(MotionModel, DefaultsAreThePapersValues)
{
  const MotionParams p;
  EXPECT_DOUBLE_EQ(p.dimensions_m.x(), 0.525);
  EXPECT_DOUBLE_EQ(p.dimensions_m.y(), 0.515);
  EXPECT_DOUBLE_EQ(p.dimensions_m.z(), 0.115);
  EXPECT_DOUBLE_EQ(p.inertia_kgm2.x(), 0.0241);
  EXPECT_DOUBLE_EQ(p.inertia_kgm2.y(), 0.0232);
  EXPECT_DOUBLE_EQ(p.inertia_kgm2.z(), 0.0451);
  EXPECT_DOUBLE_EQ(p.p_theta_rad_per_mps, 0.057);
  EXPECT_DOUBLE_EQ(p.rotational_drag_factor, 20.0);
  // The inertia is that of a homogeneous box of the stated dimensions and the 1 kg mass:
  // I = m / 12 (b^2 + c^2) (the paper lists the x and y values in the other order).
  EXPECT_NEAR(p.mass_kg / 12.0 * (0.525 * 0.525 + 0.115 * 0.115), p.inertia_kgm2.x(), 1e-4);
  EXPECT_NEAR(p.mass_kg / 12.0 * (0.515 * 0.515 + 0.115 * 0.115), p.inertia_kgm2.y(), 1e-4);
  EXPECT_NEAR(p.mass_kg / 12.0 * (0.525 * 0.525 + 0.515 * 0.515), p.inertia_kgm2.z(), 1e-4);
  // Eq. 18 with theta_max = 0.52 rad.
  EXPECT_DOUBLE_EQ(p.euler_angle_max_rad, 0.52);
  EXPECT_NEAR(p.steadyVelocity(0.25), 0.2967 * 0.25 * kThetaMaxDeg, 1e-9);
}

// Table 1 / eq. 18: after a long pulse the forward speed is within 5% of 0.2967 s theta_max and
// the pitch within 0.5 deg of P_theta v.
TEST(MotionModel, SteadyVelocityFollowsEquation18AndPitchTheAngleOfAttack)
{
  for (double s : {0.05, 0.10, 0.15, 0.20, 0.25})
  {
    MotionModel m = airborne();
    run(&m, tilt(s), 8.0);
    const double v = m.state().headingVelocity().x();
    const double v_eq18 = 0.2967 * s * kThetaMaxDeg;
    EXPECT_NEAR(v, v_eq18, 0.05 * v_eq18) << "s = " << s;
    EXPECT_NEAR(m.state().pitch_rad, 0.057 * v, 0.5 * kDeg) << "s = " << s;
    EXPECT_GT(m.state().pitch_rad, 0.0) << "forward flight is nose down (REP-103 positive pitch)";
    EXPECT_NEAR(m.state().headingVelocity().y(), 0.0, 1e-9);
  }
}

// Lateral and combined commands: +left flies +y with negative roll (REP-103 right wing up).
TEST(MotionModel, LateralCommandRollsAndFliesLeft)
{
  MotionModel m = airborne();
  run(&m, tilt(0.0, 0.1), 8.0);
  const double v = m.state().headingVelocity().y();
  EXPECT_NEAR(v, 0.2967 * 0.1 * kThetaMaxDeg, 0.05 * 0.89);
  EXPECT_NEAR(m.state().roll_rad, -0.057 * v, 1e-9);
  EXPECT_GT(m.state().position_m.y(), 3.0);
}

// Figure 9: from rest the velocity ramps at about g tan(s theta_max), the slope of the real drone
// tilted to the commanded angle; at s = 0.15 it plateaus (95%) within 2-3 s; without a command
// drag alone slows it down, more slowly than it accelerated.
TEST(MotionModel, Figure9PulseResponse)
{
  const double s = 0.15;
  MotionModel m = airborne();
  const double v_target = 0.2967 * s * kThetaMaxDeg;
  run(&m, tilt(s), 0.5);
  const double v_half = m.state().headingVelocity().x();
  const double slope_real = 9.80665 * std::tan(s * kThetaMaxDeg * kDeg);
  EXPECT_NEAR(v_half / 0.5, slope_real, 0.05 * slope_real);
  run(&m, tilt(s), 1.5);
  EXPECT_LT(m.state().headingVelocity().x(), 0.97 * v_target) << "not a step: the plateau comes later";
  run(&m, tilt(s), 0.5);
  EXPECT_GT(m.state().headingVelocity().x(), 0.95 * v_target) << "plateau within 2.5 s";
  run(&m, tilt(s), 2.5);
  EXPECT_NEAR(m.state().headingVelocity().x(), v_target, 0.01 * v_target) << "the last 2 s of a 5 s pulse";
  // Release: 1 s later it has slowed down, but by less than it accelerated in its first second.
  run(&m, PilotCommand(), 1.0);
  const double v_after = m.state().headingVelocity().x();
  EXPECT_LT(v_after, 0.8 * v_target);
  EXPECT_GT(v_target - v_after, 0.0);
  EXPECT_LT(v_target - v_after, slope_real * 1.0);
  run(&m, PilotCommand(), 20.0);
  EXPECT_LT(m.state().headingVelocity().norm(), 0.01);
}

// 3.1.1 / 4.1.1: without commands and without noise the model hovers perfectly in place.
TEST(MotionModel, PerfectHoverWithoutNoise)
{
  MotionModel m = airborne(MotionParams(), 0.7);
  const Eigen::Vector3d p0 = m.state().position_m;
  run(&m, PilotCommand(), 35.0);
  EXPECT_EQ((m.state().position_m - p0).norm(), 0.0);
  EXPECT_EQ(m.state().velocity_mps.norm(), 0.0);
  EXPECT_NEAR(m.state().yaw_rad, 0.7, 1e-12);
  EXPECT_EQ(m.state().roll_rad, 0.0);
  EXPECT_EQ(m.state().pitch_rad, 0.0);
  EXPECT_NEAR(m.state().position_m.z(), 0.8, kDt * 0.5 + 1e-9);
}

// The command is in the heading frame: at yaw 90 deg, forward is world +y.
TEST(MotionModel, CommandsAreInTheHeadingFrame)
{
  MotionModel m = airborne(MotionParams(), M_PI / 2.0);
  run(&m, tilt(0.1), 5.0);
  EXPECT_NEAR(m.state().velocity_mps.x(), 0.0, 1e-9);
  EXPECT_NEAR(m.state().velocity_mps.y(), 0.2967 * 0.1 * kThetaMaxDeg, 0.02);
  EXPECT_NEAR(m.state().bodyVelocity().x(), m.state().headingVelocity().x(), 0.01);
}

// Yaw: I_zz / (20 D_b) = 1.1 ms time constant, so the rate follows the command within a step and
// stops within a step when the command stops.
TEST(MotionModel, YawWithStrongRotationalDrag)
{
  const MotionParams p;
  EXPECT_NEAR(p.yawTimeConstant(), 0.0451 / (20.0 * p.drag_coefficient_nspm), 1e-12);
  MotionModel m = airborne(p);
  PilotCommand c;
  c.hover = false;
  c.yaw_left = 0.5;
  run(&m, c, 1.0);
  EXPECT_NEAR(m.state().yaw_rate_radps, 0.5 * p.control_yaw_radps, 1e-6);
  EXPECT_NEAR(m.state().yaw_rad, 0.5 * p.control_yaw_radps * 1.0, 0.01);
  EXPECT_NEAR(m.state().angular_velocity_radps.z(), 0.5 * p.control_yaw_radps, 1e-6);
  run(&m, PilotCommand(), 0.02);
  EXPECT_LT(std::abs(m.state().yaw_rate_radps), 1e-6);
}

TEST(MotionModel, VerticalCommandAndAltitudeLimits)
{
  MotionParams p;
  p.altitude_max_m = 2.0;
  MotionModel m = airborne(p);
  PilotCommand up;
  up.hover = false;
  up.up = 0.5;
  run(&m, up, 4.0 * p.velocityTimeConstant());
  EXPECT_NEAR(m.state().velocity_mps.z(), 0.5 * p.control_vz_max_mps, 0.01);
  run(&m, up, 10.0);
  EXPECT_LE(m.state().position_m.z(), 2.0 + 0.01) << "no overshoot of altitude_max";
  EXPECT_GE(m.state().position_m.z(), 1.95);
  PilotCommand down = up;
  down.up = -1.0;
  run(&m, down, 10.0);
  EXPECT_GE(m.state().position_m.z(), p.altitude_min_m + p.landedHeight() - 0.05);
  EXPECT_EQ(m.state().flight_state, FlightState::kFlying);
}

TEST(MotionModel, TakeoffLandingStateMachine)
{
  MotionParams p;
  MotionModel m(p, 1.0, 2.0, 0.0, 0.0);
  EXPECT_EQ(m.state().flight_state, FlightState::kLanded);
  EXPECT_DOUBLE_EQ(m.state().position_m.z(), p.landedHeight());
  EXPECT_FALSE(m.land()) << "cannot land when landed";
  run(&m, tilt(0.5), 1.0);
  EXPECT_EQ(m.state().velocity_mps.norm(), 0.0) << "commands are ignored on the ground";
  EXPECT_TRUE(m.takeoff());
  EXPECT_FALSE(m.takeoff()) << "already taking off";
  run(&m, tilt(0.5), 0.1);
  EXPECT_EQ(m.state().flight_state, FlightState::kTakingOff);
  EXPECT_NEAR(m.state().headingVelocity().x(), 0.0, 1e-12) << "commands are ignored during take-off";
  run(&m, PilotCommand(), 3.0);
  EXPECT_EQ(m.state().flight_state, FlightState::kHovering);
  EXPECT_NEAR(m.state().position_m.z(), p.takeoff_altitude_m, 0.01);
  run(&m, tilt(0.1), 0.1);
  EXPECT_EQ(m.state().flight_state, FlightState::kFlying);
  run(&m, PilotCommand(), 0.1);
  EXPECT_EQ(m.state().flight_state, FlightState::kHovering);
  EXPECT_TRUE(m.land());
  run(&m, PilotCommand(), 0.1);
  EXPECT_EQ(m.state().flight_state, FlightState::kLanding);
  EXPECT_LT(m.state().velocity_mps.z(), 0.0);
  run(&m, PilotCommand(), 5.0);
  EXPECT_EQ(m.state().flight_state, FlightState::kLanded);
  EXPECT_DOUBLE_EQ(m.state().position_m.z(), p.landedHeight());
  EXPECT_EQ(ctrlStateMajor(FlightState::kLanded), 2);
  EXPECT_EQ(ctrlStateMajor(FlightState::kFlying), 3);
  EXPECT_EQ(ctrlStateMajor(FlightState::kHovering), 4);
  EXPECT_EQ(ctrlStateMajor(FlightState::kTakingOff), 6);
  EXPECT_EQ(ctrlStateMajor(FlightState::kLanding), 8);
}

// /ardrone/reset toggles the emergency: in flight it cuts the motors and the drone falls; on the
// ground a second toggle recovers to landed; take-off is refused meanwhile.
TEST(MotionModel, EmergencyToggle)
{
  MotionParams p;
  MotionModel m = airborne(p);
  EXPECT_TRUE(m.toggleEmergency());
  EXPECT_EQ(m.state().flight_state, FlightState::kEmergency);
  EXPECT_FALSE(m.takeoff());
  run(&m, PilotCommand(), 0.1);
  EXPECT_LT(m.state().velocity_mps.z(), -0.5) << "free fall";
  EXPECT_FALSE(m.toggleEmergency()) << "no recovery while falling";
  run(&m, PilotCommand(), 2.0);
  EXPECT_DOUBLE_EQ(m.state().position_m.z(), p.landedHeight());
  EXPECT_EQ(m.state().velocity_mps.norm(), 0.0);
  EXPECT_EQ(m.state().flight_state, FlightState::kEmergency);
  EXPECT_EQ(ctrlStateMajor(FlightState::kEmergency), 0);
  EXPECT_TRUE(m.toggleEmergency());
  EXPECT_EQ(m.state().flight_state, FlightState::kLanded);
  EXPECT_TRUE(m.toggleEmergency()) << "a reset on the ground enters the emergency too";
  EXPECT_EQ(m.state().flight_state, FlightState::kEmergency);
  EXPECT_FALSE(m.takeoff());
  EXPECT_TRUE(m.toggleEmergency());
  EXPECT_TRUE(m.takeoff());
}

TEST(MotionModel, BatteryDrainsInFlightAndLandsWhenEmpty)
{
  MotionParams p;
  p.battery_flight_time_s = 100.0;
  p.battery_initial_percent = 30.0;
  p.battery_low_percent = 20.0;
  MotionModel m = airborne(p);
  EXPECT_NEAR(m.state().battery_percent, 30.0 - 5.0, 0.01) << "5 s of 100 s";
  EXPECT_FALSE(m.state().battery_low);
  EXPECT_NEAR(m.state().battery_voltage_v, 9.0 + 0.25 * 3.6, 0.01);
  run(&m, PilotCommand(), 6.0);
  EXPECT_TRUE(m.state().battery_low);
  EXPECT_EQ(m.state().flight_state, FlightState::kHovering) << "low battery only warns";
  run(&m, PilotCommand(), 19.5);
  EXPECT_EQ(m.state().battery_percent, 0.0);
  EXPECT_TRUE(m.state().flight_state == FlightState::kLanding || m.state().flight_state == FlightState::kLanded);
  run(&m, PilotCommand(), 5.0);
  EXPECT_EQ(m.state().flight_state, FlightState::kLanded);
  EXPECT_FALSE(m.takeoff()) << "no take-off on a low battery";
  run(&m, PilotCommand(), 10.0);
  EXPECT_EQ(m.state().battery_percent, 0.0) << "no drain with the motors off";
}

// A non-finite command from any source is hover; a huge one is clamped to full tilt.
TEST(MotionModel, BadCommandsNeitherCrashNorFlyAway)
{
  MotionParams p;
  MotionModel m = airborne(p);
  PilotCommand nan_cmd = tilt(std::numeric_limits<double>::quiet_NaN());
  run(&m, nan_cmd, 2.0);
  EXPECT_EQ(m.state().flight_state, FlightState::kHovering);
  EXPECT_EQ(m.state().velocity_mps.norm(), 0.0);
  EXPECT_TRUE(m.state().position_m.allFinite());
  run(&m, tilt(1e9), 10.0);
  EXPECT_NEAR(m.state().headingVelocity().x(), p.steadyVelocity(1.0), 0.05 * p.steadyVelocity(1.0));
  EXPECT_TRUE(m.state().position_m.allFinite());
  // A NaN ground height is ignored.
  m.step(kDt, PilotCommand(), Eigen::Vector3d::Zero(), std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isfinite(m.state().ground_height_m));
  m.step(kDt, PilotCommand(), Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_TRUE(m.state().position_m.allFinite());
}

// AT*CONFIG control:euler_angle_max at run time: the same s then asks for eq. 18 with the new
// theta_max; bad parameters are refused and the old ones kept.
TEST(MotionModel, ParamsChangeAtRunTime)
{
  MotionModel m = airborne();
  MotionParams p = m.params();
  p.euler_angle_max_rad = 0.21;
  m.setParams(p);
  run(&m, tilt(0.2), 8.0);
  EXPECT_NEAR(m.state().headingVelocity().x(), 0.2967 * 0.2 * 0.21 * 180.0 / M_PI, 0.01);
  MotionParams bad = p;
  bad.mass_kg = 0.0;
  EXPECT_THROW(m.setParams(bad), std::invalid_argument);
  EXPECT_DOUBLE_EQ(m.params().mass_kg, 1.0);
}

TEST(MotionModel, ParamsValidateNamesTheBadValue)
{
  MotionParams p;
  p.drag_coefficient_nspm = -1.0;
  try
  {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("drag_coefficient_nspm"), std::string::npos) << e.what();
  }
  MotionParams q;
  q.euler_angle_max_rad = 2.0;
  EXPECT_THROW(q.validate(), std::invalid_argument);
  MotionParams r;
  r.takeoff_altitude_m = 10.0;
  EXPECT_THROW(r.validate(), std::invalid_argument);
  EXPECT_THROW(MotionModel(MotionParams(), std::nan(""), 0.0, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace ardrone_sim
