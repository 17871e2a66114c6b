// rostest of ardrone_driver_node as an AR.Drone 1.0 driver against a loopback peer on 127.0.0.1:
// navdata built by the protocol's encoder, AT commands read by its parser, a configuration dump on
// the control port, UVLC pictures over UDP with every fourth datagram garbage. The AR.Drone 2.0
// suite (driver_rostest.cpp) flies against the real emulator; this peer remains only until the
// emulator speaks the 1.0 protocol (its UDP UVLC video), then these cases move there too.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <ardrone_msgs/Navdata.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/MagneticField.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/config_keys.h"
#include "ardrone_protocol/navdata.h"
#include "ardrone_protocol/net.h"
#include "ardrone_protocol/uvlc_codec.h"
#include "rostest_helpers.h"

namespace ardrone_driver
{
namespace
{
using ardrone_protocol::UvlcEncoder;
// Peer ports (the .test file passes the same ones to the driver) and the model it plays.
struct PeerConfig
{
  int model = 1;
  uint16_t navdata_port = 47554;
  uint16_t at_port = 47556;
  uint16_t video_port = 47555;
  uint16_t control_port = 47559;
};
constexpr double kNavdataLatency = 0.01;
constexpr double kVideoLatency = 0.02;
constexpr double kDeg = M_PI / 180.0;

int listenTcp(uint16_t port)
{
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 || ::listen(fd, 4) != 0)
  {
    ADD_FAILURE() << "cannot listen on TCP " << port;
  }
  return fd;
}

// Accepts one connection within timeout_s, or returns -1.
int acceptWithin(int listen_fd, double timeout_s)
{
  pollfd p{listen_fd, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(timeout_s * 1000)) <= 0)
  {
    return -1;
  }
  return ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
}

// Received AT command with its arrival time.
struct SeenCommand
{
  ardrone_protocol::AtCommand cmd;
  double time;
};

class FakeDronePeer
{
public:
  std::atomic<bool> send_navdata{true};

  explicit FakeDronePeer(const PeerConfig& config) : config_(config) {}

  void start()
  {
    navdata_.bind("127.0.0.1", config_.navdata_port);
    at_.bind("127.0.0.1", config_.at_port);
    video_udp_.bind("127.0.0.1", config_.video_port);
    control_listen_ = listenTcp(config_.control_port);
    threads_.emplace_back(&FakeDronePeer::navdataLoop, this);
    threads_.emplace_back(&FakeDronePeer::atLoop, this);
    threads_.emplace_back(&FakeDronePeer::videoUdpLoop, this);
    threads_.emplace_back(&FakeDronePeer::controlLoop, this);
  }

  void stop()
  {
    running_ = false;
    for (std::thread& t : threads_)
    {
      t.join();
    }
    ::close(control_listen_);
  }

