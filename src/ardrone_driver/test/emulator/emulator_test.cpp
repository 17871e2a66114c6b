// The Emulator over real loopback sockets, in process (ephemeral ports): bootstrap -> config ->
// full navdata decoded by ardrone_driver's decoder with valid checksums, the ACK bit handshake on
// the wire, PCMD -> the simulator's command, the com-watchdog bit after 50 ms of silence, PaVE +
// H.264 decoded by the driver's decoder to 640x360 pictures that match the simulator's render, the
// configuration dump on the control port, the emulated outage, and ardrone_driver's own session
// logic (DroneLink) completing its whole start-up configuration against the emulator.
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "ardrone_driver/driver_params.h"
#include "ardrone_driver/drone_link.h"
#include "ardrone_driver/uvlc_video_link.h"
#include "ardrone_driver/video_decoder.h"
#include "ardrone_emulator/emulator.h"
#include "ardrone_emulator/navdata_composer.h"
#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/config_keys.h"
#include "ardrone_protocol/navdata.h"
#include "ardrone_protocol/net.h"
#include "ardrone_protocol/pave.h"
#include "ardrone_protocol/uvlc_codec.h"

namespace ardrone_emulator
{
namespace
{
using ardrone_protocol::Endpoint;
using ardrone_protocol::IoResult;
using ardrone_protocol::NavdataPacket;
using ardrone_protocol::NavdataStatus;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

std::unique_ptr<Emulator> makeEmulator(
    bool noise = false, std::function<void(const ardrone_sim::CameraFrame&, const cv::Mat&)> stream = nullptr,
    int drone_model = 2)
{
  ardrone_sim::SimParams p;
  p.noise.enabled = noise;
  p.sensors.drone_model = drone_model;
  auto world = std::make_shared<ardrone_sim::World>(
      ardrone_sim::loadWorld(std::string(ARDRONE_CONFIG_DIR) + "/worlds/gym.yaml"));
  EmulatorParams e;
  e.navdata_port = 0;
  e.at_port = 0;
  e.video_port = 0;
  e.control_port = 0;
  auto emulator = std::make_unique<Emulator>(std::make_unique<ardrone_sim::Simulator>(p, world), e);
  if (stream)
  {
    emulator->setStreamCallback(std::move(stream));
  }
  emulator->start();
  return emulator;
}

// The driver's side of the navdata and AT ports, with its own core's encoder and decoder.
struct Client
{
  explicit Client(const Emulator& e)
      : navdata_ep(ardrone_protocol::makeEndpoint("127.0.0.1", e.navdataPort())),
        at_ep(ardrone_protocol::makeEndpoint("127.0.0.1", e.atPort()))
  {
    navdata.bind("127.0.0.1", 0);
    at.bind("127.0.0.1", 0);
  }

  void trigger()
  {
    navdata.sendTo(navdata_ep, ardrone_protocol::kNavdataTrigger, sizeof(ardrone_protocol::kNavdataTrigger));
  }

  void send(const std::string& commands)
  {
    at.sendTo(at_ep, reinterpret_cast<const uint8_t*>(commands.data()), commands.size());
  }

  // The next datagram, decoded; every datagram must decode (structure and checksum).
  bool receive(NavdataPacket* p, double timeout_s = 0.5)
  {
    uint8_t buffer[ardrone_protocol::kNavdataMaxBytes];
    size_t size = 0;
    Endpoint from;
    if (navdata.receive(buffer, sizeof(buffer), size, from, timeout_s) != IoResult::kData)
    {
      return false;
    }
    EXPECT_EQ(from, navdata_ep) << "navdata must come from the navdata port";
    const NavdataStatus status = ardrone_protocol::decodeNavdata(buffer, size, *p);
    EXPECT_EQ(status, NavdataStatus::kOk) << ardrone_protocol::toString(status);
    ++received;
    return status == NavdataStatus::kOk;
  }

