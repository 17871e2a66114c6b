#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "ardrone_autopilot/maneuver_player.h"

namespace ardrone_autopilot
{
namespace
{
ManeuverStep step(int64_t t_ms, ManeuverAction action, double pitch = 0.0)
{
  ManeuverStep s;
  s.t_ms = t_ms;
  s.action = action;
  s.pitch = pitch;
  return s;
}

std::vector<ManeuverStep> pulseScript()
{
  return {step(0, ManeuverAction::kTakeoff), step(5000, ManeuverAction::kMove, -0.15),
          step(10000, ManeuverAction::kMove, 0.0), step(15000, ManeuverAction::kLand)};
}

TEST(ManeuverPlayer, StepsTakeEffectExactlyAtTheirTime)
{
  ManeuverPlayer player(pulseScript());
  const double t0 = 1234.5;
  EXPECT_TRUE(player.update(t0).actions.empty());  // not started yet
  player.start(t0);

  PlayerOutput out = player.update(t0);
  ASSERT_EQ(out.actions.size(), 1u);
  EXPECT_EQ(out.actions[0], DroneAction::kTakeoff);
  EXPECT_TRUE(out.command.hover);
  EXPECT_EQ(player.currentStep(), 0);

  out = player.update(t0 + 4.999);
  EXPECT_EQ(player.currentStep(), 0);
  EXPECT_TRUE(out.command.hover);
  EXPECT_TRUE(out.actions.empty());

  out = player.update(t0 + 5.000);
  EXPECT_EQ(player.currentStep(), 1);
  EXPECT_FALSE(out.command.hover);
  // Native pitch -0.15 (nose down) is a forward tilt of +0.15 in cmd_vel terms.
  EXPECT_DOUBLE_EQ(out.command.tilt_forward, 0.15);
  EXPECT_DOUBLE_EQ(out.command.tilt_left, 0.0);

  out = player.update(t0 + 10.0);
  EXPECT_EQ(player.currentStep(), 2);
  EXPECT_FALSE(out.command.hover);  // a null signal, not hover
  EXPECT_DOUBLE_EQ(out.command.tilt_forward, 0.0);
  EXPECT_FALSE(out.finished);

  out = player.update(t0 + 15.0);
  ASSERT_EQ(out.actions.size(), 1u);
  EXPECT_EQ(out.actions[0], DroneAction::kLand);
  EXPECT_TRUE(out.finished);
  EXPECT_TRUE(player.finished());
  EXPECT_DOUBLE_EQ(player.durationS(), 15.0);

  out = player.update(t0 + 20.0);
  EXPECT_TRUE(out.actions.empty());  // actions are sent once
}

TEST(ManeuverPlayer, LateUpdateReturnsEveryPassedActionInOrder)
{
  ManeuverPlayer player(pulseScript());
  player.start(0.0);
  const PlayerOutput out = player.update(16.0);
  ASSERT_EQ(out.actions.size(), 2u);
  EXPECT_EQ(out.actions[0], DroneAction::kTakeoff);
  EXPECT_EQ(out.actions[1], DroneAction::kLand);
  EXPECT_EQ(player.currentStep(), 3);
  EXPECT_TRUE(out.command.hover);
}

TEST(ManeuverPlayer, NativeSignsMapToCmdVel)
{
  ManeuverStep s;
  s.action = ManeuverAction::kMove;
  s.roll = -0.2;  // bank left
  s.pitch = 0.1;  // nose up = backwards
  s.gaz = 0.3;    // up
  s.yaw = -0.4;   // turn left
  const DriveCommand c = commandForStep(s);
  EXPECT_FALSE(c.hover);
  EXPECT_DOUBLE_EQ(c.tilt_left, 0.2);
  EXPECT_DOUBLE_EQ(c.tilt_forward, -0.1);
  EXPECT_DOUBLE_EQ(c.climb, 0.3);
  EXPECT_DOUBLE_EQ(c.turn_left, 0.4);
  s.action = ManeuverAction::kHover;
  EXPECT_TRUE(commandForStep(s).hover);
}

TEST(ManeuverPlayer, PlaysAt200HzWithoutDrift)
{
  // Ten pulses of 100 ms each; at 200 Hz every step must start within one tick (5 ms).
  std::vector<ManeuverStep> steps{step(0, ManeuverAction::kTakeoff)};
  for (int i = 1; i <= 10; ++i)
  {
    steps.push_back(step(1000 + 100 * i, ManeuverAction::kMove, i % 2 ? -0.1 : 0.1));
  }
  steps.push_back(step(3000, ManeuverAction::kLand));
  ManeuverPlayer player(steps);
  player.start(100.0);
  std::vector<double> switched(steps.size(), -1.0);
  for (int tick = 0; tick <= 700; ++tick)
  {
    const double t = 100.0 + tick * 0.005;
    player.update(t);
    if (player.currentStep() >= 0 && switched[player.currentStep()] < 0.0)
    {
      switched[player.currentStep()] = t - 100.0;
    }
  }
  for (size_t i = 0; i < steps.size(); ++i)
  {
    EXPECT_GE(switched[i], steps[i].t_ms / 1000.0 - 1e-9) << "step " << i;
    EXPECT_LT(switched[i], steps[i].t_ms / 1000.0 + 0.005) << "step " << i;
  }
}

TEST(ManeuverPlayer, RefusesUnorderedScripts)
{
  EXPECT_THROW(ManeuverPlayer({}), std::invalid_argument);
  EXPECT_THROW(ManeuverPlayer({step(10, ManeuverAction::kTakeoff), step(10, ManeuverAction::kLand)}),
               std::invalid_argument);
}

}  // namespace
}  // namespace ardrone_autopilot