  std::vector<SeenCommand> commands(const std::string& name, double since = 0.0)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<SeenCommand> out;
    for (const SeenCommand& c : seen_)
    {
      if (c.cmd.name == name && c.time >= since)
      {
        out.push_back(c);
      }
    }
    return out;
  }
  std::vector<std::pair<std::string, std::string>> configs()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return configs_;
  }
  int triggers()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return triggers_;
  }
  // AR.Drone 1.0: wake-up bytes received on the UDP video port, and whether to answer them.
  std::atomic<bool> stream_udp_video{true};
  int wakeups()
  {
    return wakeups_;
  }
  bool dumpSent()
  {
    return dump_sent_;
  }
  bool haveDriver()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return have_driver_;
  }
  // AR.Drone 1.0 has no magnetometer, barometer or wind blocks.
  static ardrone_protocol::NavdataPacket fullPacket(uint32_t state, uint32_t seq, int model)
  {
    ardrone_protocol::NavdataPacket p;
    p.state = state;
    p.sequence = seq;
    if (state & ardrone_protocol::kStateNavdataBootstrap)
    {
      return p;
    }
    p.demo = ardrone_protocol::NavdataDemo{};
    p.demo->ctrl_state = static_cast<uint32_t>(ardrone_protocol::kCtrlHovering) << 16;
    p.demo->battery_percent = 73;
    p.demo->theta_mdeg = 1000.0f;  // 1 deg nose up
    p.demo->phi_mdeg = -2000.0f;   // 2 deg left wing down
    p.demo->psi_mdeg = 90000.0f;   // 90 deg clockwise
    p.demo->altitude_mm = 812;
    p.demo->vx_mm_s = 500.0f;
    p.demo->vy_mm_s = -250.0f;  // to the left
    p.demo->vz_mm_s = 100.0f;   // down
    p.time = ardrone_protocol::NavdataTime{ardrone_protocol::droneTimeRaw(100.0 + seq * 0.005)};
    p.raw_measures = ardrone_protocol::NavdataRawMeasures{};
    p.raw_measures->vbat_raw_mv = 12000;
    p.raw_measures->alt_temp_raw_mm = 800;
    p.phys_measures = ardrone_protocol::NavdataPhysMeasures{};
    p.phys_measures->phys_accs_mg = {0.0f, 0.0f, -1000.0f};
    p.phys_measures->phys_gyros_deg_s = {10.0f, 0.0f, -20.0f};
    p.altitude = ardrone_protocol::NavdataAltitude{};
    p.altitude->altitude_raw_mm = 805;
    if (model == 2)
    {
      p.magneto = ardrone_protocol::NavdataMagneto{};
      p.magneto->magneto_raw_mg = {200.0f, 100.0f, -300.0f};
      p.pressure_raw = ardrone_protocol::NavdataPressureRaw{};
      p.pressure_raw->pressure_pa = 101325;
    }
    return p;
  }