  // Receives until pred(packet) holds, sending `keepalive` every 20 ms; false after timeout_s.
  template <class Pred>
  bool waitFor(Pred pred, double timeout_s, NavdataPacket* last = nullptr)
  {
    const Clock::time_point t0 = Clock::now();
    Clock::time_point last_send = t0 - std::chrono::seconds(1);
    NavdataPacket p;
    while (seconds(t0) < timeout_s)
    {
      if (Clock::now() - last_send > std::chrono::milliseconds(20))
      {
        send(encoder.comwdg());
        last_send = Clock::now();
      }
      if (receive(&p, 0.02) && pred(p))
      {
        if (last != nullptr)
        {
          *last = p;
        }
        return true;
      }
    }
    return false;
  }

  // Bootstrap -> general:navdata_demo FALSE -> ACK -> CTRL 5 -> ACK cleared.
  void configureFullNavdata()
  {
    trigger();
    ASSERT_TRUE(
        waitFor([](const NavdataPacket& p) { return p.hasState(ardrone_protocol::kStateNavdataBootstrap); }, 2.0));
    send(encoder.config("general:navdata_demo", "FALSE"));
    ASSERT_TRUE(waitFor([](const NavdataPacket& p) { return p.hasState(ardrone_protocol::kStateCommandAck); }, 2.0));
    send(encoder.ctrl(ardrone_protocol::kCtrlAck));
    ASSERT_TRUE(waitFor([](const NavdataPacket& p) { return !p.hasState(ardrone_protocol::kStateCommandAck); }, 2.0));
  }

