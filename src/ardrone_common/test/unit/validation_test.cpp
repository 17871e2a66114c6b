#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "ardrone_common/validation.h"

namespace ardrone_common
{
namespace
{
std::string errorOf(void (*f)(const std::string&, double), double v)
{
  try
  {
    f("speed_mps", v);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}

const double kInf = std::numeric_limits<double>::infinity();
const double kNan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST(Validation, NumbersAreCheckedAndTheNameIsInTheMessage)
{
  EXPECT_EQ(errorOf(requirePositive, 2.0), "");
  EXPECT_EQ(errorOf(requirePositive, 0.0), "speed_mps must be > 0 and finite, got 0");
  EXPECT_NE(errorOf(requirePositive, kInf), "");
  EXPECT_NE(errorOf(requirePositive, kNan), "");
  EXPECT_EQ(errorOf(requireNonNegative, 0.0), "");
  EXPECT_EQ(errorOf(requireNonNegative, -0.5), "speed_mps must be >= 0 and finite, got -0.5");
  EXPECT_EQ(errorOf(requireFinite, -3.0), "");
  EXPECT_NE(errorOf(requireFinite, kNan).find("speed_mps must be finite"), std::string::npos);
  EXPECT_EQ(errorOf(requireFraction, 1.0), "");
  EXPECT_NE(errorOf(requireFraction, 0.0), "");
  EXPECT_NE(errorOf(requireFraction, 1.01), "");
  EXPECT_EQ(errorOf(requirePositiveOrInfinite, kInf), "");
  EXPECT_NE(errorOf(requirePositiveOrInfinite, 0.0), "");
  EXPECT_NE(errorOf(requirePositiveOrInfinite, kNan), "");
}

TEST(Validation, RangesWholeNumbersStringsFramesQuaternions)
{
  EXPECT_NO_THROW(requireRange("rate_hz", 200.0, 1.0, 200.0, "Hz"));
  try
  {
    requireRange("rate_hz", 500.0, 1.0, 200.0, "Hz");
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_STREQ(e.what(), "rate_hz must be in [1, 200] Hz, got 500");
  }
  EXPECT_THROW(requireRange("rate_hz", kNan, 1.0, 200.0), std::invalid_argument);
  EXPECT_NO_THROW(requireWhole("fixes", 3.0, 0.0, 20.0));
  EXPECT_THROW(requireWhole("fixes", 2.5, 0.0, 20.0), std::invalid_argument);
  EXPECT_THROW(requireWhole("fixes", 21.0, 0.0, 20.0), std::invalid_argument);
  EXPECT_THROW(requireNonEmpty("world_file", ""), std::invalid_argument);
  EXPECT_NO_THROW(requireFrameId("map_frame", "map"));
  EXPECT_THROW(requireFrameId("map_frame", "/map"), std::invalid_argument);
  EXPECT_THROW(requireFrameId("map_frame", "my map"), std::invalid_argument);
  EXPECT_THROW(requireFrameId("map_frame", ""), std::invalid_argument);
  EXPECT_NO_THROW(requireUnitQuaternion("q", {{0.0, 0.7071067811865476, 0.0, 0.7071067811865476}}));
  EXPECT_THROW(requireUnitQuaternion("q", {{0.0, 0.0, 0.0, 0.9}}), std::invalid_argument);
  EXPECT_THROW(requireUnitQuaternion("q", {{kNan, 0.0, 0.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(require(false, "because"), std::invalid_argument);
  EXPECT_NO_THROW(require(true, "because"));
}

}  // namespace ardrone_common
