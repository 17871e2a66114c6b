#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ardrone_driver/config_handshake.h"
#include "ardrone_driver/drone_link.h"
#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/navdata.h"

namespace ardrone_driver
{
namespace
{
using Action = ConfigHandshake::Action;

TEST(ConfigHandshake, OneConfigInFlightWithAckAndClear)
{
  ConfigHandshake h;
  h.enqueue({"control:outdoor", "FALSE", false});
  h.enqueue({"control:altitude_max", "3000", false});
  EXPECT_EQ(h.poll(0.0).action, Action::kNone);  // no navdata yet: nothing to handshake with
  h.onNavdataState(0);
  ConfigHandshake::Output o = h.poll(0.00);
  ASSERT_EQ(o.action, Action::kSendConfig);
  EXPECT_EQ(o.entry.key, "control:outdoor");
  EXPECT_EQ(h.phase(), ConfigHandshake::Phase::kAwaitingAck);
  EXPECT_EQ(h.poll(0.03).action, Action::kNone);
  h.onNavdataState(0);  // not yet acknowledged
  EXPECT_EQ(h.poll(0.06).action, Action::kNone);
  h.onNavdataState(ardrone_protocol::kStateCommandAck);
  EXPECT_EQ(h.poll(0.09).action, Action::kSendAckCtrl);
  EXPECT_EQ(h.phase(), ConfigHandshake::Phase::kAwaitingAckClear);
  EXPECT_EQ(h.poll(0.12).action, Action::kNone);  // CTRL resent only every 50 ms
  h.onNavdataState(ardrone_protocol::kStateCommandAck);
  EXPECT_EQ(h.poll(0.15).action, Action::kSendAckCtrl);
  h.onNavdataState(0);
  // Bit 6 cleared: the first entry is done and the second goes out in the same tick.
  o = h.poll(0.18);
  ASSERT_EQ(o.action, Action::kSendConfig);
  EXPECT_EQ(o.entry.key, "control:altitude_max");
  std::vector<ConfigHandshake::Result> r = h.takeResults();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].entry.key, "control:outdoor");
  EXPECT_TRUE(r[0].acknowledged);
  EXPECT_EQ(r[0].attempts, 1);
  EXPECT_EQ(h.pending(), 1u);
  EXPECT_EQ(h.acknowledgedCount(), 1u);
}

TEST(ConfigHandshake, ClearsAStaleAckBeforeSending)
{
  ConfigHandshake h;
  h.onNavdataState(ardrone_protocol::kStateCommandAck);  // left over from someone else
  h.enqueue({"video:video_channel", "1", true});
  EXPECT_EQ(h.poll(0.0).action, Action::kSendAckCtrl);
  EXPECT_EQ(h.phase(), ConfigHandshake::Phase::kClearingStaleAck);
  EXPECT_EQ(h.poll(0.03).action, Action::kNone);  // no fresh navdata: an old ACK=1 proves nothing
  h.onNavdataState(0);
  const ConfigHandshake::Output o = h.poll(0.04);
  ASSERT_EQ(o.action, Action::kSendConfig);
  EXPECT_TRUE(o.entry.with_ids);
}

TEST(ConfigHandshake, RetriesThenReportsFailure)
{
  ConfigHandshake::Params p;
  p.ack_timeout_s = 0.5;
  p.max_attempts = 3;
  ConfigHandshake h(p);
  h.enqueue({"control:outdoor", "TRUE", false});
  h.enqueue({"control:altitude_max", "3000", false});
  h.onNavdataState(0);
  int sends = 0;
  double t = 0.0;
  for (; t < 3.0; t += 0.03)
  {
    h.onNavdataState(0);  // navdata keeps flowing, never acknowledging
    const ConfigHandshake::Output o = h.poll(t);
    if (o.action == Action::kSendConfig && o.entry.key == "control:outdoor")
    {
      ++sends;
    }
    if (o.action == Action::kSendConfig && o.entry.key == "control:altitude_max")
    {
      break;
    }
  }
  EXPECT_EQ(sends, 3);
  EXPECT_NEAR(t, 1.5, 0.06);  // three timeouts of 0.5 s
  const std::vector<ConfigHandshake::Result> r = h.takeResults();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].acknowledged);
  EXPECT_EQ(r[0].attempts, 3);
  EXPECT_EQ(h.failedCount(), 1u);
  EXPECT_EQ(h.retryCount(), 2u);
}