  ardrone_protocol::UdpSocket navdata;
  ardrone_protocol::UdpSocket at;
  Endpoint navdata_ep;
  Endpoint at_ep;
  ardrone_protocol::AtEncoder encoder;
  int received = 0;
};

TEST(Emulator, BootstrapThenConfigThenFullNavdataWithValidChecksums)
{
  auto emulator = makeEmulator();
  Client client(*emulator);
  client.trigger();
  NavdataPacket p;
  ASSERT_TRUE(client.receive(&p, 2.0));
  EXPECT_TRUE(p.hasState(ardrone_protocol::kStateNavdataBootstrap));
  EXPECT_EQ(p.options_present, 0u) << "bootstrap packets carry no option block";

  client.send(client.encoder.config("general:navdata_demo", "FALSE"));
  ASSERT_TRUE(
      client.waitFor([](const NavdataPacket& q) { return q.hasState(ardrone_protocol::kStateCommandAck); }, 2.0, &p));
  EXPECT_FALSE(p.hasState(ardrone_protocol::kStateNavdataBootstrap));
  client.send(client.encoder.ctrl(ardrone_protocol::kCtrlAck));
  ASSERT_TRUE(
      client.waitFor([](const NavdataPacket& q) { return !q.hasState(ardrone_protocol::kStateCommandAck); }, 2.0));

  // 400 full packets (2 s): each decodes with a valid checksum, every block present, sequence
  // increasing. The keep-alive comes every 20 ms; should this process stall for more than 50 ms,
  // the com watchdog may trip, and only then may the sequence restart.
  int full = 0, watchdog = 0;
  uint32_t last_sequence = 0;
  ASSERT_TRUE(client.waitFor(
      [&](const NavdataPacket& q)
      {
        EXPECT_EQ(q.options_present, kEmulatedNavdataOptions);
        const bool restarted = q.hasState(ardrone_protocol::kStateComWatchdog);
        watchdog += restarted ? 1 : 0;
        if (!restarted)
        {
          EXPECT_GT(q.sequence, last_sequence);
        }
        last_sequence = q.sequence;
        return ++full >= 400;
      },
      10.0));
  EXPECT_LT(watchdog, 40) << "the keep-alive must hold the com watchdog off nearly always";
  const EmulatorStatus s = emulator->status();
  EXPECT_FALSE(s.bootstrap);
  EXPECT_FALSE(s.demo);
  EXPECT_EQ(s.firmware.config_rejected, 0u);
  EXPECT_EQ(s.firmware.at_malformed_datagrams, 0u);
  ASSERT_TRUE(s.navdata_client.has_value());
  EXPECT_EQ(s.navdata_client->port, client.navdata.localPort());
}

TEST(Emulator, PcmdOnTheWireBecomesTheSimulatorCommand)
{
  auto emulator = makeEmulator();
  Client client(*emulator);
  client.configureFullNavdata();
  ardrone_protocol::PcmdArgs a;
  a.flag = ardrone_protocol::kPcmdProgressive;
  a.roll = 0.1f;
  a.pitch = -0.3f;
  a.gaz = -0.2f;
  a.yaw = -0.5f;
  // REF + PCMD every 10 ms, as a driver does, until the emulator has executed one of them (and no
  // com-watchdog hover overrides it): then the simulator's command is that PCMD's.
  bool checked = false;
  const Clock::time_point t0 = Clock::now();
  while (!checked && seconds(t0) < 2.0)
  {
    const std::string ref = client.encoder.ref(true, false);  // numbered before the PCMD
    const std::string pcmd = client.encoder.pcmd(a);
    const uint32_t pcmd_sequence = client.encoder.nextSequence() - 1;
    client.send(ref + pcmd);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    emulator->inspect(
        [&](const ardrone_sim::Simulator& sim, const DroneFirmware& fw)
        {
          if (fw.lastPcmdSequence() != pcmd_sequence || fw.comWatchdog())
          {
            return;
          }
          checked = true;
          const ardrone_sim::PilotCommand& c = sim.command();
          EXPECT_FALSE(c.hover);
          EXPECT_NEAR(c.forward, 0.3, 1e-7);
          EXPECT_NEAR(c.left, -0.1, 1e-7);
          EXPECT_NEAR(c.up, -0.2, 1e-7);
          EXPECT_NEAR(c.yaw_left, 0.5, 1e-7);
          EXPECT_EQ(fw.counters().takeoffs, 1u) << "START held: one take-off";
        });
  }
  ASSERT_TRUE(checked);
  ASSERT_TRUE(client.waitFor([](const NavdataPacket& q)
                             { return q.demo && (q.demo->ctrl_state >> 16) == ardrone_protocol::kCtrlTransTakeoff; },
                             2.0));
  EXPECT_EQ(emulator->status().last_pcmd.flag, ardrone_protocol::kPcmdProgressive);
}

TEST(Emulator, ComWatchdogBitAfter50msOfSilenceAndTheSequenceRestarts)
{
  auto emulator = makeEmulator();
  Client client(*emulator);
  client.configureFullNavdata();
  NavdataPacket p;
  ASSERT_TRUE(client.waitFor([](const NavdataPacket& q) { return q.sequence > 20; }, 2.0, &p));
  const uint32_t before = p.sequence;
  // Silence: no AT for 150 ms.
  const Clock::time_point t0 = Clock::now();
  bool tripped = false;
  uint32_t restart_sequence = 0;
  while (seconds(t0) < 0.15)
  {
    if (client.receive(&p, 0.05) && p.hasState(ardrone_protocol::kStateComWatchdog) && !tripped)
    {
      tripped = true;
      restart_sequence = p.sequence;
    }
  }
  ASSERT_TRUE(tripped) << "no com-watchdog bit after 150 ms without AT";
  EXPECT_LT(restart_sequence, 5u) << "the sequence restarts at 1 with the watchdog (was " << before << ")";
  EXPECT_TRUE(emulator->status().com_watchdog);
  // Traffic again: the bit clears.
  ASSERT_TRUE(
      client.waitFor([](const NavdataPacket& q) { return !q.hasState(ardrone_protocol::kStateComWatchdog); }, 1.0));
  EXPECT_GE(emulator->status().firmware.com_watchdog_events, 1u);
}

double psnr(const cv::Mat& a, const cv::Mat& b)
{
  return cv::PSNR(a, b);
}

TEST(Emulator, PaveH264StreamDecodesTo640x360PicturesOfTheRender)
{
  std::mutex mutex;
  std::map<uint32_t, cv::Mat> streamed;
  // Noise off: the delivered frames are the render itself.
  auto emulator = makeEmulator(false,
                               [&](const ardrone_sim::CameraFrame& f, const cv::Mat& stream)
                               {
                                 std::lock_guard<std::mutex> lock(mutex);
                                 streamed[f.frame_number] = stream.clone();
                               });
  Emulator& e = *emulator;

  ardrone_protocol::TcpClient tcp;
  ASSERT_TRUE(tcp.connect(ardrone_protocol::makeEndpoint("127.0.0.1", e.videoPort()), 2.0)) << tcp.lastError();
  ardrone_protocol::PaveParser parser;
  ardrone_driver::VideoDecoder decoder;
  std::vector<uint8_t> buffer(1 << 16);
  int images = 0, idr = 0, p_frames = 0;
  double min_psnr_stream = 1e9;
  bool first = true;
  const Clock::time_point t0 = Clock::now();
  while (images < 20 && seconds(t0) < 10.0)
  {
    size_t size = 0;
    if (tcp.receive(buffer.data(), buffer.size(), size, 0.2) != IoResult::kData)
    {
      continue;
    }
    parser.feed(buffer.data(), size);
    ardrone_protocol::PaveFrame frame;
    while (parser.next(frame))
    {
      const ardrone_protocol::PaveHeader& h = frame.header;
      EXPECT_EQ(h.video_codec, ardrone_protocol::kPaveCodecMpeg4Avc);
      EXPECT_EQ(h.header_size, 64);
      EXPECT_EQ(h.encoded_width, 640);
      EXPECT_EQ(h.encoded_height, 368);
      EXPECT_EQ(h.display_width, 640);
      EXPECT_EQ(h.display_height, 360);
      EXPECT_EQ(h.payload_size, frame.payload.size());
      if (first)
      {
        EXPECT_EQ(h.frame_type, ardrone_protocol::kPaveFrameIdr) << "a new client starts with an IDR";
        first = false;
      }
      if (h.frame_type == ardrone_protocol::kPaveFrameIdr)
      {
        ++idr;
        EXPECT_GT(h.header1_size, 4) << "IDR frames carry the SPS";
        EXPECT_GT(h.header2_size, 4) << "and the PPS";
        ASSERT_GE(frame.payload.size(), 5u);
        EXPECT_EQ(frame.payload[4] & 0x1F, 7) << "the payload starts with the SPS";
        EXPECT_TRUE(ardrone_driver::containsH264Idr(frame.payload.data(), frame.payload.size()));
      }
      else
      {
        EXPECT_EQ(h.frame_type, ardrone_protocol::kPaveFrameP);
        EXPECT_EQ(h.header1_size, 0);
        ++p_frames;
      }
      ardrone_driver::DecodedImage image;
      ASSERT_EQ(decoder.decode(frame, image), ardrone_driver::VideoDecodeStatus::kImage);
      ASSERT_EQ(image.width, 640u);
      ASSERT_EQ(image.height, 360u);
      cv::Mat decoded(360, 640, CV_8UC3, image.rgb.data());
      std::lock_guard<std::mutex> lock(mutex);
      ASSERT_TRUE(streamed.count(h.frame_number)) << "PaVE frame number " << h.frame_number << " was never streamed";
      min_psnr_stream = std::min(min_psnr_stream, psnr(decoded, streamed[h.frame_number]));
      ++images;
      if (images == 20)
      {
        // Landed and noise-free, the view does not change: the decoded picture is the stream
        // picture of the simulator's render at the start pose (an identical twin renders it).
        ardrone_sim::SimParams sp;
        sp.noise.enabled = false;
        ardrone_sim::Simulator twin(sp, std::make_shared<ardrone_sim::World>(ardrone_sim::loadWorld(
                                            std::string(ARDRONE_CONFIG_DIR) + "/worlds/gym.yaml")));
        cv::Mat render, expected;
        twin.render(ardrone_sim::CameraId::kBottom, &render);
        toStreamImage(render, &expected);
        const double p = psnr(decoded, expected);
        EXPECT_GT(p, 25.0) << "decoded vs the simulator's render";
        std::cout << "PSNR decoded vs render: " << p << " dB\n";
      }
    }
  }
  EXPECT_EQ(images, 20);
  EXPECT_GE(idr, 1);
  EXPECT_GE(p_frames, 10) << "a GOP of 30: mostly P frames";
  EXPECT_GT(min_psnr_stream, 30.0) << "decoded vs the encoded stream picture";
  std::cout << "PSNR decoded vs stream picture (worst of 20): " << min_psnr_stream << " dB\n";
  const EmulatorStatus s = e.status();
  EXPECT_TRUE(s.video_connected);
  EXPECT_GE(s.video_frames_sent, 20u);
  EXPECT_EQ(s.video_encode_errors, 0u);
}

// video:codec_fps (writable in a multiconfig session) caps the stream: 5 fps out of the 15 fps
// camera, i.e. every third frame, 200 ms apart on the drone clock (PaVE timestamps).
TEST(Emulator, CodecFpsCapsTheStreamRate)
{
  auto emulator = makeEmulator();
  Client client(*emulator);
  client.configureFullNavdata();
  const std::string ses = "2236dff2", usr = "c84c5bf0", app = "a7b2b6c2";
  for (const std::pair<const char*, std::string>& kv :
       {std::make_pair("custom:session_id", ses), std::make_pair("custom:profile_id", usr),
        std::make_pair("custom:application_id", app), std::make_pair("video:codec_fps", std::string("5"))})
  {
    const std::string ids = client.encoder.configIds(ses, usr, app);
    client.send(ids + client.encoder.config(kv.first, kv.second));
    ASSERT_TRUE(
        client.waitFor([](const NavdataPacket& q) { return q.hasState(ardrone_protocol::kStateCommandAck); }, 2.0));
    client.send(client.encoder.ctrl(ardrone_protocol::kCtrlAck));
    ASSERT_TRUE(
        client.waitFor([](const NavdataPacket& q) { return !q.hasState(ardrone_protocol::kStateCommandAck); }, 2.0));
  }
  ASSERT_EQ(emulator->status().firmware.config_rejected, 0u) << emulator->status().last_config_rejection;

  ardrone_protocol::TcpClient tcp;
  ASSERT_TRUE(tcp.connect(ardrone_protocol::makeEndpoint("127.0.0.1", emulator->videoPort()), 2.0));
  ardrone_protocol::PaveParser parser;
  std::vector<uint32_t> stamps_ms, numbers;
  std::vector<uint8_t> buffer(1 << 16);
  const Clock::time_point t0 = Clock::now();
  while (stamps_ms.size() < 6 && seconds(t0) < 10.0)
  {
    size_t size = 0;
    if (tcp.receive(buffer.data(), buffer.size(), size, 0.2) != IoResult::kData)
    {
      continue;
    }
    parser.feed(buffer.data(), size);
    ardrone_protocol::PaveFrame frame;
    while (parser.next(frame))
    {
      stamps_ms.push_back(frame.header.timestamp_ms);
      numbers.push_back(frame.header.frame_number);
    }
  }
  ASSERT_GE(stamps_ms.size(), 6u);
  for (size_t i = 1; i < stamps_ms.size(); ++i)
  {
    EXPECT_NEAR(static_cast<double>(stamps_ms[i] - stamps_ms[i - 1]), 200.0, 5.0) << "frame " << i;
    EXPECT_EQ(numbers[i] - numbers[i - 1], 3u) << "every third camera frame";
  }
}

TEST(Emulator, ControlPortSendsTheConfigurationDumpOnCtrl4)
{
  auto emulator = makeEmulator();
  Client client(*emulator);
  ardrone_protocol::TcpClient tcp;
  ASSERT_TRUE(tcp.connect(ardrone_protocol::makeEndpoint("127.0.0.1", emulator->controlPort()), 2.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  client.send(client.encoder.ctrl(ardrone_protocol::kCtrlConfigGet));
  std::string dump;
  std::vector<uint8_t> buffer(4096);
  const Clock::time_point t0 = Clock::now();
  while (dump.find('\0') == std::string::npos && seconds(t0) < 3.0)
  {
    size_t size = 0;
    if (tcp.receive(buffer.data(), buffer.size(), size, 0.1) == IoResult::kData)
    {
      dump.append(reinterpret_cast<const char*>(buffer.data()), size);
    }
  }
  ASSERT_NE(dump.find('\0'), std::string::npos) << "the dump ends with a NUL byte";
  EXPECT_EQ(ardrone_protocol::findConfigValue(dump, "general:num_version_soft"), "2.4.8");
  EXPECT_EQ(ardrone_protocol::findConfigValue(dump, "video:video_channel"), "1");
  // The control thread counts the dump once its send has returned, which a loaded machine may
  // schedule after this thread has read the bytes.
  for (int i = 0; i < 100 && emulator->status().config_dumps_sent == 0; ++i)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(emulator->status().config_dumps_sent, 1u);
}

TEST(Emulator, LinkDownSilencesEveryPortUntilItReturns)
{
  auto emulator = makeEmulator();
  Client client(*emulator);
  client.configureFullNavdata();
  emulator->setLinkUp(false);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  NavdataPacket p;
  while (client.receive(&p, 0.0))
  {
  }
  const uint64_t at_before = emulator->status().firmware.at_datagrams;
  client.send(client.encoder.comwdg());
  EXPECT_FALSE(client.receive(&p, 0.3)) << "no navdata while the link is down";
  EXPECT_EQ(emulator->status().firmware.at_datagrams, at_before) << "AT is not heard while the link is down";
  EXPECT_TRUE(emulator->status().com_watchdog) << "the drone misses the AT traffic";

  emulator->setLinkUp(true);
  ASSERT_TRUE(client.receive(&p, 1.0)) << "navdata resumes to the known client";
  EXPECT_TRUE(p.hasState(ardrone_protocol::kStateComWatchdog));
  ASSERT_TRUE(
      client.waitFor([](const NavdataPacket& q) { return !q.hasState(ardrone_protocol::kStateComWatchdog); }, 1.0));
}

// Runs DroneLink against the emulator on the clock started at t0, a keep-alive tick every 30 ms,
// until done(now) or max_s more seconds; returns whether done() was met. Every link event is
// appended to `events`.
bool runSession(Emulator* emulator, ardrone_driver::DroneLink* link, Clock::time_point t0,
                const std::function<bool(double)>& done, double max_s, std::vector<ardrone_driver::LinkEvent>* events)
{
  Client client(*emulator);
  Clock::time_point next_tick = Clock::now();
  const double end_s = seconds(t0) + max_s;
  while (seconds(t0) < end_s)
  {
    const double now = seconds(t0);
    if (Clock::now() >= next_tick)
    {
      next_tick += std::chrono::milliseconds(30);
      const ardrone_driver::DroneLink::TickOutput out = link->tick(now);
      for (const std::string& d : ardrone_protocol::packDatagrams(out.commands))
      {
        client.send(d);
      }
      if (out.send_navdata_trigger)
      {
        client.trigger();
      }
      for (const ardrone_driver::LinkEvent& e : link->takeEvents())
      {
        events->push_back(e);
      }
      if (done(now))
      {
        return true;
      }
    }
    uint8_t buffer[ardrone_protocol::kNavdataMaxBytes];
    size_t size = 0;
    Endpoint from;
    if (client.navdata.receive(buffer, sizeof(buffer), size, from, 0.005) == IoResult::kData)
    {
      NavdataPacket p;
      link->onNavdataDatagram(buffer, size, seconds(t0), p);
    }
  }
  return false;
}

// ardrone_driver's DroneLink (the driver node's protocol logic) against the emulator: the whole
// start-up configuration, multiconfig ids included, is acknowledged and applied.
TEST(Emulator, DriverSessionLogicCompletesItsConfiguration)
{
  auto emulator = makeEmulator();
  ardrone_driver::DroneLink::Params lp;
  lp.codec_fps = 15;
  ardrone_driver::DroneLink link(lp);
  std::vector<ardrone_driver::LinkEvent> events;
  const Clock::time_point t0 = Clock::now();
  const bool connected = runSession(
      emulator.get(), &link, t0,
      [&link](double now)
      { return link.state(now) == ardrone_driver::LinkState::kConnected && !link.handshake().busy(); },
      15.0, &events);
  ASSERT_TRUE(connected) << "state " << ardrone_driver::toString(link.state(seconds(t0)));
  EXPECT_EQ(link.handshake().failedCount(), 0u);
  EXPECT_EQ(link.handshake().acknowledgedCount(), link.startupConfig().size());
  EXPECT_EQ(link.activeVideoChannel(), 1);
  EXPECT_EQ(link.navdataStats().count(NavdataStatus::kBadChecksum), 0u);
  const EmulatorStatus s = emulator->status();
  EXPECT_EQ(s.firmware.config_rejected, 0u) << s.last_config_rejection;
  EXPECT_EQ(s.firmware.config_applied, link.startupConfig().size());
  emulator->inspect(
      [&](const ardrone_sim::Simulator& sim, const DroneFirmware& fw)
      {
        EXPECT_NEAR(sim.params().motion.euler_angle_max_rad, lp.euler_angle_max_rad, 1e-6);
        EXPECT_NEAR(sim.params().motion.control_vz_max_mps, lp.control_vz_max_mm_s * 1e-3, 1e-9);
        EXPECT_EQ(fw.codecFps(), 15);
        EXPECT_EQ(fw.config().get("custom:session_id"), lp.session_id);
      });
}

// A drone that reboots (the emulator's firmware restarts: bootstrap navdata, sequence from 1) is
// noticed by DroneLink, which sends its whole configuration again and is acknowledged.
TEST(Emulator, DriverSessionLogicReconfiguresARebootedDrone)
{
  auto emulator = makeEmulator();
  ardrone_driver::DroneLink::Params lp;
  lp.codec_fps = 15;
  ardrone_driver::DroneLink link(lp);
  std::vector<ardrone_driver::LinkEvent> events;
  const auto configured = [&link](double now)
  { return link.state(now) == ardrone_driver::LinkState::kConnected && !link.handshake().busy(); };
  const Clock::time_point t0 = Clock::now();
  ASSERT_TRUE(runSession(emulator.get(), &link, t0, configured, 15.0, &events)) << "first configuration";
  const uint64_t acked_before = link.handshake().acknowledgedCount();

  emulator->rebootFirmware();
  EXPECT_TRUE(emulator->status().bootstrap) << "the rebooted firmware starts in bootstrap mode";
  events.clear();
  bool restarted = false;
  const auto reconfigured = [&](double now)
  {
    for (const ardrone_driver::LinkEvent& e : events)
    {
      restarted = restarted || e.type == ardrone_driver::LinkEvent::Type::kDroneRestarted;
    }
    return restarted && configured(now);
  };
  ASSERT_TRUE(runSession(emulator.get(), &link, t0, reconfigured, 15.0, &events)) << "reconfiguration after the reboot";
  EXPECT_EQ(link.handshake().failedCount(), 0u);
  EXPECT_GE(link.handshake().acknowledgedCount(), acked_before + link.startupConfig().size())
      << "the whole start-up configuration is sent again";
  EXPECT_FALSE(emulator->status().bootstrap);
  EXPECT_EQ(link.activeVideoChannel(), 1);
}

// The driver's session logic configures an emulated AR.Drone 1.0 with the 1.0's keys (UVLC, the
// bottom channel, multiconfig) without a refusal.
TEST(EmulatorModel1, DriverSessionLogicCompletesItsConfiguration)
{
  auto emulator = makeEmulator(false, nullptr, 1);
  ardrone_driver::DroneLink::Params lp;
  lp.model = 1;
  lp.video_codec = ardrone_protocol::kCodecUvlc;
  lp.codec_fps = 15;
  ardrone_driver::DroneLink link(lp);
  std::vector<ardrone_driver::LinkEvent> events;
  const Clock::time_point t0 = Clock::now();
  ASSERT_TRUE(runSession(
      emulator.get(), &link, t0,
      [&link](double now)
      { return link.state(now) == ardrone_driver::LinkState::kConnected && !link.handshake().busy(); },
      15.0, &events));
  const EmulatorStatus s = emulator->status();
  EXPECT_EQ(s.firmware.config_rejected, 0u) << s.last_config_rejection;
  EXPECT_EQ(link.handshake().acknowledgedCount(), link.startupConfig().size());
  EXPECT_EQ(link.activeVideoChannel(), 1);
  emulator->inspect(
      [](const ardrone_sim::Simulator& sim, const DroneFirmware& fw)
      {
        EXPECT_EQ(fw.config().get("video:video_codec"), "32");
        EXPECT_EQ(sim.videoChannel(), 1);
      });
}

// AR.Drone 1.0 (drone_model 1): full navdata carries no magnetometer or pressure block, and the UDP
// video link
// (wake-up byte, UVLC decoder) receives the pictures of the active channel: 176x144 on the bottom
// channel, then 320x240 with the bottom inset on channel 2, each decoded close to the picture the
// emulator composed (PSNR against its stream callback).
TEST(EmulatorModel1, NavdataAndUvlcVideoOverUdp)
{
  std::mutex mutex;
  std::map<uint32_t, cv::Mat> streamed;
  auto emulator = makeEmulator(
      false,
      [&](const ardrone_sim::CameraFrame& f, const cv::Mat& picture)
      {
        std::lock_guard<std::mutex> lock(mutex);
        streamed[f.frame_number] = picture.clone();
      },
      1);
  const Clock::time_point t0 = Clock::now();
  // Full navdata of a 1.0: no pressure, magnetometer, wind or HD-recording block.
  Client client(*emulator);
  client.configureFullNavdata();
  NavdataPacket p;
  ASSERT_TRUE(client.waitFor([](const NavdataPacket& q) { return q.demo.has_value(); }, 2.0, &p));
  EXPECT_TRUE(p.phys_measures.has_value());
  EXPECT_FALSE(p.magneto.has_value());
  EXPECT_FALSE(p.pressure_raw.has_value());
  EXPECT_FALSE(p.wind_speed.has_value());
  EXPECT_FALSE(p.kalman_pressure.has_value());
  EXPECT_FALSE(p.hdvideo_stream.has_value());

  ardrone_driver::UvlcVideoLink::Params vp;
  vp.drone_ip = "127.0.0.1";
  vp.drone_port = emulator->videoPort();
  vp.local_ip = "127.0.0.1";
  ardrone_driver::UvlcVideoLink video(vp);
  // Pictures of `channel` until `count` decoded; returns the worst PSNR against the composed one.
  auto receive = [&](int count, int width, int height, int* decoded) -> double
  {
    double worst = 1e9;
    *decoded = 0;
    const Clock::time_point start = Clock::now();
    ardrone_protocol::YuvPicture picture;
    while (*decoded < count && seconds(start) < 10.0)
    {
      client.send(client.encoder.comwdg());  // keep the AT link alive
      if (video.poll(seconds(t0), 0.05, picture) != ardrone_driver::UvlcVideoLink::Event::kPicture)
      {
        continue;
      }
      if (picture.header.width != width)
      {
        continue;  // a picture of the previous channel still in flight
      }
      EXPECT_EQ(picture.header.height, height);
      std::vector<uint8_t> rgb;
      EXPECT_TRUE(ardrone_protocol::rgbFromYuv(picture, 0, 0, width, height, rgb));
      std::lock_guard<std::mutex> lock(mutex);
      const auto it = streamed.find(picture.header.frame_number);
      if (it == streamed.end() || it->second.cols != width || rgb.empty())
      {
        ADD_FAILURE() << "frame " << picture.header.frame_number << " was never composed at " << width << " px";
        return 0.0;
      }
      worst = std::min(worst, psnr(cv::Mat(height, width, CV_8UC3, rgb.data()), it->second));
      ++*decoded;
    }
    return worst;
  };
  int decoded = 0;
  const double bottom_psnr = receive(10, 176, 144, &decoded);
  EXPECT_EQ(decoded, 10);
  EXPECT_GT(bottom_psnr, 30.0) << "decoded vs the composed 176x144 picture";
  std::cout << "model 1, channel 1: worst PSNR of 10 UVLC pictures " << bottom_psnr << " dB\n";
  EXPECT_GE(video.wakeupsSent(), 1u);
  EXPECT_EQ(video.decoder().totalErrors(), 0u);

  // Picture-in-picture, large front with the bottom inset: 320x240 pictures.
  client.send(client.encoder.config("video:video_channel", "2"));
  const double pip_psnr = receive(5, 320, 240, &decoded);
  EXPECT_EQ(decoded, 5);
  EXPECT_GT(pip_psnr, 30.0) << "decoded vs the composed 320x240 picture";
  std::cout << "model 1, channel 2: worst PSNR of 5 UVLC pictures " << pip_psnr << " dB\n";
  const EmulatorStatus s = emulator->status();
  EXPECT_EQ(s.video_channel, 2);
  EXPECT_TRUE(s.video_connected);
  EXPECT_EQ(s.video_encode_errors, 0u);
}

}  // namespace
}  // namespace ardrone_emulator
