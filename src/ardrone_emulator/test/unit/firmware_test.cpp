// DroneFirmware without sockets, on explicit time: bootstrap -> configuration -> demo or full
// navdata decoded by ardrone_protocol's decoder, the ACK bit handshake, PCMD -> simulator command,
// the AT sequence rule, REF edges, the com watchdog and com-lost reaction, configuration keys and
// multiconfig, refused datagrams, and every navdata field in the drone's conventions.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ardrone_emulator/firmware.h"
#include "ardrone_emulator/navdata_composer.h"
#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/config_keys.h"
#include "ardrone_protocol/navdata.h"

namespace ardrone_emulator
{
namespace
{
using ardrone_protocol::AtEncoder;
using ardrone_protocol::NavdataPacket;
using ardrone_protocol::NavdataStatus;

constexpr double kStep = 0.005;
constexpr double kRadToMdeg = 180000.0 / M_PI;

std::shared_ptr<ardrone_sim::World> gymWorld()
{
  return std::make_shared<ardrone_sim::World>(
      ardrone_sim::loadWorld(std::string(ARDRONE_CONFIG_DIR) + "/worlds/gym.yaml"));
}

// A firmware over a quiet simulator, a navdata client and an AT client on one host.
struct Rig
{
  explicit Rig(bool noise = false, int drone_model = 2)
  {
    ardrone_sim::SimParams p;
    p.noise.enabled = noise;
    p.sensors.drone_model = drone_model;
    sim = std::make_unique<ardrone_sim::Simulator>(p, gymWorld());
    firmware = std::make_unique<DroneFirmware>(sim.get(), EmulatorParams());
    firmware->onNavdataDatagram(ardrone_protocol::kNavdataTrigger, 4, navdata_client, now);
  }

  void at(const std::string& commands)
  {
    firmware->onAtDatagram(reinterpret_cast<const uint8_t*>(commands.data()), commands.size(), at_client, now);
  }

  FirmwareOutput step()
  {
    now += kStep;
    return firmware->step(now);
  }

  // Steps for `seconds`, sending REF + PCMD every 30 ms as the driver does; returns the packets.
  std::vector<std::vector<uint8_t>> fly(double seconds)
  {
    std::vector<std::vector<uint8_t>> packets;
    const int steps = static_cast<int>(std::lround(seconds / kStep));
    for (int i = 0; i < steps; ++i)
    {
      if (i % 6 == 0)
      {
        const std::string ref = encoder.ref(start, false);  // numbered before the PCMD
        at(ref + encoder.pcmd(pcmd));
      }
      FirmwareOutput out = step();
      if (!out.navdata.empty())
      {
        packets.push_back(std::move(out.navdata));
      }
    }
    return packets;
  }

  // CONFIG_IDS then CONFIG in one datagram, numbered in that order.
  void configWithIds(const std::string& session, const std::string& user, const std::string& app,
                     const std::string& key, const std::string& value)
  {
    const std::string ids = encoder.configIds(session, user, app);
    at(ids + encoder.config(key, value));
  }

  void fullNavdata()
  {
    at(encoder.config("general:navdata_demo", "FALSE"));
    at(encoder.ctrl(ardrone_protocol::kCtrlAck));
  }