TEST(ConfigHandshake, AStuckAckBitDoesNotBlockTheQueue)
{
  ConfigHandshake h;
  h.enqueue({"a:b", "1", false});
  h.enqueue({"c:d", "2", false});
  int configs = 0;
  for (double t = 0.0; t < 5.0 && h.busy(); t += 0.03)
  {
    h.onNavdataState(ardrone_protocol::kStateCommandAck);
    if (h.poll(t).action == Action::kSendConfig)
    {
      ++configs;
    }
  }
  EXPECT_FALSE(h.busy());
  EXPECT_EQ(configs, 2);
  EXPECT_EQ(h.takeResults().size(), 2u);
}

TEST(ConfigHandshake, ValidatesParams)
{
  ConfigHandshake::Params p;
  p.ack_timeout_s = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = ConfigHandshake::Params{};
  p.max_attempts = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = ConfigHandshake::Params{};
  p.ctrl_resend_period_s = 1.0;  // longer than the ACK timeout
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_NO_THROW(ConfigHandshake::Params{}.validate());
}

// A drone good enough for the session logic: bootstrap until general:navdata_demo is written,
// bit 6 set by a CONFIG and cleared by AT*CTRL=5, com watchdog until the first AT command. It
// checks that only one CONFIG is ever in flight and that CONFIG_IDS precedes multiconfig keys.
class FakeDrone
{
public:
  uint32_t state = ardrone_protocol::kStateNavdataBootstrap | ardrone_protocol::kStateComWatchdog;
  uint32_t sequence = 0;
  std::vector<std::pair<std::string, std::string>> configs;
  std::vector<ardrone_protocol::AtCommand> all;
  bool config_in_flight = false;
  int overlapping_configs = 0;
  int configs_without_ids = 0;
  std::string last_ids;

  void receive(const std::vector<std::string>& commands)
  {
    for (const std::string& d : ardrone_protocol::packDatagrams(commands))
    {
      for (const ardrone_protocol::AtCommand& c : parser.parse(d))
      {
        all.push_back(c);
        handle(c);
      }
    }
    EXPECT_EQ(parser.totalErrors(), 0u);
  }

  std::vector<uint8_t> navdata()
  {
    ardrone_protocol::NavdataPacket p;
    p.state = state;
    p.sequence = ++sequence;
    if ((state & ardrone_protocol::kStateNavdataBootstrap) == 0)
    {
      p.demo = ardrone_protocol::NavdataDemo{};
      p.demo->battery_percent = 80;
    }
    return ardrone_protocol::encodeNavdata(p);
  }

  std::vector<ardrone_protocol::AtCommand> named(const std::string& name) const
  {
    std::vector<ardrone_protocol::AtCommand> out;
    std::copy_if(all.begin(), all.end(), std::back_inserter(out),
                 [&](const ardrone_protocol::AtCommand& c) { return c.name == name; });
    return out;
  }

private:
  void handle(const ardrone_protocol::AtCommand& c)
  {
    state &= ~ardrone_protocol::kStateComWatchdog;
    if (c.name == "CONFIG_IDS")
    {
      last_ids = c.args[0].text + "," + c.args[1].text + "," + c.args[2].text;
      ids_pending = true;
    }
    else if (c.name == "CONFIG")
    {
      std::string key;
      std::string value;
      ardrone_protocol::decodeConfig(c, key, value);
      if (config_in_flight)
      {
        ++overlapping_configs;
      }
      if (key != "general:navdata_demo" && !ids_pending)
      {
        ++configs_without_ids;
      }
      ids_pending = false;
      configs.emplace_back(key, value);
      config_in_flight = true;
      state |= ardrone_protocol::kStateCommandAck;
      if (key == "general:navdata_demo")
      {
        state &= ~ardrone_protocol::kStateNavdataBootstrap;
      }
    }
    else if (c.name == "CTRL")
    {
      state &= ~ardrone_protocol::kStateCommandAck;
      config_in_flight = false;
    }
  }

  ardrone_protocol::AtParser parser;
  bool ids_pending = false;
};

class DroneLinkTest : public ::testing::Test
{
protected:
  DroneLinkTest() : link(params()) {}

  static DroneLink::Params params()
  {
    DroneLink::Params p;
    return p;
  }

