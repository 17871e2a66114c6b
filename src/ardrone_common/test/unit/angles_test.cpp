#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "ardrone_common/angles.h"

namespace ardrone_common
{
TEST(Angles, WrapIntoMinusPiPi)
{
  EXPECT_DOUBLE_EQ(wrapAngle(0.5), 0.5);
  EXPECT_NEAR(wrapAngle(2.0 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrapAngle(-2.0 * kPi - 0.25), -0.25, 1e-12);
  EXPECT_NEAR(wrapAngle(3.5 * kPi), -0.5 * kPi, 1e-12);
  // The interval is (-pi, pi]: -pi maps to +pi.
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
  for (double a = -20.0; a < 20.0; a += 0.37)
  {
    const double w = wrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2.0 * kPi), 0.0, 1e-12);
  }
  EXPECT_TRUE(std::isnan(wrapAngle(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isinf(wrapAngle(std::numeric_limits<double>::infinity())));
}

TEST(Angles, DifferenceIsTheShortestRotation)
{
  EXPECT_NEAR(angleDiff(degToRad(170.0), degToRad(-170.0)), degToRad(-20.0), 1e-12);
  EXPECT_NEAR(angleDiff(degToRad(-170.0), degToRad(170.0)), degToRad(20.0), 1e-12);
  EXPECT_NEAR(radToDeg(degToRad(33.0)), 33.0, 1e-12);
  EXPECT_DOUBLE_EQ(degToRad(180.0), kPi);
}

}  // namespace ardrone_common