  std::unique_ptr<ardrone_sim::Simulator> sim;
  std::unique_ptr<DroneFirmware> firmware;
  AtEncoder encoder;
  ardrone_protocol::Endpoint navdata_client = ardrone_protocol::makeEndpoint("127.0.0.1", 40000);
  ardrone_protocol::Endpoint at_client = ardrone_protocol::makeEndpoint("127.0.0.1", 40001);
  double now = 0.0;
  bool start = false;
  ardrone_protocol::PcmdArgs pcmd = ardrone_protocol::hoverPcmd();
};

NavdataPacket decode(const std::vector<uint8_t>& bytes)
{
  NavdataPacket p;
  EXPECT_EQ(ardrone_protocol::decodeNavdata(bytes.data(), bytes.size(), p), NavdataStatus::kOk);
  return p;
}

// The first packet of the next `max_steps` steps.
std::vector<uint8_t> nextPacket(Rig* rig, int max_steps = 20)
{
  for (int i = 0; i < max_steps; ++i)
  {
    FirmwareOutput out = rig->step();
    if (!out.navdata.empty())
    {
      return out.navdata;
    }
  }
  ADD_FAILURE() << "no navdata packet within " << max_steps << " steps";
  return {};
}

TEST(Firmware, BootstrapUntilNavdataDemoIsWrittenThenFullNavdataEveryStep)
{
  Rig rig;
  int packets = 0;
  for (int i = 0; i < 26; ++i)
  {
    FirmwareOutput out = rig.step();
    if (out.navdata.empty())
    {
      continue;
    }
    ++packets;
    EXPECT_EQ(out.navdata.size(), ardrone_protocol::kNavdataMinBytes);  // header + checksum only
    const NavdataPacket p = decode(out.navdata);
    EXPECT_TRUE(p.hasState(ardrone_protocol::kStateNavdataBootstrap));
    EXPECT_EQ(p.options_present, 0u);
  }
  EXPECT_EQ(packets, 2);  // one packet per 13 steps in bootstrap

  rig.at(rig.encoder.config("general:navdata_demo", "FALSE"));
  uint32_t last_sequence = 0;
  for (int i = 0; i < 8; ++i)  // within the 50 ms com watchdog: no AT follows the CONFIG
  {
    FirmwareOutput out = rig.step();
    ASSERT_FALSE(out.navdata.empty()) << "full navdata must come every 5 ms step";
    const NavdataPacket p = decode(out.navdata);
    EXPECT_FALSE(p.hasState(ardrone_protocol::kStateNavdataBootstrap));
    EXPECT_FALSE(p.hasState(ardrone_protocol::kStateNavdataDemo));
    EXPECT_TRUE(p.hasState(ardrone_protocol::kStateCommandAck));
    EXPECT_EQ(p.options_present, kEmulatedNavdataOptions);
    EXPECT_GT(p.sequence, last_sequence);
    last_sequence = p.sequence;
  }
}

TEST(Firmware, DemoModeSendsTheSelectedBlocksAt15Hz)
{
  Rig rig;
  rig.at(rig.encoder.config("general:navdata_demo", "TRUE"));
  const std::vector<std::vector<uint8_t>> packets = rig.fly(1.0);
  EXPECT_GE(packets.size(), 15u);
  EXPECT_LE(packets.size(), 16u);
  const NavdataPacket p = decode(packets.back());
  EXPECT_TRUE(p.hasState(ardrone_protocol::kStateNavdataDemo));
  EXPECT_EQ(p.options_present, (1u << ardrone_protocol::kTagDemo) | (1u << ardrone_protocol::kTagVisionDetect));

  const uint32_t mask = (1u << ardrone_protocol::kTagDemo) | (1u << ardrone_protocol::kTagRawMeasures) |
                        (1u << ardrone_protocol::kTagAltitude) | (1u << 14);  // 14 (vision_perf) is not emulated
  rig.at(rig.encoder.config("general:navdata_options", std::to_string(mask)));
  EXPECT_EQ(decode(rig.fly(0.2).back()).options_present, mask & kEmulatedNavdataOptions);
}

TEST(Firmware, ConfigSetsTheAckBitUntilCtrl5)
{
  Rig rig;
  rig.fullNavdata();
  EXPECT_FALSE(decode(nextPacket(&rig)).hasState(ardrone_protocol::kStateCommandAck));
  rig.at(rig.encoder.config("control:altitude_max", "2500"));
  EXPECT_TRUE(decode(nextPacket(&rig)).hasState(ardrone_protocol::kStateCommandAck));
  rig.at(rig.encoder.comwdg());
  EXPECT_TRUE(decode(nextPacket(&rig)).hasState(ardrone_protocol::kStateCommandAck)) << "only CTRL 5 clears it";
  rig.at(rig.encoder.ctrl(ardrone_protocol::kCtrlAck));
  EXPECT_FALSE(decode(nextPacket(&rig)).hasState(ardrone_protocol::kStateCommandAck));

  // A refused value is acknowledged too (the drone answers the command, not the value).
  rig.at(rig.encoder.config("control:no_such_key", "1"));
  EXPECT_TRUE(decode(nextPacket(&rig)).hasState(ardrone_protocol::kStateCommandAck));
  EXPECT_EQ(rig.firmware->counters().config_rejected, 1u);
  EXPECT_NE(rig.firmware->lastConfigRejection().find("unknown key"), std::string::npos);
  EXPECT_EQ(rig.firmware->config().get("control:altitude_max"), "2500");
  EXPECT_NEAR(rig.sim->params().motion.altitude_max_m, 2.5, 1e-12);
}

TEST(Firmware, PcmdFractionsBecomeTheSimulatorCommand)
{
  Rig rig;
  ardrone_protocol::PcmdArgs a;
  a.flag = ardrone_protocol::kPcmdProgressive;
  a.roll = -0.25f;  // bank left
  a.pitch = -0.5f;  // nose down: forward
  a.gaz = 0.3f;
  a.yaw = 0.4f;  // turn right
  rig.at(rig.encoder.pcmd(a));
  const ardrone_sim::PilotCommand& c = rig.sim->command();
  EXPECT_FALSE(c.hover);
  EXPECT_NEAR(c.forward, 0.5, 1e-7);
  EXPECT_NEAR(c.left, 0.25, 1e-7);
  EXPECT_NEAR(c.up, 0.3, 1e-7);
  EXPECT_NEAR(c.yaw_left, -0.4, 1e-7);
  EXPECT_EQ(rig.firmware->lastPcmdSequence(), 1u);

  a.psi = 0.5f;
  a.pitch = 2.0f;  // out of range: clamped by the simulator to nose-up 1 (backward)
  rig.at(rig.encoder.pcmdMag(a));
  EXPECT_NEAR(rig.sim->command().forward, -1.0, 1e-12);

  rig.at(rig.encoder.pcmd(ardrone_protocol::hoverPcmd()));
  EXPECT_TRUE(rig.sim->command().hover);
  EXPECT_EQ(rig.sim->command().forward, 0.0);
}

TEST(Firmware, SequenceNumbersMustGrowAndOneResets)
{
  Rig rig;
  ardrone_protocol::PcmdArgs forward;
  forward.flag = ardrone_protocol::kPcmdProgressive;
  forward.pitch = -0.2f;
  AtEncoder late(10);
  rig.at(late.pcmd(forward));  // seq 10
  EXPECT_FALSE(rig.sim->command().hover);
  AtEncoder stale(5);
  rig.at(stale.pcmd(ardrone_protocol::hoverPcmd()));  // seq 5 <= 10: ignored
  EXPECT_FALSE(rig.sim->command().hover);
  EXPECT_EQ(rig.firmware->counters().at_stale_commands, 1u);
  AtEncoder restart(1);
  rig.at(restart.pcmd(ardrone_protocol::hoverPcmd()));  // seq 1 resets the counter
  EXPECT_TRUE(rig.sim->command().hover);
  rig.at(restart.pcmd(forward));  // seq 2 is now above the last one
  EXPECT_FALSE(rig.sim->command().hover);
  EXPECT_EQ(rig.firmware->counters().at_stale_commands, 1u);
}

TEST(Firmware, RefTakesOffOnTheStartEdgeLandsOnStartZeroAndTogglesEmergencyOnce)
{
  Rig rig;
  rig.fullNavdata();
  rig.start = true;
  rig.fly(0.1);
  EXPECT_EQ(rig.sim->truth().flight_state, ardrone_sim::FlightState::kTakingOff);
  const NavdataPacket taking_off = decode(nextPacket(&rig));
  EXPECT_EQ(taking_off.demo->ctrl_state >> 16, ardrone_protocol::kCtrlTransTakeoff);
  rig.fly(4.0);
  const NavdataPacket hovering = decode(rig.fly(0.05).back());
  EXPECT_EQ(rig.sim->truth().flight_state, ardrone_sim::FlightState::kHovering);
  EXPECT_TRUE(hovering.hasState(ardrone_protocol::kStateFlying));
  EXPECT_EQ(hovering.demo->ctrl_state, static_cast<uint32_t>(ardrone_protocol::kCtrlHovering) << 16);
  EXPECT_NEAR(hovering.demo->altitude_mm, 800, 30);
  EXPECT_EQ(rig.firmware->counters().takeoffs, 1u);

  rig.start = false;
  rig.fly(0.05);
  EXPECT_EQ(rig.sim->truth().flight_state, ardrone_sim::FlightState::kLanding);
  rig.fly(3.0);
  EXPECT_EQ(rig.sim->truth().flight_state, ardrone_sim::FlightState::kLanded);
  rig.fly(0.5);
  EXPECT_EQ(rig.firmware->counters().takeoffs, 1u) << "START held at 0 must not take off again";

  // SELECT: one toggle per rising edge, however long it is held.
  for (int i = 0; i < 5; ++i)
  {
    rig.at(rig.encoder.ref(false, true));
    rig.step();
  }
  EXPECT_EQ(rig.sim->truth().flight_state, ardrone_sim::FlightState::kEmergency);
  EXPECT_TRUE(decode(nextPacket(&rig)).hasState(ardrone_protocol::kStateEmergency));
  rig.at(rig.encoder.ref(false, false));
  rig.at(rig.encoder.ref(false, true));
  EXPECT_EQ(rig.sim->truth().flight_state, ardrone_sim::FlightState::kLanded);
  EXPECT_EQ(rig.firmware->counters().emergency_toggles, 2u);
}

TEST(Firmware, ComWatchdogAfter50msRestartsTheSequenceAndHovers)
{
  Rig rig;
  rig.fullNavdata();
  ardrone_protocol::PcmdArgs forward;
  forward.flag = ardrone_protocol::kPcmdProgressive;
  forward.pitch = -0.3f;
  rig.at(rig.encoder.pcmd(forward));
  const double last_at = rig.now;
  uint32_t sequence = 0;
  bool tripped = false;
  for (int i = 0; i < 20; ++i)
  {
    const NavdataPacket p = decode(nextPacket(&rig, 1));
    const double silent = rig.now - last_at;
    if (!p.hasState(ardrone_protocol::kStateComWatchdog))
    {
      EXPECT_FALSE(tripped) << "the bit stays until AT traffic resumes";
      EXPECT_LE(silent, 0.05 + 1e-6);
      EXPECT_GT(p.sequence, sequence);
    }
    else if (!tripped)
    {
      tripped = true;
      EXPECT_GE(silent, 0.05 - 1e-6) << "tripped too early";
      EXPECT_LE(silent, 0.055 + 1e-6) << "tripped too late";
      EXPECT_EQ(p.sequence, 1u) << "the sequence restarts with the com watchdog";
      EXPECT_TRUE(rig.sim->command().hover) << "no AT: the drone hovers";
    }
    sequence = p.sequence;
  }
  EXPECT_TRUE(tripped);
  EXPECT_EQ(rig.firmware->counters().com_watchdog_events, 1u);
  EXPECT_FALSE(rig.firmware->comLost());
  rig.at(rig.encoder.comwdg());
  const NavdataPacket back = decode(nextPacket(&rig, 1));
  EXPECT_FALSE(back.hasState(ardrone_protocol::kStateComWatchdog));
  EXPECT_EQ(back.sequence, sequence + 1);
}

TEST(Firmware, ComLostAfterTheComWatchdogTimeLandsAndSetsBit13)
{
  Rig rig;
  rig.fullNavdata();
  rig.start = true;
  rig.fly(5.0);
  ASSERT_EQ(rig.sim->truth().flight_state, ardrone_sim::FlightState::kHovering);
  for (int i = 0; i < 40; ++i)  // 0.2 s of silence: com watchdog, hovering with LOST_COM
  {
    rig.step();
  }
  NavdataPacket p = decode(nextPacket(&rig, 1));
  EXPECT_TRUE(p.hasState(ardrone_protocol::kStateComWatchdog));
  EXPECT_FALSE(p.hasState(ardrone_protocol::kStateComLost));
  EXPECT_EQ(p.demo->ctrl_state, (static_cast<uint32_t>(ardrone_protocol::kCtrlHovering) << 16) | 8u);
  for (int i = 0; i < 400; ++i)  // past general:com_watchdog = 2 s
  {
    rig.step();
  }
  p = decode(nextPacket(&rig, 1));
  EXPECT_TRUE(p.hasState(ardrone_protocol::kStateComLost));
  EXPECT_EQ(rig.sim->truth().flight_state, ardrone_sim::FlightState::kLanding);
  EXPECT_EQ(rig.firmware->counters().com_lost_events, 1u);
  rig.at(rig.encoder.comwdg());
  p = decode(nextPacket(&rig, 1));
  EXPECT_FALSE(p.hasState(ardrone_protocol::kStateComLost));
  EXPECT_FALSE(p.hasState(ardrone_protocol::kStateComWatchdog));
}

TEST(Firmware, NavdataIsTheInverseOfTheDriversConversions)
{
  Rig rig(true);
  rig.fullNavdata();
  rig.start = true;
  rig.fly(4.0);
  rig.pcmd.flag = ardrone_protocol::kPcmdProgressive;
  rig.pcmd.pitch = -0.4f;
  rig.pcmd.roll = 0.2f;
  rig.pcmd.yaw = -0.3f;
  const NavdataPacket p = decode(rig.fly(2.0).back());
  const ardrone_sim::SensorSample& s = rig.sim->sensors();
  ASSERT_TRUE(p.demo && p.phys_measures && p.altitude && p.magneto && p.pressure_raw && p.time && p.raw_measures);
  const double tol = 1e-3;  // float32 on the wire
  EXPECT_NEAR(p.demo->phi_mdeg, s.roll_rad * kRadToMdeg, tol * 1e3);
  EXPECT_NEAR(-p.demo->theta_mdeg, s.pitch_rad * kRadToMdeg, tol * 1e3);
  EXPECT_NEAR(-p.demo->psi_mdeg, s.yaw_rad * kRadToMdeg, tol * 1e3);
  EXPECT_NEAR(p.demo->vx_mm_s * 1e-3, s.velocity_mps.x(), tol);
  EXPECT_NEAR(-p.demo->vy_mm_s * 1e-3, s.velocity_mps.y(), tol);
  EXPECT_NEAR(-p.demo->vz_mm_s * 1e-3, s.velocity_mps.z(), tol);
  EXPECT_GT(p.demo->vx_mm_s, 200.0f) << "flying forward";
  EXPECT_NEAR(p.demo->altitude_mm * 1e-3, s.altitude_m, 1e-3);
  EXPECT_EQ(p.demo->battery_percent, static_cast<uint32_t>(std::lround(s.battery_percent)));
  EXPECT_EQ(p.demo->ctrl_state >> 16, ardrone_protocol::kCtrlFlying);
  const double g = 9.80665;
  EXPECT_NEAR(p.phys_measures->phys_accs_mg[0] * 1e-3 * g, s.linear_acceleration_mps2.x(), tol);
  EXPECT_NEAR(-p.phys_measures->phys_accs_mg[1] * 1e-3 * g, s.linear_acceleration_mps2.y(), tol);
  EXPECT_NEAR(-p.phys_measures->phys_accs_mg[2] * 1e-3 * g, s.linear_acceleration_mps2.z(), tol);
  EXPECT_NEAR(p.phys_measures->phys_gyros_deg_s[0] * M_PI / 180.0, s.angular_velocity_radps.x(), tol);
  EXPECT_NEAR(-p.phys_measures->phys_gyros_deg_s[2] * M_PI / 180.0, s.angular_velocity_radps.z(), tol);
  EXPECT_LT(p.phys_measures->phys_accs_mg[2], -900.0f) << "gravity reads -1 g on the drone's z (down) axis";
  EXPECT_NEAR(p.phys_measures->accs_temp_k + 273.15, s.accelerometer_temperature_k, 1e-3);
  EXPECT_NEAR(p.altitude->altitude_vz_mm_s * 1e-3, s.altitude_vz_mps, tol);
  if (s.sonar_valid)
  {
    EXPECT_NEAR(p.altitude->altitude_raw_mm * 1e-3, s.sonar_range_m, 1e-3);
    EXPECT_EQ(p.raw_measures->alt_temp_raw_mm, p.altitude->altitude_raw_mm);
  }
  EXPECT_NEAR(p.raw_measures->vbat_raw_mv * 1e-3, s.battery_voltage_v, 1e-3);
  EXPECT_NEAR(p.magneto->magneto_raw_mg[0] * 1e-7, s.magnetic_field_t.x(), 1e-9);
  EXPECT_NEAR(-p.magneto->magneto_raw_mg[1] * 1e-7, s.magnetic_field_t.y(), 1e-9);
  EXPECT_NEAR(-p.magneto->magneto_raw_mg[2] * 1e-7, s.magnetic_field_t.z(), 1e-9);
  EXPECT_NEAR(p.pressure_raw->pressure_pa, s.pressure_pa, 0.5);
  EXPECT_NEAR(p.pressure_raw->temperature_0p1_c * 0.1, s.temperature_c, 0.05);
  EXPECT_EQ(p.time->time_raw, s.drone_time_raw);
  EXPECT_NEAR(p.references->ref_theta_mdeg, -0.4 * rig.sim->params().motion.euler_angle_max_rad * kRadToMdeg, 1.0);
  EXPECT_EQ(static_cast<uint32_t>(p.references->ui_seq), rig.firmware->lastPcmdSequence());
  EXPECT_EQ(p.pwm->motor[0], s.motor_pwm[0]);
  EXPECT_GT(p.pwm->motor[0], 0);
}

TEST(Firmware, ControlKeysReachTheMotionModelAndOutdoorSwitchesTheCopies)
{
  Rig rig;
  rig.at(rig.encoder.config("control:euler_angle_max", "0.3"));
  EXPECT_NEAR(rig.sim->params().motion.euler_angle_max_rad, 0.3, 1e-12);
  EXPECT_EQ(rig.firmware->config().get("control:indoor_euler_angle_max"), "0.3");
  rig.at(rig.encoder.config("control:euler_angle_max", "0.9"));
  EXPECT_NEAR(rig.sim->params().motion.euler_angle_max_rad, 0.3, 1e-12) << "0.9 rad is out of range";
  EXPECT_EQ(rig.firmware->counters().config_rejected, 1u);
  rig.at(rig.encoder.config("control:control_vz_max", "1000"));
  EXPECT_NEAR(rig.sim->params().motion.control_vz_max_mps, 1.0, 1e-12);
  rig.at(rig.encoder.config("control:control_yaw", "2.5"));
  EXPECT_NEAR(rig.sim->params().motion.control_yaw_radps, 2.5, 1e-12);

  rig.at(rig.encoder.config("control:outdoor", "TRUE"));
  EXPECT_NEAR(rig.sim->params().motion.euler_angle_max_rad, 0.3490658503988659, 1e-6);
  EXPECT_NEAR(rig.sim->params().motion.control_vz_max_mps, 1.0, 1e-12);
  rig.at(rig.encoder.config("control:euler_angle_max", "0.4"));  // lands in the outdoor copy
  EXPECT_EQ(rig.firmware->config().get("control:outdoor_euler_angle_max"), "0.4");
  EXPECT_EQ(rig.firmware->config().get("control:indoor_euler_angle_max"), "0.3");
  rig.at(rig.encoder.config("control:outdoor", "FALSE"));
  EXPECT_NEAR(rig.sim->params().motion.euler_angle_max_rad, 0.3, 1e-12);
  EXPECT_NEAR(rig.sim->params().motion.control_yaw_radps, 2.5, 1e-12);
  rig.at(rig.encoder.config("control:outdoor", "maybe"));
  rig.at(rig.encoder.config("control:euler_angle_max", "0.2rad"));
  rig.at(rig.encoder.config("control:euler_angle_max", "nan"));
  EXPECT_EQ(rig.firmware->counters().config_rejected, 4u);
  EXPECT_NEAR(rig.sim->params().motion.euler_angle_max_rad, 0.3, 1e-12);
}

TEST(Firmware, MulticonfigKeysNeedTheActiveIds)
{
  Rig rig;
  const std::string ses = "2236dff2", usr = "c84c5bf0", app = "a7b2b6c2";
  rig.at(rig.encoder.config("video:video_codec", "129"));
  EXPECT_EQ(rig.firmware->counters().config_rejected, 1u) << "video_codec needs a custom session";
  for (const char* k : {"custom:session_id", "custom:profile_id", "custom:application_id"})
  {
    const std::string id =
        std::string(k) == "custom:session_id" ? ses : (std::string(k) == "custom:profile_id" ? usr : app);
    rig.configWithIds(ses, usr, app, k, id);
  }
  EXPECT_EQ(rig.firmware->config().get("custom:session_id"), ses);
  rig.configWithIds(ses, usr, app, "video:codec_fps", "15");
  EXPECT_EQ(rig.firmware->codecFps(), 15);
  rig.at(rig.encoder.config("video:codec_fps", "20"));  // no CONFIG_IDS: refused in a session
  EXPECT_EQ(rig.firmware->codecFps(), 15);
  rig.configWithIds(ses, usr, "00000000", "video:codec_fps", "20");
  EXPECT_EQ(rig.firmware->codecFps(), 15) << "ids that are not the active ones";
  rig.configWithIds(ses, usr, app, "video:video_codec", "131");
  EXPECT_EQ(rig.firmware->config().get("video:video_codec"), "129") << "720p is not emulated";
  rig.configWithIds(ses, usr, app, "video:video_channel", "0");
  EXPECT_EQ(rig.sim->videoChannel(), 0);
  rig.at(rig.encoder.config("control:outdoor", "FALSE"));  // COMMON keys need no ids
  EXPECT_EQ(rig.firmware->counters().config_rejected, 4u);
  EXPECT_EQ(rig.firmware->counters().config_applied, 6u);
}

// drone_model 1: the AR.Drone 1.0's configuration (UVLC at 15 fps, firmware 1.x), its four video
// channels (2 and 3 picture-in-picture), UVLC the only codec taken, and full navdata without the
// blocks of the 2.0's sensors.
TEST(Firmware, Ardrone1KeysChannelsAndNavdata)
{
  Rig rig(false, 1);
  EXPECT_TRUE(rig.firmware->ardrone1());
  EXPECT_EQ(rig.firmware->config().get("video:video_codec"), "32");
  EXPECT_EQ(rig.firmware->codecFps(), 15);
  EXPECT_EQ(rig.firmware->config().get("general:num_version_soft").substr(0, 2), "1.");
  for (const char* channel : {"2", "3", "0", "1"})
  {
    rig.at(rig.encoder.config("video:video_channel", channel));
    EXPECT_EQ(rig.sim->videoChannel(), std::stoi(channel)) << rig.firmware->lastConfigRejection();
  }
  rig.at(rig.encoder.config("video:video_channel", "4"));  // next
  EXPECT_EQ(rig.sim->videoChannel(), 2);
  rig.at(rig.encoder.config("video:video_channel", "5"));
  EXPECT_NE(rig.firmware->lastConfigRejection().find("AR.Drone 1.0"), std::string::npos);
  EXPECT_EQ(rig.sim->videoChannel(), 2);
  // video_codec is a multiconfig key: inside a session, 32 is taken, P264 and H.264 refused by name.
  const std::string ses = "2236dff2", usr = "c84c5bf0", app = "a7b2b6c2";
  for (const char* k : {"custom:session_id", "custom:profile_id", "custom:application_id"})
  {
    const std::string id =
        std::string(k) == "custom:session_id" ? ses : (std::string(k) == "custom:profile_id" ? usr : app);
    rig.configWithIds(ses, usr, app, k, id);
  }
  const uint64_t rejected = rig.firmware->counters().config_rejected;
  rig.configWithIds(ses, usr, app, "video:video_codec", "32");
  EXPECT_EQ(rig.firmware->counters().config_rejected, rejected) << rig.firmware->lastConfigRejection();
  rig.configWithIds(ses, usr, app, "video:video_codec", "64");
  EXPECT_NE(rig.firmware->lastConfigRejection().find("P264"), std::string::npos);
  rig.configWithIds(ses, usr, app, "video:video_codec", "129");
  EXPECT_EQ(rig.firmware->counters().config_rejected, rejected + 2);
  EXPECT_EQ(rig.firmware->config().get("video:video_codec"), "32");

  rig.fullNavdata();
  const NavdataPacket p = decode(nextPacket(&rig));
  EXPECT_FALSE(p.hasState(ardrone_protocol::kStateNavdataBootstrap));
  EXPECT_TRUE(p.demo.has_value());
  EXPECT_TRUE(p.phys_measures.has_value());
  EXPECT_TRUE(p.altitude.has_value());
  EXPECT_FALSE(p.magneto.has_value());
  EXPECT_FALSE(p.pressure_raw.has_value());
  EXPECT_FALSE(p.wind_speed.has_value());
  EXPECT_FALSE(p.kalman_pressure.has_value());
  EXPECT_FALSE(p.hdvideo_stream.has_value());
  // Full navdata at the model rate, one packet per 5 ms step, as on a 2.0.
  int packets = 0;
  for (int i = 0; i < 200; ++i)
  {
    packets += rig.step().navdata.empty() ? 0 : 1;
  }
  EXPECT_EQ(packets, 200);
}

TEST(Firmware, ForeignMalformedAndOverlongDatagramsAreCountedAndIgnored)
{
  Rig rig;
  rig.at(rig.encoder.pcmd(ardrone_protocol::hoverPcmd()));
  const std::string forward = AtEncoder(100).pcmd(ardrone_protocol::cmdVelToPcmd({0.5, 0, 0, 0, 0, 0}));
  const ardrone_protocol::Endpoint other_port = ardrone_protocol::makeEndpoint("127.0.0.1", 40999);
  rig.firmware->onAtDatagram(reinterpret_cast<const uint8_t*>(forward.data()), forward.size(), other_port, rig.now);
  const ardrone_protocol::Endpoint other_host = ardrone_protocol::makeEndpoint("10.0.0.9", 40001);
  rig.firmware->onAtDatagram(reinterpret_cast<const uint8_t*>(forward.data()), forward.size(), other_host, rig.now);
  EXPECT_TRUE(rig.sim->command().hover);
  EXPECT_EQ(rig.firmware->counters().at_foreign_datagrams, 2u);

  rig.at("AT*PCMD=garbage\rAT*NOPE=5\r");
  rig.at(std::string(1500, 'A'));
  EXPECT_EQ(rig.firmware->counters().at_malformed_datagrams, 2u);
  EXPECT_TRUE(rig.sim->command().hover);
  rig.at(AtEncoder(200).pcmd(ardrone_protocol::cmdVelToPcmd({0.5, 0, 0, 0, 0, 0})) + "AT*JUNK\r");
  EXPECT_FALSE(rig.sim->command().hover) << "the valid command of a partly malformed datagram is kept";
}

TEST(Firmware, ConfigDumpListsTheKeysAndEndsWithNul)
{
  Rig rig;
  rig.at(rig.encoder.ctrl(ardrone_protocol::kCtrlConfigGet));
  EXPECT_EQ(rig.firmware->takeConfigDumpRequests(), 1);
  EXPECT_EQ(rig.firmware->takeConfigDumpRequests(), 0);
  const std::string dump = rig.firmware->configDump();
  ASSERT_FALSE(dump.empty());
  EXPECT_EQ(dump.back(), '\0');
  EXPECT_EQ(ardrone_protocol::findConfigValue(dump, "general:num_version_soft"), "2.4.8");
  EXPECT_EQ(ardrone_protocol::findConfigValue(dump, "general:ardrone_name"), "ardrone_emulator");
  EXPECT_EQ(ardrone_protocol::findConfigValue(dump, "video:video_codec"), "129");
  EXPECT_FALSE(decode(nextPacket(&rig)).hasState(ardrone_protocol::kStateCommandAck)) << "CTRL 4 is no CONFIG";
}

}  // namespace
}  // namespace ardrone_emulator
