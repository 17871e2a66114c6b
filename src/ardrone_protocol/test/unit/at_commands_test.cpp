#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ardrone_protocol/at_commands.h"

namespace ardrone_protocol
{
namespace
{
TEST(FloatBits, MatchesTheProtocolTable)
{
  // docs/PROTOCOL.md §1.5.
  EXPECT_EQ(floatAsInt32(-0.8f), -1085485875);
  EXPECT_EQ(floatAsInt32(0.5f), 1056964608);
  EXPECT_EQ(floatAsInt32(-0.5f), -1090519040);
  EXPECT_EQ(floatAsInt32(1.0f), 1065353216);
  EXPECT_EQ(floatAsInt32(-1.0f), -1082130432);
  EXPECT_EQ(floatAsInt32(0.1f), 1036831949);
  EXPECT_EQ(floatAsInt32(0.0f), 0);
  EXPECT_FLOAT_EQ(int32AsFloat(-1085485875), -0.8f);
}

TEST(AtEncoder, RefWords)
{
  EXPECT_EQ(refWord(false, false), 290717696u);
  EXPECT_EQ(refWord(true, false), 290718208u);
  EXPECT_EQ(refWord(false, true), 290717952u);
  AtEncoder e;
  EXPECT_EQ(e.ref(false, false), "AT*REF=1,290717696\r");
  EXPECT_EQ(e.ref(true, false), "AT*REF=2,290718208\r");
  EXPECT_EQ(e.ref(false, true), "AT*REF=3,290717952\r");
  EXPECT_EQ(e.nextSequence(), 4u);
}

TEST(AtEncoder, EveryCommandExactly)
{
  AtEncoder e(10);
  PcmdArgs a;
  a.flag = 1;
  a.roll = -0.8f;
  a.pitch = 0.5f;
  a.gaz = 0.1f;
  a.yaw = -1.0f;
  EXPECT_EQ(e.pcmd(a), "AT*PCMD=10,1,-1085485875,1056964608,1036831949,-1082130432\r");
  a.flag = kPcmdProgressive | kPcmdMagneto;
  a.psi = -0.5f;
  a.psi_accuracy = 1.0f;
  EXPECT_EQ(e.pcmdMag(a), "AT*PCMD_MAG=11,5,-1085485875,1056964608,1036831949,-1082130432,-1090519040,1065353216\r");
  EXPECT_EQ(e.ftrim(), "AT*FTRIM=12\r");
  EXPECT_EQ(e.calib(0), "AT*CALIB=13,0\r");
  EXPECT_EQ(e.config("control:outdoor", "FALSE"), "AT*CONFIG=14,\"control:outdoor\",\"FALSE\"\r");
  EXPECT_EQ(e.configIds("2236dff2", "c84c5bf0", "a7b2b6c2"),
            "AT*CONFIG_IDS=15,\"2236dff2\",\"c84c5bf0\",\"a7b2b6c2\"\r");
  EXPECT_EQ(e.comwdg(), "AT*COMWDG=16\r");
  EXPECT_EQ(e.ctrl(kCtrlAck), "AT*CTRL=17,5,0\r");
  EXPECT_EQ(e.ctrl(kCtrlConfigGet), "AT*CTRL=18,4,0\r");
  EXPECT_EQ(e.led(3, 2.0f, 5), "AT*LED=19,3,1073741824,5\r");
  EXPECT_EQ(e.anim(16, 15), "AT*ANIM=20,16,15\r");
  e.resetSequence();
  EXPECT_EQ(e.ftrim(), "AT*FTRIM=1\r");
}

TEST(AtEncoder, RefusesStringsThatWouldBreakTheFraming)
{
  AtEncoder e;
  EXPECT_THROW(e.config("general:ardrone_name", "a\"b"), std::invalid_argument);
  EXPECT_THROW(e.config("general:ardrone_name", "a\rb"), std::invalid_argument);
  EXPECT_THROW(e.configIds("0000000\n", "00000000", "00000000"), std::invalid_argument);
  // A refused command consumes no sequence number.
  EXPECT_EQ(e.nextSequence(), 1u);
}

TEST(CmdVel, AxisMappingAndClamping)
{
  VelocityCommand c;
  c.linear_x = 0.5;   // forward -> pitch -0.5 (nose down)
  c.linear_y = 0.8;   // left -> roll -0.8
  c.linear_z = 0.1;   // up -> gaz +0.1
  c.angular_z = 1.0;  // counter-clockwise -> yaw -1
  const PcmdArgs p = cmdVelToPcmd(c);
  EXPECT_EQ(p.flag, kPcmdProgressive);
  EXPECT_FLOAT_EQ(p.pitch, -0.5f);
  EXPECT_FLOAT_EQ(p.roll, -0.8f);
  EXPECT_FLOAT_EQ(p.gaz, 0.1f);
  EXPECT_FLOAT_EQ(p.yaw, -1.0f);
  AtEncoder e(3);
  EXPECT_EQ(e.pcmd(p), "AT*PCMD=3,1,-1085485875,-1090519040,1036831949,-1082130432\r");

  c = VelocityCommand{};
  c.linear_x = -3.0;
  c.angular_z = -7.0;
  const PcmdArgs q = cmdVelToPcmd(c);
  EXPECT_FLOAT_EQ(q.pitch, 1.0f);
  EXPECT_FLOAT_EQ(q.yaw, 1.0f);
}

TEST(CmdVel, HoverRule)
{
  VelocityCommand zero;
  PcmdArgs p = cmdVelToPcmd(zero);
  EXPECT_EQ(p.flag, 0);
  EXPECT_EQ(AtEncoder(1).pcmd(p), "AT*PCMD=1,0,0,0,0,0\r");

  VelocityCommand tiny;
  tiny.linear_x = 5e-7;
  tiny.angular_z = -5e-7;
  EXPECT_EQ(cmdVelToPcmd(tiny).flag, 0);

  // A non-zero angular.x (or .y) means "zero tilt, but do not hover".
  VelocityCommand no_hover;
  no_hover.angular_x = 1.0;
  p = cmdVelToPcmd(no_hover);
  EXPECT_EQ(p.flag, kPcmdProgressive);
  EXPECT_EQ(AtEncoder(1).pcmd(p), "AT*PCMD=1,1,0,0,0,0\r");

  VelocityCommand just_above;
  just_above.linear_z = 2e-6;
  EXPECT_EQ(cmdVelToPcmd(just_above).flag, kPcmdProgressive);

  VelocityCommand bad;
  bad.linear_x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(isFinite(bad));
  EXPECT_TRUE(isFinite(zero));
}

TEST(Datagrams, PackWithoutSplittingAndWithinTheLimit)
{
  AtEncoder e;
  std::vector<std::string> cmds;
  std::string all;
  for (int i = 0; i < 100; ++i)
  {
    PcmdArgs a;
    a.flag = 1;
    a.roll = -0.8f;
    a.yaw = 0.1f;
    cmds.push_back(e.pcmd(a));
    cmds.push_back(e.config("control:altitude_max", std::to_string(1000 + i)));
    all += cmds[cmds.size() - 2] + cmds.back();
  }
  const std::vector<std::string> dgrams = packDatagrams(cmds);
  std::string joined;
  AtParser parser;
  size_t parsed = 0;
  for (const std::string& d : dgrams)
  {
    EXPECT_LE(d.size(), kMaxAtDatagramBytes);
    EXPECT_EQ(d.back(), '\r');
    joined += d;
    parsed += parser.parse(d).size();
  }
  EXPECT_EQ(joined, all);
  EXPECT_EQ(parsed, cmds.size());
  EXPECT_EQ(parser.totalErrors(), 0u);
  // Greedy packing is optimal for an ordered sequence: total / 1024 rounded up at least.
  EXPECT_GE(dgrams.size(), (all.size() + kMaxAtDatagramBytes - 1) / kMaxAtDatagramBytes);
  EXPECT_LE(dgrams.size(), (all.size() + kMaxAtDatagramBytes - 1) / kMaxAtDatagramBytes + 1);

  // Exactly 1024 bytes fit in one datagram; one more byte needs a second one.
  const std::string a(1000, 'A');
  const std::string b(24, 'B');
  EXPECT_EQ(packDatagrams({a, b}).size(), 1u);
  EXPECT_EQ(packDatagrams({a, b + "C"}).size(), 2u);
  EXPECT_THROW(packDatagrams({std::string(1025, 'X')}), std::invalid_argument);
  EXPECT_TRUE(packDatagrams({}).empty());
}

TEST(AtParser, RoundTripsTheEncoder)
{
  AtEncoder e(41);
  PcmdArgs a;
  a.flag = 1;
  a.roll = -0.25f;
  a.pitch = 0.75f;
  a.gaz = -1.0f;
  a.yaw = 0.125f;
  // One statement per command: the evaluation order of a + chain is unspecified.
  std::string d = e.ref(true, false);
  d += e.pcmd(a);
  d += e.config("leds:leds_anim", "3,1073741824,2");
  d += e.ctrl(5);
  d += e.comwdg();
  d += e.pcmdMag(a);
  AtParser parser;
  const std::vector<AtCommand> cmds = parser.parse(d);
  ASSERT_EQ(cmds.size(), 6u);
  uint32_t ref = 0;
  ASSERT_TRUE(decodeRef(cmds[0], ref));
  EXPECT_EQ(ref, 290718208u);
  for (size_t i = 0; i < cmds.size(); ++i)
  {
    EXPECT_EQ(cmds[i].sequence, 41u + i);
  }
  PcmdArgs back;
  ASSERT_TRUE(decodePcmd(cmds[1], back));
  EXPECT_EQ(back.flag, 1);
  EXPECT_EQ(back.roll, -0.25f);
  EXPECT_EQ(back.pitch, 0.75f);
  EXPECT_EQ(back.gaz, -1.0f);
  EXPECT_EQ(back.yaw, 0.125f);
  std::string key;
  std::string value;
  ASSERT_TRUE(decodeConfig(cmds[2], key, value));
  EXPECT_EQ(key, "leds:leds_anim");
  EXPECT_EQ(value, "3,1073741824,2");
  int mode = 0;
  ASSERT_TRUE(decodeCtrl(cmds[3], mode));
  EXPECT_EQ(mode, 5);
  EXPECT_EQ(cmds[4].name, "COMWDG");
  EXPECT_TRUE(cmds[4].args.empty());
  ASSERT_TRUE(decodePcmd(cmds[5], back));
  EXPECT_EQ(cmds[5].name, "PCMD_MAG");
  EXPECT_FALSE(decodeRef(cmds[1], ref));
  EXPECT_EQ(parser.totalErrors(), 0u);
}

TEST(AtParser, CountsAndDropsMalformedCommands)
{
  AtParser p;
  // Good commands around bad ones survive.
  const std::string d =
      "AT*REF=1,290717696\r"
      "AT*PCMD=2,1,0,0\r"        // too few arguments
      "XX*REF=3,0\r"             // no AT* prefix
      "AT*FOO=4,1\r"             // unknown command
      "AT*REF=abc,1\r"           // bad sequence
      "AT*REF=-5,1\r"            // negative sequence
      "AT*CONFIG=6,\"a,b\r"      // unterminated string
      "AT*CONFIG=7,a,\"b\"\r"    // unquoted string argument
      "AT*REF=8,1.5\r"           // float text instead of int bits
      "AT*REF=9,99999999999\r"   // int out of range
      "AT*PCMD=10,1,0,0,0,0,\r"  // trailing comma
      "AT*COMWDG=11\r"
      "AT*REF=12,0";  // no CR
  const std::vector<AtCommand> cmds = p.parse(d);
  ASSERT_EQ(cmds.size(), 2u);
  EXPECT_EQ(cmds[0].name, "REF");
  EXPECT_EQ(cmds[1].name, "COMWDG");
  EXPECT_EQ(p.errorCount(AtParseError::kBadArgument), 5u);
  EXPECT_EQ(p.errorCount(AtParseError::kMissingPrefix), 1u);
  EXPECT_EQ(p.errorCount(AtParseError::kUnknownCommand), 1u);
  EXPECT_EQ(p.errorCount(AtParseError::kBadSequence), 2u);
  EXPECT_EQ(p.errorCount(AtParseError::kUnterminatedString), 1u);
  EXPECT_EQ(p.errorCount(AtParseError::kMissingTerminator), 1u);
  EXPECT_EQ(p.commandsParsed(), 2u);

  // The drone drops a datagram above 1024 bytes whole.
  std::string big;
  while (big.size() <= kMaxAtDatagramBytes)
  {
    big += "AT*COMWDG=1\r";
  }
  EXPECT_TRUE(p.parse(big).empty());
  EXPECT_EQ(p.errorCount(AtParseError::kDatagramTooLong), 1u);
  EXPECT_STREQ(toString(AtParseError::kDatagramTooLong), "datagram_too_long");
}

TEST(Ids, Crc32AndLedMapping)
{
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);  // the standard CRC-32 check value
  EXPECT_EQ(toConfigId(crc32("ardrone_localization")), "c84c5bf0");
  EXPECT_EQ(toConfigId(0x1Au), "0000001a");
  EXPECT_EQ(ledServiceTypeToAnimation(0), 0);
  EXPECT_EQ(ledServiceTypeToAnimation(10), 10);
  EXPECT_EQ(ledServiceTypeToAnimation(11), 18);
  EXPECT_EQ(ledServiceTypeToAnimation(13), 20);
  EXPECT_EQ(ledServiceTypeToAnimation(14), 0);
  EXPECT_EQ(ledServiceTypeToAnimation(25), 18);
  EXPECT_EQ(flightAnimationDefaultDurationMs(0), 1000);
  EXPECT_EQ(flightAnimationDefaultDurationMs(16), 15);
  EXPECT_EQ(flightAnimationDefaultDurationMs(20), -1);
}

}  // namespace
}  // namespace ardrone_protocol