  // Runs AT ticks every 30 ms and 200 Hz navdata until `until_s`.
  void run(double until_s, bool navdata = true)
  {
    for (; now < until_s - 1e-9; now += 0.005)
    {
      if (navdata)
      {
        const std::vector<uint8_t> d = drone.navdata();
        ardrone_protocol::NavdataPacket p;
        ASSERT_EQ(link.onNavdataDatagram(d.data(), d.size(), now, p), ardrone_protocol::NavdataStatus::kOk);
      }
      if (now + 1e-9 >= next_tick)
      {
        last = link.tick(now);
        drone.receive(last.commands);
        triggers += last.send_navdata_trigger ? 1 : 0;
        next_tick += 0.03;
      }
    }
  }

  std::string lastPcmd() const
  {
    for (const std::string& c : last.commands)
    {
      if (c.compare(0, 8, "AT*PCMD=") == 0)
      {
        return c.substr(c.find(',') + 1);
      }
    }
    return "";
  }

  std::string lastRef() const
  {
    return last.commands.at(0).substr(last.commands.at(0).find(',') + 1);
  }

  bool hasEvent(const std::vector<LinkEvent>& events, LinkEvent::Type type)
  {
    return std::any_of(events.begin(), events.end(), [&](const LinkEvent& e) { return e.type == type; });
  }

  FakeDrone drone;
  DroneLink link;
  DroneLink::TickOutput last;
  double now = 0.0;
  double next_tick = 0.0;
  int triggers = 0;
};

TEST_F(DroneLinkTest, BootstrapThenFullModeAndConfigurationInOrder)
{
  EXPECT_EQ(link.state(0.0), LinkState::kWaiting);
  last = link.tick(0.0);
  drone.receive(last.commands);
  EXPECT_TRUE(last.send_navdata_trigger);
  EXPECT_EQ(std::vector<uint8_t>(ardrone_protocol::kNavdataTrigger, ardrone_protocol::kNavdataTrigger + 4),
            (std::vector<uint8_t>{1, 0, 0, 0}));
  next_tick = 0.03;
  run(0.01);
  EXPECT_EQ(link.state(now), LinkState::kBootstrap);
  EXPECT_EQ(link.activeVideoChannel(), -1);
  run(3.0);
  EXPECT_EQ(link.state(now), LinkState::kConnected);
  EXPECT_EQ(drone.overlapping_configs, 0);
  EXPECT_EQ(drone.configs_without_ids, 0);
  EXPECT_EQ(drone.last_ids, "2236dff2,c84c5bf0,a7b2b6c2");
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"general:navdata_demo", "FALSE"},   {"custom:session_id", "2236dff2"},
      {"custom:profile_id", "c84c5bf0"},   {"custom:application_id", "a7b2b6c2"},
      {"control:outdoor", "FALSE"},        {"control:flight_without_shell", "FALSE"},
      {"control:euler_angle_max", "0.21"}, {"control:control_vz_max", "700"},
      {"control:control_yaw", "1.75"},     {"control:altitude_max", "3000"},
      {"video:video_channel", "1"},        {"video:video_codec", "129"},
      {"video:codec_fps", "30"},
  };
  EXPECT_EQ(drone.configs, expected);
  EXPECT_EQ(link.activeVideoChannel(), 1);  // bottom camera, after its ACK
  EXPECT_EQ(link.handshake().acknowledgedCount(), expected.size());
  EXPECT_EQ(link.handshake().failedCount(), 0u);
  // The AT sequence numbers strictly increase from 1 across every command sent.
  uint32_t seq = 0;
  for (const ardrone_protocol::AtCommand& c : drone.all)
  {
    EXPECT_EQ(c.sequence, seq + 1);
    seq = c.sequence;
  }
  EXPECT_EQ(drone.all.front().sequence, 1u);
  const std::vector<LinkEvent> ev = link.takeEvents();
  EXPECT_TRUE(hasEvent(ev, LinkEvent::Type::kLinkUp));
  EXPECT_TRUE(hasEvent(ev, LinkEvent::Type::kVideoChannelChanged));
  EXPECT_FALSE(hasEvent(ev, LinkEvent::Type::kConfigFailed));
}

