// cmd_vel semantics of ardrone_autonomy (docs/PROTOCOL.md §7.3): the hover rule, clamping and
// refusal of non-finite values.
#include <limits>

#include <gtest/gtest.h>

#include "ardrone_sim/command.h"

namespace ardrone_sim
{
namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Command, AllZeroIsAutoHover)
{
  const TwistConversion c = commandFromTwist(0, 0, 0, 0, 0, 0);
  EXPECT_TRUE(c.command.hover);
  EXPECT_FALSE(c.non_finite);
  EXPECT_FALSE(c.clamped);
}

// The threshold is the driver's (ardrone_autonomy's fabs(v) < 1e-6): 1e-6 itself is not zero.
TEST(Command, WithinEpsilonOfZeroIsStillHover)
{
  EXPECT_TRUE(commandFromTwist(9.99e-7, -9.99e-7, 5e-7, 0, 0, -9.99e-7).command.hover);
  EXPECT_FALSE(commandFromTwist(1e-6, 0, 0, 0, 0, 0).command.hover);
  EXPECT_FALSE(commandFromTwist(0, 0, 0, 0, 0, -1e-6).command.hover);
  EXPECT_FALSE(commandFromTwist(1.1e-6, 0, 0, 0, 0, 0).command.hover);
  EXPECT_FALSE(commandFromTwist(0, 0, 0, 0, 0, 2e-6).command.hover);
}

// A non-zero angular.x or angular.y sends zero tilt without hover, exactly (not within epsilon).
TEST(Command, AngularXOrYDisablesHover)
{
  const TwistConversion a = commandFromTwist(0, 0, 0, 1e-9, 0, 0);
  EXPECT_FALSE(a.command.hover);
  EXPECT_EQ(a.command.forward, 0.0);
  EXPECT_EQ(a.command.left, 0.0);
  EXPECT_FALSE(commandFromTwist(0, 0, 0, 0, -0.3, 0).command.hover);
}

TEST(Command, AxesMapToRep103Fractions)
{
  const TwistConversion c = commandFromTwist(0.2, -0.1, 0.3, 0, 0, 0.4);
  EXPECT_FALSE(c.command.hover);
  EXPECT_DOUBLE_EQ(c.command.forward, 0.2);
  EXPECT_DOUBLE_EQ(c.command.left, -0.1);
  EXPECT_DOUBLE_EQ(c.command.up, 0.3);
  EXPECT_DOUBLE_EQ(c.command.yaw_left, 0.4);
}

TEST(Command, HugeValuesAreClamped)
{
  const TwistConversion c = commandFromTwist(5.0, -1e12, 1.0, 0, 0, -3.0);
  EXPECT_TRUE(c.clamped);
  EXPECT_DOUBLE_EQ(c.command.forward, 1.0);
  EXPECT_DOUBLE_EQ(c.command.left, -1.0);
  EXPECT_DOUBLE_EQ(c.command.up, 1.0);
  EXPECT_DOUBLE_EQ(c.command.yaw_left, -1.0);
}

TEST(Command, NonFiniteBecomesHover)
{
  for (double bad : {kNaN, kInf, -kInf})
  {
    const TwistConversion a = commandFromTwist(bad, 0.5, 0, 0, 0, 0);
    EXPECT_TRUE(a.non_finite);
    EXPECT_TRUE(a.command.hover);
    const TwistConversion b = commandFromTwist(0.5, 0, 0, bad, 0, 0);
    EXPECT_TRUE(b.non_finite);
    EXPECT_TRUE(b.command.hover);
  }
}

TEST(Command, SanitizeAppliesTheSameRules)
{
  PilotCommand c;
  c.hover = false;
  c.forward = 2.0;
  c.yaw_left = -0.5;
  const TwistConversion s = sanitizeCommand(c);
  EXPECT_TRUE(s.clamped);
  EXPECT_DOUBLE_EQ(s.command.forward, 1.0);
  EXPECT_DOUBLE_EQ(s.command.yaw_left, -0.5);
  c.up = kNaN;
  EXPECT_TRUE(sanitizeCommand(c).command.hover);
  EXPECT_TRUE(sanitizeCommand(c).non_finite);
}

}  // namespace
}  // namespace ardrone_sim
