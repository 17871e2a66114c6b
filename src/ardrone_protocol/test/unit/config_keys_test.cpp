// The protocol facts that the driver, the emulator and the simulator share (docs/PROTOCOL.md):
// the accepted ranges of the control keys, the hover threshold at its boundary, the dump parser.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/config_keys.h"

namespace ardrone_protocol
{
namespace
{
// The Developer Guide: euler_angle_max "between 0 and 0.52 (ie. 30 deg)".
TEST(ConfigKeys, EulerAngleMaxAcceptsUpToTheGuidesLimit)
{
  EXPECT_DOUBLE_EQ(kEulerAngleMaxLimitRad, 0.52);
  EXPECT_TRUE(eulerAngleMaxAccepted(0.21));
  EXPECT_TRUE(eulerAngleMaxAccepted(0.52));
  EXPECT_FALSE(eulerAngleMaxAccepted(0.5236)) << "exactly 30 deg is above the documented 0.52";
  EXPECT_FALSE(eulerAngleMaxAccepted(0.0));
  EXPECT_FALSE(eulerAngleMaxAccepted(-0.1));
  EXPECT_FALSE(eulerAngleMaxAccepted(std::nan("")));
}

TEST(ConfigKeys, ControlRanges)
{
  EXPECT_TRUE(controlVzMaxAccepted(200.0));
  EXPECT_TRUE(controlVzMaxAccepted(2000.0));
  EXPECT_FALSE(controlVzMaxAccepted(199.0));
  EXPECT_FALSE(controlVzMaxAccepted(2001.0));
  EXPECT_TRUE(controlYawAccepted(0.7));
  EXPECT_TRUE(controlYawAccepted(6.11));
  EXPECT_FALSE(controlYawAccepted(0.69));
  EXPECT_FALSE(controlYawAccepted(6.2));
  EXPECT_TRUE(altitudeMaxAccepted(500));
  EXPECT_TRUE(altitudeMaxAccepted(100000));
  EXPECT_FALSE(altitudeMaxAccepted(499));
  EXPECT_FALSE(altitudeMaxAccepted(100001));
  EXPECT_EQ(videoChannelCount(1), 4);
  EXPECT_EQ(videoChannelCount(2), 2);
  EXPECT_STREQ(videoChannelName(kVideoChannelFront), "front");
  EXPECT_STREQ(videoChannelName(kVideoChannelBottom), "bottom");
  EXPECT_STREQ(videoChannelName(2), "front with bottom inset");
  EXPECT_STREQ(videoChannelName(3), "bottom with front inset");
  EXPECT_STREQ(videoChannelName(4), "unknown");
  EXPECT_STREQ(videoChannelName(-1), "unknown");
}

// ardrone_autonomy compares each component with fabs(v) < 1e-6: 1e-6 itself is not zero.
TEST(HoverRule, ThresholdIsStrict)
{
  VelocityCommand c;
  EXPECT_TRUE(isHoverCommand(c));
  c.linear_x = 9.99e-7;
  c.linear_y = -9.99e-7;
  c.linear_z = 9.99e-7;
  c.angular_z = -9.99e-7;
  EXPECT_TRUE(isHoverCommand(c));
  for (double VelocityCommand::*field : {&VelocityCommand::linear_x, &VelocityCommand::linear_y,
                                         &VelocityCommand::linear_z, &VelocityCommand::angular_z})
  {
    VelocityCommand at_threshold;
    at_threshold.*field = kHoverEpsilon;
    EXPECT_FALSE(isHoverCommand(at_threshold));
    at_threshold.*field = -kHoverEpsilon;
    EXPECT_FALSE(isHoverCommand(at_threshold));
  }
  VelocityCommand tilt_free;
  tilt_free.angular_y = 1e-9;  // any non-zero angular.x or .y: zero tilt without hover
  EXPECT_FALSE(isHoverCommand(tilt_free));
}

TEST(ConfigDump, FindsKeysAndStopsAtNul)
{
  const std::string dump = std::string("general:num_version_soft = 2.4.8\n") + "  video:video_channel =   1 \r\n" +
                           "control:altitude_max =\n" + '\0' + "control:outdoor = TRUE\n";
  EXPECT_EQ(findConfigValue(dump, "general:num_version_soft"), "2.4.8");
  EXPECT_EQ(findConfigValue(dump, "video:video_channel"), "1");
  EXPECT_EQ(findConfigValue(dump, "control:altitude_max"), "");
  EXPECT_EQ(findConfigValue(dump, "control:outdoor"), "") << "text after the NUL is not part of the dump";
  EXPECT_EQ(findConfigValue(dump, "video:video"), "") << "a prefix of a key is not the key";
}

}  // namespace
}  // namespace ardrone_protocol