TEST_F(DroneLinkTest, KeepAliveEveryTickAndComWatchdogWhenFlagged)
{
  run(2.0);
  const size_t refs = drone.named("REF").size();
  const size_t pcmds = drone.named("PCMD").size();
  EXPECT_EQ(refs, pcmds);
  EXPECT_GE(refs, 66u);  // 2 s at one tick per 30 ms
  // COMWDG only while the drone flagged its watchdog outside bootstrap: none so far.
  EXPECT_EQ(drone.named("COMWDG").size(), 0u);
  drone.state |= ardrone_protocol::kStateComWatchdog;
  run(2.1);
  EXPECT_GE(drone.named("COMWDG").size(), 1u);
  drone.state &= ~ardrone_protocol::kStateComWatchdog;
  const size_t before = drone.named("COMWDG").size();
  run(2.3);
  EXPECT_LE(drone.named("COMWDG").size(), before + 1);
}

TEST_F(DroneLinkTest, CmdVelToPcmdAndHoverOnTimeout)
{
  run(2.0);
  EXPECT_EQ(lastPcmd(), "0,0,0,0,0\r");
  ardrone_protocol::VelocityCommand c;
  c.linear_x = 0.5;
  ASSERT_TRUE(link.setVelocity(c, now));
  run(now + 0.031);
  EXPECT_EQ(lastPcmd(), "1,0,-1090519040,0,0\r");
  EXPECT_FALSE(link.hovering());
  run(now + 0.45);
  EXPECT_EQ(lastPcmd(), "1,0,-1090519040,0,0\r");  // still within cmd_vel_timeout_s
  run(now + 0.1);
  EXPECT_EQ(lastPcmd(), "0,0,0,0,0\r");
  EXPECT_TRUE(hasEvent(link.takeEvents(), LinkEvent::Type::kCmdVelTimeout));
  c.linear_x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(link.setVelocity(c, now));
  run(now + 0.031);
  EXPECT_EQ(lastPcmd(), "0,0,0,0,0\r");
}

TEST_F(DroneLinkTest, LinkLossHoversRetriggersAndWaitsForAFreshCommand)
{
  run(2.0);
  link.takeEvents();
  ardrone_protocol::VelocityCommand c;
  c.linear_y = -0.5;
  ASSERT_TRUE(link.setVelocity(c, now));
  triggers = 0;
  const double last_navdata = now;
  run(now + 0.2, false);
  EXPECT_EQ(lastPcmd(), "1,1056964608,0,0,0\r");  // still fresh and still connected
  run(last_navdata + 0.56, false);
  EXPECT_EQ(link.state(now), LinkState::kLost);
  EXPECT_TRUE(hasEvent(link.takeEvents(), LinkEvent::Type::kLinkLost));
  EXPECT_EQ(lastPcmd(), "0,0,0,0,0\r");  // hover at once
  run(last_navdata + 1.6, false);
  EXPECT_GE(triggers, 4);  // every 0.25 s while silent
  EXPECT_LE(triggers, 6);
  // A cmd_vel sent during the loss is not replayed when the link comes back.
  ASSERT_TRUE(link.setVelocity(c, now));
  run(now + 0.1);
  EXPECT_EQ(link.state(now), LinkState::kConnected);
  EXPECT_TRUE(hasEvent(link.takeEvents(), LinkEvent::Type::kLinkUp));
  EXPECT_EQ(lastPcmd(), "0,0,0,0,0\r");
  ASSERT_TRUE(link.setVelocity(c, now));
  run(now + 0.031);
  EXPECT_EQ(lastPcmd(), "1,1056964608,0,0,0\r");
}

TEST_F(DroneLinkTest, TakeoffLandAndEmergencyToggle)
{
  run(2.0);
  EXPECT_EQ(lastRef(), "290717696\r");
  link.takeoff();
  run(now + 0.031);
  EXPECT_EQ(lastRef(), "290718208\r");
  link.land();
  run(now + 0.031);
  EXPECT_EQ(lastRef(), "290717696\r");
  link.toggleEmergency(now);
  run(now + 0.2);
  EXPECT_EQ(lastRef(), "290717952\r");  // held until the emergency bit flips
  drone.state |= ardrone_protocol::kStateEmergency;
  run(now + 0.031);
  EXPECT_EQ(lastRef(), "290717696\r");
  // In emergency, START is forced back to 0: no re-take-off after the recovery.
  link.takeoff();
  run(now + 0.031);
  EXPECT_EQ(lastRef(), "290717696\r");
  drone.state &= ~ardrone_protocol::kStateEmergency;
  run(now + 0.031);
  // Without a flip the SELECT bit is released after emergency_toggle_timeout_s.
  link.toggleEmergency(now);
  run(now + 0.9);
  EXPECT_EQ(lastRef(), "290717952\r");
  run(now + 0.2);
  EXPECT_EQ(lastRef(), "290717696\r");
}