private:
  void navdataLoop()
  {
    std::vector<uint8_t> buf(2048);
    double next = wallNow();
    while (running_)
    {
      size_t size = 0;
      ardrone_protocol::Endpoint from;
      if (navdata_.receive(buf.data(), buf.size(), size, from, 0.002) == ardrone_protocol::IoResult::kData &&
          size == 4 && std::equal(buf.begin(), buf.begin() + 4, ardrone_protocol::kNavdataTrigger))
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++triggers_;
        driver_ = from;
        have_driver_ = true;
      }
      if (wallNow() < next)
      {
        continue;
      }
      next += 0.005;  // 200 Hz, as full mode
      if (wallNow() > next + 0.1)
      {
        next = wallNow();
      }
      std::vector<uint8_t> packet;
      ardrone_protocol::Endpoint to;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!have_driver_ || !send_navdata)
        {
          continue;
        }
        ++sequence_;
        packet = ardrone_protocol::encodeNavdata(fullPacket(state_, sequence_, config_.model));
        to = driver_;
      }
      navdata_.sendTo(to, packet.data(), packet.size());
    }
  }

  void atLoop()
  {
    std::vector<uint8_t> buf(2048);
    while (running_)
    {
      size_t size = 0;
      ardrone_protocol::Endpoint from;
      if (at_.receive(buf.data(), buf.size(), size, from, 0.02) != ardrone_protocol::IoResult::kData)
      {
        continue;
      }
      const double t = wallNow();
      std::lock_guard<std::mutex> lock(mutex_);
      ++datagrams_;
      const std::vector<ardrone_protocol::AtCommand> cmds = parser_.parse(buf.data(), size);
      bool ref = false;
      bool pcmd = false;
      for (const ardrone_protocol::AtCommand& c : cmds)
      {
        seen_.push_back({c, t});
        ref = ref || c.name == "REF";
        pcmd = pcmd || c.name == "PCMD";
        state_ &= ~ardrone_protocol::kStateComWatchdog;
        std::string key;
        std::string value;
        int mode = 0;
        if (ardrone_protocol::decodeConfig(c, key, value))
        {
          configs_.emplace_back(key, value);
          state_ |= ardrone_protocol::kStateCommandAck;
          if (key == "general:navdata_demo")
          {
            state_ &= ~ardrone_protocol::kStateNavdataBootstrap;
          }
        }
        else if (ardrone_protocol::decodeCtrl(c, mode) && mode == ardrone_protocol::kCtrlAck)
        {
          state_ &= ~ardrone_protocol::kStateCommandAck;
        }
        else if (ardrone_protocol::decodeCtrl(c, mode) && mode == ardrone_protocol::kCtrlConfigGet)
        {
          dump_requested_ = true;
        }
      }
      if (!ref || !pcmd || size > ardrone_protocol::kMaxAtDatagramBytes)
      {
        keepalive_ok_ = false;
      }
    }
  }

  // AR.Drone 1.0 UDP video: answers the wake-up byte with raw (non-PaVE) UVLC pictures, 176x144
  // (the bottom camera's QCIF picture), every 66 ms (15 fps) while stream_udp_video is set; every
  // fourth datagram is garbage, which the driver must count and drop.
  void videoUdpLoop()
  {
    std::vector<uint8_t> buf(2048);
    ardrone_protocol::Endpoint client;
    bool have_client = false;
    double next = 0.0;
    const std::vector<uint8_t> garbage(1000, 0x5A);
    std::vector<uint8_t> card(176 * 144 * 3);
    for (size_t i = 0; i < card.size(); ++i)
    {
      card[i] = static_cast<uint8_t>((i / 3 % 176) + (i % 3) * 40);
    }
    UvlcEncoder encoder;
    uint32_t frame = 0;
    while (running_)
    {
      size_t size = 0;
      ardrone_protocol::Endpoint from;
      if (video_udp_.receive(buf.data(), buf.size(), size, from, 0.01) == ardrone_protocol::IoResult::kData &&
          size == 1 && buf[0] == ardrone_protocol::kVideoWakeup)
      {
        ++wakeups_;
        client = from;
        have_client = true;
      }
      if (have_client && stream_udp_video && wallNow() >= next)
      {
        const std::vector<uint8_t> uvlc =
            ++frame % 4 == 0 ? garbage : encoder.encodeRgb(card.data(), 176, 144, 176 * 3, frame);
        video_udp_.sendTo(client, uvlc.data(), uvlc.size());
        next = wallNow() + 0.066;
      }
    }
  }

  void controlLoop()
  {
    while (running_)
    {
      const int fd = acceptWithin(control_listen_, 0.1);
      if (fd < 0)
      {
        continue;
      }
      const double end = wallNow() + 5.0;
      while (running_ && !dump_requested_ && wallNow() < end)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      if (dump_requested_)
      {
        const std::string dump = std::string(
                                     "general:num_version_config = 1\ngeneral:num_version_soft = 2.4.8\n"
                                     "general:ardrone_name = loopback peer\ncontrol:altitude_max = 3000\n") +
                                 std::string(1, '\0');
        ::send(fd, dump.data(), dump.size(), MSG_NOSIGNAL);
        dump_sent_ = true;
      }
      ::close(fd);
    }
  }

  PeerConfig config_;
  ardrone_protocol::UdpSocket navdata_;
  ardrone_protocol::UdpSocket at_;
  ardrone_protocol::UdpSocket video_udp_;
  int control_listen_ = -1;
  std::vector<std::thread> threads_;
  std::atomic<bool> running_{true};
  std::atomic<int> wakeups_{0};
  std::atomic<bool> dump_requested_{false};
  std::atomic<bool> dump_sent_{false};

  std::mutex mutex_;
  ardrone_protocol::AtParser parser_;
  uint32_t state_ = ardrone_protocol::kStateNavdataBootstrap | ardrone_protocol::kStateComWatchdog |
                    ardrone_protocol::kStateVideo | ardrone_protocol::kStateVision;
  uint32_t sequence_ = 0;
  bool have_driver_ = false;
  ardrone_protocol::Endpoint driver_;
  int triggers_ = 0;
  int datagrams_ = 0;
  bool keepalive_ok_ = true;
  std::vector<SeenCommand> seen_;
  std::vector<std::pair<std::string, std::string>> configs_;
};

FakeDronePeer* g_peer = nullptr;