TEST_F(DroneLinkTest, CameraFlightAnimationTrimAndLeds)
{
  run(2.0);
  EXPECT_EQ(link.activeVideoChannel(), 1);
  link.toggleCamera();
  EXPECT_EQ(link.requestedVideoChannel(), 0);
  EXPECT_EQ(link.activeVideoChannel(), 1);  // not before the ACK
  run(now + 0.3);
  EXPECT_EQ(link.activeVideoChannel(), 0);
  EXPECT_FALSE(link.setVideoChannel(2));  // no PiP channels on 2.0
  EXPECT_TRUE(link.setFlightAnimation(16, 0));
  EXPECT_FALSE(link.setFlightAnimation(20, 0));
  run(now + 0.3);
  EXPECT_EQ(drone.configs.back(), (std::pair<std::string, std::string>{"control:flight_anim", "16,15"}));
  EXPECT_TRUE(link.flatTrim());
  EXPECT_FALSE(link.calibrateMagnetometer());  // only in flight
  link.setLedAnimation(ardrone_protocol::ledServiceTypeToAnimation(11), 2.0f, 3);
  run(now + 0.031);
  ASSERT_EQ(drone.named("FTRIM").size(), 1u);
  const std::vector<ardrone_protocol::AtCommand> leds = drone.named("LED");
  ASSERT_EQ(leds.size(), 1u);
  EXPECT_EQ(leds[0].args[0].text, "18");
  EXPECT_EQ(leds[0].args[1].text, "1073741824");
  EXPECT_EQ(leds[0].args[2].text, "3");
  drone.state |= ardrone_protocol::kStateFlying;
  run(now + 0.031);
  EXPECT_FALSE(link.flatTrim());
  EXPECT_TRUE(link.calibrateMagnetometer());
  run(now + 0.031);
  EXPECT_EQ(drone.named("CALIB").size(), 1u);
}

TEST_F(DroneLinkTest, DroneRestartResendsTheConfiguration)
{
  run(3.0);
  const size_t n = drone.configs.size();
  drone.state |= ardrone_protocol::kStateNavdataBootstrap;  // the drone rebooted
  drone.sequence = 0;
  drone.state |= ardrone_protocol::kStateComWatchdog;
  run(6.0);
  EXPECT_TRUE(hasEvent(link.takeEvents(), LinkEvent::Type::kDroneRestarted));
  ASSERT_EQ(drone.configs.size(), 2 * n);
  EXPECT_EQ(drone.configs[n].first, "general:navdata_demo");
  EXPECT_EQ(link.state(now), LinkState::kConnected);
}

TEST(DroneLinkParams, ValidateNamesTheProblem)
{
  DroneLink::Params p;
  EXPECT_NO_THROW(p.validate());
  p.model = 3;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = DroneLink::Params{};
  p.video_codec = 0x20;  // UVLC on a 2.0
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.model = 1;
  EXPECT_NO_THROW(p.validate());
  p.video_channel = 3;  // PiP channel exists on a 1.0
  EXPECT_NO_THROW(p.validate());
  p = DroneLink::Params{};
  p.session_id = "ABCDEF01";  // upper case is not an id
  try
  {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("session_id"), std::string::npos);
  }
  p = DroneLink::Params{};
  p.euler_angle_max_rad = 1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(DroneLinkModel1, FourChannelsAndNoCodecKeysWithoutMulticonfig)
{
  DroneLink::Params p;
  p.model = 1;
  p.video_codec = 0x20;
  p.use_multiconfig = false;
  DroneLink link(p);
  EXPECT_TRUE(link.setVideoChannel(3));
  const std::vector<ConfigEntry> c = link.startupConfig();
  EXPECT_EQ(c.front().key, "general:navdata_demo");
  for (const ConfigEntry& e : c)
  {
    EXPECT_FALSE(e.with_ids);
    EXPECT_NE(e.key, "video:video_codec");
    EXPECT_NE(e.key.compare(0, 7, "custom:"), 0);
  }
}

}  // namespace
}  // namespace ardrone_driver