TEST(Model1, NavdataAndConfiguration)
{
  ASSERT_TRUE(waitFor([] { return g_peer->haveDriver(); }, 20.0)) << "no navdata trigger from the driver";
  ASSERT_TRUE(waitFor([] { return g_peer->configs().size() >= 13; }, 15.0));
  const auto c = g_peer->configs();
  EXPECT_EQ(c[0], (std::pair<std::string, std::string>{"general:navdata_demo", "FALSE"}));
  EXPECT_NE(std::find(c.begin(), c.end(), std::make_pair(std::string("video:video_codec"), std::string("32"))),
            c.end());  // UVLC, set by the launch include for model:=1
  g_navdata.clear();
  ASSERT_TRUE(waitFor([] { return g_navdata.size() >= 20; }, 10.0));
  EXPECT_FLOAT_EQ(g_navdata.last()->battery_percent, 73.0f);
  EXPECT_EQ(g_navdata.last()->options_present & (1u << ardrone_protocol::kTagMagneto), 0u);
  EXPECT_EQ(g_mag.size(), 0u);  // no magnetometer on 1.0: /ardrone/mag is not published
  ASSERT_TRUE(waitFor([] { return lastLinkLevel() == diagnostic_msgs::DiagnosticStatus::OK; }, 10.0));
}

TEST(Model1, UvlcVideoDecodedOnTheBottomTopic)
{
  ASSERT_TRUE(waitFor([] { return g_peer->wakeups() >= 1; }, 10.0)) << "no UDP video wake-up byte";
  // The launch asks for the bottom camera: 176x144 rgb8 images with their camera_info, at about the
  // peer's 15 fps less the garbage quarter.
  ASSERT_TRUE(waitFor([] { return g_bottom.size() >= 5; }, 10.0)) << "no bottom image from the UVLC stream";
  g_bottom.clear();
  ros::WallDuration(2.0).sleep();
  const auto images = g_bottom.copy();
  EXPECT_GE(images.size(), 10u);
  EXPECT_LE(images.size(), 30u);
  for (const auto& m : images)
  {
    EXPECT_EQ(m.first->width, 176u);
    EXPECT_EQ(m.first->height, 144u);
    EXPECT_EQ(m.first->encoding, "rgb8");
    EXPECT_EQ(m.first->step, 176u * 3u);
  }
  ASSERT_FALSE(images.empty());
  // The test card's red channel is its column (x % 176): decoded within the codec's error.
  const sensor_msgs::Image& img = *images.back().first;
  EXPECT_NEAR(img.data[(10 * 176 + 100) * 3], 100, 6);
  EXPECT_NEAR(img.data[(100 * 176 + 20) * 3], 20, 6);
  EXPECT_GE(g_bottom_info.size(), 1u);
  EXPECT_EQ(g_front.size(), 0u);
  // The garbage datagrams are counted by reason in the video diagnostics.
  std::map<std::string, std::string> values;
  std::string message;
  ASSERT_TRUE(waitFor(
      [&]
      {
        for (const auto& d : g_diagnostics.copy())
        {
          values.clear();
          if (diagLevel(*d.first, "video", &message, &values) == diagnostic_msgs::DiagnosticStatus::OK &&
              values.count("UVLC: bad start code") && std::stoi(values["UVLC: bad start code"]) > 2 &&
              values.count("UVLC pictures") && std::stoi(values["UVLC pictures"]) > 10)
          {
            return true;
          }
        }
        return false;
      },
      10.0))
      << message;
  // A silent stream gets the wake-up byte again (the SDK re-sends it after a 1 s read timeout).
  const int before = g_peer->wakeups();
  g_peer->stream_udp_video = false;
  EXPECT_TRUE(waitFor([&] { return g_peer->wakeups() > before; }, 5.0));
  g_peer->stream_udp_video = true;
}

}  // namespace
}  // namespace ardrone_driver

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "driver_model1_rostest");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  ardrone_driver::g_nh = &nh;
  ardrone_driver::PeerConfig config;
  config.model = pnh.param<int>("model", config.model);
  config.navdata_port = static_cast<uint16_t>(pnh.param<int>("navdata_port", config.navdata_port));
  config.at_port = static_cast<uint16_t>(pnh.param<int>("at_port", config.at_port));
  config.video_port = static_cast<uint16_t>(pnh.param<int>("video_port", config.video_port));
  config.control_port = static_cast<uint16_t>(pnh.param<int>("control_port", config.control_port));
  ardrone_driver::FakeDronePeer peer(config);
  peer.start();
  ardrone_driver::g_peer = &peer;
  ardrone_driver::subscribeAll(nh);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  peer.stop();
  return result;
}
