// rostest of ardrone_driver_node against a loopback peer that plays an AR.Drone 2.0 on 127.0.0.1:
// navdata built by the core's encoder, AT commands read by the core's parser, the real pave.bin
// capture streamed over TCP, a configuration dump on the control port. The tests run in order
// (one driver process for all of them): handshake, topics, images, commands, services, foreign
// sources, link loss and reconnection, drone reboot.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <ardrone_msgs/CamSelect.h>
#include <ardrone_msgs/FlightAnim.h>
#include <ardrone_msgs/LedAnim.h>
#include <ardrone_msgs/Navdata.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Empty.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ardrone_driver/drone_link.h"
#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/navdata.h"
#include "ardrone_protocol/net.h"
#include "ardrone_protocol/pave.h"
#include "ardrone_protocol/uvlc_codec.h"

namespace ardrone_driver
{
namespace
{
using ardrone_protocol::UvlcEncoder;
// Peer ports (the .test file passes the same ones to the driver) and the model it plays.
struct PeerConfig
{
  int model = 2;
  uint16_t navdata_port = 47554;
  uint16_t at_port = 47556;
  uint16_t video_port = 47555;
  uint16_t control_port = 47559;
};
constexpr double kNavdataLatency = 0.01;
constexpr double kVideoLatency = 0.02;
constexpr double kDeg = M_PI / 180.0;

double wallNow()
{
  return ros::WallTime::now().toSec();
}

bool waitFor(const std::function<bool()>& done, double timeout_s)
{
  const double end = wallNow() + timeout_s;
  while (wallNow() < end)
  {
    if (done())
    {
      return true;
    }
    ros::WallDuration(0.01).sleep();
  }
  return done();
}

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
    if (config_.model == 2)
    {
      video_listen_ = listenTcp(config_.video_port);
    }
    else
    {
      video_udp_.bind("127.0.0.1", config_.video_port);
    }
    control_listen_ = listenTcp(config_.control_port);
    std::ifstream in(std::string(ARDRONE_DRIVER_TEST_DATA) + "/pave.bin", std::ios::binary);
    const std::vector<uint8_t> d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ardrone_protocol::PaveParser parser;
    parser.feed(d.data(), d.size());
    ardrone_protocol::PaveFrame f;
    while (parser.next(f))
    {
      frames_.push_back(f);
    }
    EXPECT_EQ(frames_.size(), 20u);
    threads_.emplace_back(&FakeDronePeer::navdataLoop, this);
    threads_.emplace_back(&FakeDronePeer::atLoop, this);
    if (config_.model == 2)
    {
      threads_.emplace_back(&FakeDronePeer::videoLoop, this);
    }
    else
    {
      threads_.emplace_back(&FakeDronePeer::videoUdpLoop, this);
    }
    threads_.emplace_back(&FakeDronePeer::controlLoop, this);
  }

  void stop()
  {
    running_ = false;
    for (std::thread& t : threads_)
    {
      t.join();
    }
    if (video_listen_ >= 0)
    {
      ::close(video_listen_);
    }
    ::close(control_listen_);
  }

  // A freshly booted drone: bootstrap, com watchdog, sequence from 1.
  void reboot()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_ = ardrone_protocol::kStateNavdataBootstrap | ardrone_protocol::kStateComWatchdog |
             ardrone_protocol::kStateVideo | ardrone_protocol::kStateVision;
    sequence_ = 0;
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
  int videoConnections()
  {
    return video_connections_;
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
  ardrone_protocol::Endpoint driverNavdata()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return driver_;
  }
  uint32_t sequence()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return sequence_;
  }
  // Wall time at which navdata `seq` was sent (0 if unknown).
  double sendTime(uint32_t seq)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = send_times_.find(seq);
    return it == send_times_.end() ? 0.0 : it->second;
  }
  double firstVideoSend()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return first_video_send_;
  }
  int atParseErrors()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<int>(parser_.totalErrors());
  }
  // Every AT datagram held a REF and a PCMD (the keep-alive) and fit 1024 bytes.
  bool everyDatagramKeepsAlive()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return keepalive_ok_;
  }
  int datagrams()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return datagrams_;
  }

  // A valid packet marked battery 13 %, from some other address.
  static std::vector<uint8_t> foreignPacket(uint32_t seq)
  {
    ardrone_protocol::NavdataPacket p;
    p.sequence = seq;
    p.demo = ardrone_protocol::NavdataDemo{};
    p.demo->battery_percent = 13;
    return ardrone_protocol::encodeNavdata(p);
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
        send_times_[sequence_] = wallNow();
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

  void videoLoop()
  {
    while (running_)
    {
      const int fd = acceptWithin(video_listen_, 0.1);
      if (fd < 0)
      {
        continue;
      }
      ++video_connections_;
      uint32_t frame_number = 1000;
      size_t i = 0;
      while (running_)
      {
        ardrone_protocol::PaveHeader h = frames_[i].header;
        h.frame_number = frame_number++;
        const std::vector<uint8_t> wire =
            ardrone_protocol::encodePaveFrame(h, frames_[i].payload.data(), frames_[i].payload.size());
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (first_video_send_ == 0.0)
          {
            first_video_send_ = wallNow();
          }
        }
        if (::send(fd, wire.data(), wire.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(wire.size()))
        {
          break;
        }
        // The driver closing its end shows as a readable socket with 0 bytes.
        pollfd p{fd, POLLIN, 0};
        char c = 0;
        if (::poll(&p, 1, 33) > 0 && ::recv(fd, &c, 1, MSG_DONTWAIT) <= 0)
        {
          break;
        }
        i = (i + 1 == frames_.size()) ? 3 : i + 1;  // loop from the first IDR on
      }
      ::close(fd);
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
  int video_listen_ = -1;
  int control_listen_ = -1;
  std::vector<ardrone_protocol::PaveFrame> frames_;
  std::vector<std::thread> threads_;
  std::atomic<bool> running_{true};
  std::atomic<int> video_connections_{0};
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
  double first_video_send_ = 0.0;
  std::vector<SeenCommand> seen_;
  std::vector<std::pair<std::string, std::string>> configs_;
  std::map<uint32_t, double> send_times_;
};

// The ROS side: every topic the driver publishes, recorded with its arrival time.
template <class M>
struct Recorder
{
  std::mutex mutex;
  std::vector<std::pair<typename M::ConstPtr, double>> msgs;
  ros::Subscriber sub;

  void subscribe(ros::NodeHandle& nh, const std::string& topic)
  {
    sub = nh.subscribe<M>(topic, 1000,
                          [this](const typename M::ConstPtr& m)
                          {
                            std::lock_guard<std::mutex> lock(mutex);
                            msgs.emplace_back(m, wallNow());
                          });
  }
  size_t size()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return msgs.size();
  }
  std::vector<std::pair<typename M::ConstPtr, double>> copy()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return msgs;
  }
  typename M::ConstPtr last()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return msgs.empty() ? typename M::ConstPtr() : msgs.back().first;
  }
  void clear()
  {
    std::lock_guard<std::mutex> lock(mutex);
    msgs.clear();
  }
};

FakeDronePeer* g_peer = nullptr;
ros::NodeHandle* g_nh = nullptr;
Recorder<ardrone_msgs::Navdata> g_navdata;
Recorder<sensor_msgs::Imu> g_imu;
Recorder<geometry_msgs::TwistWithCovarianceStamped> g_velocity;
Recorder<sensor_msgs::Range> g_sonar;
Recorder<sensor_msgs::MagneticField> g_mag;
Recorder<sensor_msgs::Image> g_bottom;
Recorder<sensor_msgs::CameraInfo> g_bottom_info;
Recorder<sensor_msgs::Image> g_front;
Recorder<sensor_msgs::CameraInfo> g_front_info;
Recorder<diagnostic_msgs::DiagnosticArray> g_diagnostics;

// Level and message of the driver's diagnostic task `task` in one DiagnosticArray, or -1.
int diagLevel(const diagnostic_msgs::DiagnosticArray& a, const std::string& task, std::string* message = nullptr,
              std::map<std::string, std::string>* values = nullptr)
{
  for (const diagnostic_msgs::DiagnosticStatus& s : a.status)
  {
    const std::string suffix = ": " + task;
    if (s.name.size() >= suffix.size() && s.name.compare(s.name.size() - suffix.size(), suffix.size(), suffix) == 0)
    {
      if (message)
      {
        *message = s.message;
      }
      if (values)
      {
        for (const auto& kv : s.values)
        {
          (*values)[kv.key] = kv.value;
        }
      }
      return s.level;
    }
  }
  return -1;
}

int lastLinkLevel(std::string* message = nullptr, std::map<std::string, std::string>* values = nullptr)
{
  const auto all = g_diagnostics.copy();
  for (auto it = all.rbegin(); it != all.rend(); ++it)
  {
    const int level = diagLevel(*it->first, "link", message, values);
    if (level >= 0)
    {
      return level;
    }
  }
  return -1;
}

std::string pcmdArgs(const ardrone_protocol::AtCommand& c)
{
  std::string s;
  for (const ardrone_protocol::AtArgument& a : c.args)
  {
    s += (s.empty() ? "" : ",") + a.text;
  }
  return s;
}

void publishFor(ros::Publisher& pub, const geometry_msgs::Twist& t, double seconds)
{
  const double end = wallNow() + seconds;
  while (wallNow() < end)
  {
    pub.publish(t);
    ros::WallDuration(0.05).sleep();
  }
}

TEST(Driver, A_HandshakeBootstrapToFullMode)
{
  ASSERT_TRUE(waitFor([] { return g_peer->haveDriver(); }, 20.0)) << "no navdata trigger from the driver";
  EXPECT_GE(g_peer->triggers(), 1);
  // The whole startup configuration, one key at a time, acknowledged.
  ASSERT_TRUE(waitFor([] { return g_peer->configs().size() >= 13; }, 15.0));
  const auto c = g_peer->configs();
  EXPECT_EQ(c[0], (std::pair<std::string, std::string>{"general:navdata_demo", "FALSE"}));
  const auto pos = [&](const std::string& key)
  { return std::find_if(c.begin(), c.end(), [&](const auto& kv) { return kv.first == key; }) - c.begin(); };
  EXPECT_LT(pos("custom:session_id"), pos("control:outdoor"));
  EXPECT_LT(pos("control:outdoor"), pos("control:euler_angle_max"));
  EXPECT_LT(pos("control:euler_angle_max"), pos("control:control_vz_max"));
  EXPECT_LT(pos("control:control_yaw"), pos("control:altitude_max"));
  EXPECT_LT(pos("video:video_channel"), pos("video:video_codec"));
  EXPECT_EQ(c[pos("video:video_channel")].second, "1");  // camera:=bottom
  EXPECT_EQ(c[pos("video:video_codec")].second, "129");
  // Each CONFIG was answered by AT*CTRL=5 (ACK handshake) before the next one.
  EXPECT_TRUE(waitFor([&] { return g_peer->commands("CTRL").size() >= c.size(); }, 5.0));
  EXPECT_EQ(g_peer->commands("CONFIG_IDS").size(), c.size() - 1);
  // Link diagnostics report connected, with the firmware from the configuration dump.
  std::map<std::string, std::string> values;
  ASSERT_TRUE(waitFor(
      [&]
      {
        values.clear();
        return lastLinkLevel(nullptr, &values) == diagnostic_msgs::DiagnosticStatus::OK &&
               values["firmware"] == "2.4.8";
      },
      10.0));
  EXPECT_TRUE(g_peer->dumpSent());
  EXPECT_EQ(values["name"], "loopback peer");
  EXPECT_EQ(values["active camera"], "bottom");
  EXPECT_EQ(g_peer->atParseErrors(), 0);
}

TEST(Driver, B_NavdataTopicsValuesAndStamps)
{
  g_navdata.clear();
  ASSERT_TRUE(waitFor([] { return g_navdata.size() >= 50 && g_imu.size() > 0 && g_mag.size() > 0; }, 10.0));
  const auto msgs = g_navdata.copy();
  uint32_t last_seq = 0;
  for (const auto& m : msgs)
  {
    const ardrone_msgs::Navdata& n = *m.first;
    EXPECT_GT(n.sequence, last_seq);  // never out of order, never repeated
    last_seq = n.sequence;
    // Stamp = arrival - navdata_latency_s: after the peer sent it, before the test received it.
    const double sent = g_peer->sendTime(n.sequence);
    ASSERT_GT(sent, 0.0);
    EXPECT_GE(n.header.stamp.toSec() + kNavdataLatency, sent - 1e-4) << n.sequence;
    EXPECT_LE(n.header.stamp.toSec() + kNavdataLatency, m.second + 1e-4) << n.sequence;
  }
  const ardrone_msgs::Navdata& n = *msgs.back().first;
  EXPECT_EQ(n.header.frame_id, "base_link");
  EXPECT_FLOAT_EQ(n.battery_percent, 73.0f);
  EXPECT_NEAR(n.battery_voltage, 12.0, 1e-6);
  EXPECT_EQ(n.ctrl_state_major, ardrone_msgs::Navdata::CTRL_HOVERING);
  EXPECT_NEAR(n.roll, -2.0 * kDeg, 1e-6);
  EXPECT_NEAR(n.pitch, -1.0 * kDeg, 1e-6);
  EXPECT_NEAR(n.yaw, -90.0 * kDeg, 1e-6);
  EXPECT_NEAR(n.altitude, 0.812, 1e-6);
  EXPECT_NEAR(n.velocity.x, 0.5, 1e-6);
  EXPECT_NEAR(n.velocity.y, 0.25, 1e-6);
  EXPECT_NEAR(n.velocity.z, -0.1, 1e-6);
  EXPECT_NEAR(n.drone_time, 100.0 + n.sequence * 0.005, 2e-6);
  EXPECT_FALSE(n.navdata_bootstrap);
  EXPECT_FLOAT_EQ(n.pressure, 101325.0f);

  const sensor_msgs::Imu& imu = *g_imu.last();
  EXPECT_EQ(imu.header.frame_id, "base_link");
  EXPECT_NEAR(imu.linear_acceleration.z, 9.80665, 1e-5);
  EXPECT_NEAR(imu.angular_velocity.x, 10.0 * kDeg, 1e-6);
  EXPECT_NEAR(imu.angular_velocity.z, 20.0 * kDeg, 1e-6);
  // yaw -90 deg (drone psi +90 clockwise) dominates the quaternion.
  EXPECT_NEAR(std::atan2(2 * (imu.orientation.w * imu.orientation.z + imu.orientation.x * imu.orientation.y),
                         1 - 2 * (imu.orientation.y * imu.orientation.y + imu.orientation.z * imu.orientation.z)),
              -M_PI / 2, 1e-6);
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[8], 0.1 * 0.1);  // config/driver.yaml yaw sigma
  const auto& v = *g_velocity.last();
  EXPECT_NEAR(v.twist.twist.linear.x, 0.5, 1e-6);
  EXPECT_NEAR(v.twist.twist.linear.y, 0.25, 1e-6);
  EXPECT_DOUBLE_EQ(v.twist.covariance[0], 0.01);
  // Each echo once: at most config/driver.yaml's sonar_rate_hz (25 Hz) while navdata runs at 200 Hz.
  g_navdata.clear();
  g_sonar.clear();
  ASSERT_TRUE(waitFor([] { return g_navdata.size() >= 200; }, 10.0));
  const auto sonar = g_sonar.copy();
  ASSERT_GE(sonar.size(), 2u);
  for (size_t i = 1; i < sonar.size(); ++i)
  {
    EXPECT_GE((sonar[i].first->header.stamp - sonar[i - 1].first->header.stamp).toSec(), 0.98 / 25.0);
  }
  EXPECT_LE(sonar.size(), g_navdata.size() / 6);
  const auto& r = *g_sonar.last();
  EXPECT_EQ(r.header.frame_id, "sonar_link");
  EXPECT_NEAR(r.range, 0.805, 1e-6);
  EXPECT_EQ(r.radiation_type, sensor_msgs::Range::ULTRASOUND);
  EXPECT_NEAR(r.field_of_view, 0.45, 1e-6);
  const auto& mag = *g_mag.last();
  EXPECT_NEAR(mag.magnetic_field.x, 2e-5, 1e-12);
  EXPECT_NEAR(mag.magnetic_field.y, -1e-5, 1e-12);
  EXPECT_NEAR(mag.magnetic_field.z, 3e-5, 1e-12);
}

TEST(Driver, C_ImagesCameraInfoAndTf)
{
  ASSERT_TRUE(waitFor([] { return g_bottom.size() >= 10 && g_bottom_info.size() >= 10; }, 15.0));
  EXPECT_EQ(g_front.size(), 0u);  // video_channel 1: nothing is labelled front
  const auto images = g_bottom.copy();
  for (const auto& m : images)
  {
    const sensor_msgs::Image& img = *m.first;
    EXPECT_EQ(img.width, 640u);
    EXPECT_EQ(img.height, 360u);
    EXPECT_EQ(img.encoding, "rgb8");
    EXPECT_EQ(img.step, 1920u);
    EXPECT_EQ(img.data.size(), 640u * 360 * 3);
    EXPECT_EQ(img.header.frame_id, "bottom_camera");
    EXPECT_GE(img.header.stamp.toSec() + kVideoLatency, g_peer->firstVideoSend() - 1e-4);
    EXPECT_LE(img.header.stamp.toSec() + kVideoLatency, m.second + 1e-4);
  }
  const sensor_msgs::CameraInfo& info = *g_bottom_info.last();
  EXPECT_EQ(info.header.frame_id, "bottom_camera");
  EXPECT_EQ(info.width, 640u);
  EXPECT_EQ(info.height, 360u);
  EXPECT_DOUBLE_EQ(info.K[0], 700.5);  // config/camera_info/ardrone2_bottom.yaml
  EXPECT_DOUBLE_EQ(info.K[5], 218.7);
  // camera_info carries its image's stamp.
  bool matched = false;
  for (const auto& i : g_bottom_info.copy())
  {
    matched = matched || i.first->header.stamp == images.back().first->header.stamp;
  }
  EXPECT_TRUE(matched);

  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  geometry_msgs::TransformStamped t;
  ASSERT_NO_THROW(t = buffer.lookupTransform("base_link", "bottom_camera", ros::Time(0), ros::Duration(5.0)));
  EXPECT_NEAR(t.transform.translation.z, -0.03, 1e-9);  // config/frames.yaml
  EXPECT_NEAR(t.transform.rotation.x, 0.7071067811865476, 1e-9);
  EXPECT_NEAR(t.transform.rotation.y, -0.7071067811865476, 1e-9);
  ASSERT_NO_THROW(t = buffer.lookupTransform("base_link", "front_camera", ros::Time(0), ros::Duration(5.0)));
  EXPECT_NEAR(t.transform.translation.x, 0.21, 1e-9);
  ASSERT_NO_THROW(t = buffer.lookupTransform("base_link", "sonar_link", ros::Time(0), ros::Duration(5.0)));
  EXPECT_NEAR(t.transform.rotation.w, 0.7071067811865476, 1e-9);

  // Toggle to the front camera: images switch topic once the drone has acknowledged.
  ros::ServiceClient toggle = g_nh->serviceClient<std_srvs::Empty>("ardrone/togglecam");
  std_srvs::Empty e;
  ASSERT_TRUE(toggle.call(e));
  ASSERT_TRUE(waitFor([] { return g_front.size() >= 3; }, 10.0));
  EXPECT_EQ(g_front.last()->header.frame_id, "front_camera");
  ASSERT_TRUE(waitFor([] { return g_front_info.size() >= 1; }, 5.0));
  EXPECT_DOUBLE_EQ(g_front_info.last()->K[0], 569.9);  // ardrone2_front.yaml
  const auto c = g_peer->configs();
  EXPECT_EQ(c.back(), (std::pair<std::string, std::string>{"video:video_channel", "0"}));
}

TEST(Driver, D_CmdVelToPcmdHoverAndCommands)
{
  ros::Publisher cmd = g_nh->advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ASSERT_TRUE(waitFor([&] { return cmd.getNumSubscribers() > 0; }, 5.0));
  geometry_msgs::Twist t;
  t.linear.x = 0.5;
  t.linear.y = -0.25;
  t.angular.z = 1.0;
  const double start = wallNow();
  publishFor(cmd, t, 0.5);
  const double stopped = wallNow();
  // roll = -linear.y = 0.25, pitch = -linear.x = -0.5, gaz 0, yaw = -angular.z = -1 (as float bits).
  const std::string motion = "1,1048576000,-1090519040,0,-1082130432";
  const auto during = g_peer->commands("PCMD", start);
  size_t moving = 0;
  for (const SeenCommand& s : during)
  {
    moving += pcmdArgs(s.cmd) == motion ? 1 : 0;
  }
  EXPECT_GT(moving, 5u);
  // No cmd_vel for cmd_vel_timeout_s (0.5 s) -> hover.
  ros::WallDuration(1.0).sleep();
  const auto after = g_peer->commands("PCMD", stopped + 0.75);
  ASSERT_FALSE(after.empty());
  for (const SeenCommand& s : after)
  {
    EXPECT_EQ(pcmdArgs(s.cmd), "0,0,0,0,0");
  }
  // The hover rule: an all-zero Twist hovers at once; a non-zero angular.x means zero tilt, no hover.
  geometry_msgs::Twist zero;
  zero.angular.x = 1.0;
  const double t2 = wallNow();
  publishFor(cmd, zero, 0.3);
  bool no_hover = false;
  for (const SeenCommand& s : g_peer->commands("PCMD", t2))
  {
    no_hover = no_hover || pcmdArgs(s.cmd) == "1,0,0,0,0";
  }
  EXPECT_TRUE(no_hover);
  const double t3 = wallNow();
  publishFor(cmd, geometry_msgs::Twist(), 0.3);
  const auto hovering = g_peer->commands("PCMD", t3 + 0.1);
  ASSERT_FALSE(hovering.empty());
  EXPECT_EQ(pcmdArgs(hovering.back().cmd), "0,0,0,0,0");

  // Take off, land, emergency toggle: the REF words of docs/PROTOCOL.md §2.2.
  ros::Publisher takeoff = g_nh->advertise<std_msgs::Empty>("ardrone/takeoff", 1, true);
  ros::Publisher land = g_nh->advertise<std_msgs::Empty>("ardrone/land", 1, true);
  ros::Publisher reset = g_nh->advertise<std_msgs::Empty>("ardrone/reset", 1, true);
  const auto refSince = [](double since, const std::string& value)
  {
    for (const SeenCommand& s : g_peer->commands("REF", since))
    {
      if (s.cmd.args[0].text == value)
      {
        return true;
      }
    }
    return false;
  };
  const double t4 = wallNow();
  takeoff.publish(std_msgs::Empty());
  EXPECT_TRUE(waitFor([&] { return refSince(t4, "290718208"); }, 5.0));
  const double t5 = wallNow();
  land.publish(std_msgs::Empty());
  EXPECT_TRUE(waitFor([&] { return refSince(t5, "290717696"); }, 5.0));
  const double t6 = wallNow();
  reset.publish(std_msgs::Empty());
  EXPECT_TRUE(waitFor([&] { return refSince(t6, "290717952"); }, 5.0));
  // The keep-alive: every datagram carried REF and PCMD, within 1024 bytes.
  EXPECT_TRUE(g_peer->everyDatagramKeepsAlive());
  EXPECT_GT(g_peer->datagrams(), 20);
}

TEST(Driver, E_ServicesOnTheWire)
{
  ros::ServiceClient led = g_nh->serviceClient<ardrone_msgs::LedAnim>("ardrone/setledanimation");
  ros::ServiceClient anim = g_nh->serviceClient<ardrone_msgs::FlightAnim>("ardrone/setflightanimation");
  ros::ServiceClient trim = g_nh->serviceClient<std_srvs::Empty>("ardrone/flattrim");
  ros::ServiceClient channel = g_nh->serviceClient<ardrone_msgs::CamSelect>("ardrone/setcamchannel");
  ardrone_msgs::LedAnim l;
  l.request.type = 11;  // LEFT_GREEN_RIGHT_RED -> SDK id 18
  l.request.freq = 2.0f;
  l.request.duration = 3;
  ASSERT_TRUE(led.call(l));
  EXPECT_TRUE(l.response.result);
  ASSERT_TRUE(waitFor([] { return !g_peer->commands("LED").empty(); }, 5.0));
  EXPECT_EQ(pcmdArgs(g_peer->commands("LED").back().cmd), "18,1073741824,3");

  std_srvs::Empty e;
  ASSERT_TRUE(trim.call(e));
  ASSERT_TRUE(waitFor([] { return !g_peer->commands("FTRIM").empty(); }, 5.0));

  ardrone_msgs::FlightAnim a;
  a.request.type = 16;  // FLIP_AHEAD, default duration 15 ms
  a.request.duration = 0;
  ASSERT_TRUE(anim.call(a));
  EXPECT_TRUE(a.response.result);
  ASSERT_TRUE(waitFor(
      []
      {
        const auto c = g_peer->configs();
        return std::find(c.begin(), c.end(),
                         std::make_pair(std::string("control:flight_anim"), std::string("16,15"))) != c.end();
      },
      5.0));
  a.request.type = 25;
  ASSERT_TRUE(anim.call(a));
  EXPECT_FALSE(a.response.result);

  ardrone_msgs::CamSelect s;
  s.request.channel = 1;
  ASSERT_TRUE(channel.call(s));
  EXPECT_TRUE(s.response.result);
  ASSERT_TRUE(waitFor(
      []
      {
        const auto c = g_peer->configs();
        return c.back() == std::make_pair(std::string("video:video_channel"), std::string("1"));
      },
      5.0));
  g_bottom.clear();
  ASSERT_TRUE(waitFor([] { return g_bottom.size() >= 3; }, 10.0));
}

TEST(Driver, F_ForeignSourcesIgnored)
{
  // The same packets from another port and from another address: never published.
  ardrone_protocol::UdpSocket other_port;
  other_port.bind("127.0.0.1", 0);
  ardrone_protocol::UdpSocket other_addr;
  other_addr.bind("127.0.0.2", PeerConfig{}.navdata_port);
  const ardrone_protocol::Endpoint driver = g_peer->driverNavdata();
  g_navdata.clear();
  for (int i = 0; i < 50; ++i)
  {
    const std::vector<uint8_t> p = FakeDronePeer::foreignPacket(g_peer->sequence() + 100000 + i);
    EXPECT_TRUE(other_port.sendTo(driver, p.data(), p.size()));
    EXPECT_TRUE(other_addr.sendTo(driver, p.data(), p.size()));
    ros::WallDuration(0.01).sleep();
  }
  ros::WallDuration(0.3).sleep();
  const auto msgs = g_navdata.copy();
  ASSERT_GT(msgs.size(), 20u);  // the drone's own navdata kept flowing
  for (const auto& m : msgs)
  {
    EXPECT_FLOAT_EQ(m.first->battery_percent, 73.0f);
  }
  std::map<std::string, std::string> values;
  ASSERT_TRUE(waitFor(
      [&]
      {
        values.clear();
        lastLinkLevel(nullptr, &values);
        return values.count("foreign datagrams ignored") && std::stoi(values["foreign datagrams ignored"]) >= 100;
      },
      5.0));
}

TEST(Driver, G_LinkLostDiagnosticsAndReconnect)
{
  ros::Publisher cmd = g_nh->advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ASSERT_TRUE(waitFor([&] { return cmd.getNumSubscribers() > 0; }, 5.0));
  ASSERT_EQ(lastLinkLevel(), diagnostic_msgs::DiagnosticStatus::OK);
  const int connections = g_peer->videoConnections();
  const int triggers = g_peer->triggers();
  g_diagnostics.clear();
  g_peer->send_navdata = false;
  const double stopped = wallNow();
  // Diagnostics say ERROR within 1 s.
  double error_at = 0.0;
  ASSERT_TRUE(waitFor(
      [&]
      {
        for (const auto& d : g_diagnostics.copy())
        {
          if (diagLevel(*d.first, "link") == diagnostic_msgs::DiagnosticStatus::ERROR)
          {
            error_at = d.second;
            return true;
          }
        }
        return false;
      },
      3.0));
  EXPECT_LE(error_at - stopped, 1.0);
  std::string message;
  lastLinkLevel(&message);
  EXPECT_NE(message.find("lost"), std::string::npos) << message;
  // While lost the driver keeps re-sending the navdata trigger and drops the video connection.
  ros::WallDuration(0.8).sleep();
  EXPECT_GE(g_peer->triggers() - triggers, 2);
  // A motion command sent during the loss must not be replayed when the link returns.
  geometry_msgs::Twist t;
  t.linear.x = 0.3;
  cmd.publish(t);
  ros::WallDuration(0.1).sleep();
  const double resumed = wallNow();
  g_peer->send_navdata = true;
  ASSERT_TRUE(waitFor([] { return lastLinkLevel() == diagnostic_msgs::DiagnosticStatus::OK; }, 5.0));
  ros::WallDuration(0.3).sleep();
  const auto after = g_peer->commands("PCMD", resumed + 0.05);
  ASSERT_FALSE(after.empty());
  for (const SeenCommand& s : after)
  {
    EXPECT_EQ(pcmdArgs(s.cmd), "0,0,0,0,0") << "stale motion command sent after the reconnection";
  }
  // A fresh command moves again.
  const double fresh = wallNow();
  publishFor(cmd, t, 0.3);
  bool moved = false;
  for (const SeenCommand& s : g_peer->commands("PCMD", fresh))
  {
    moved = moved || pcmdArgs(s.cmd) == "1,0," + std::to_string(ardrone_protocol::floatAsInt32(-0.3f)) + ",0,0";
  }
  EXPECT_TRUE(moved);
  // The video stream was reconnected and images flow again.
  ASSERT_TRUE(waitFor([&] { return g_peer->videoConnections() > connections; }, 10.0));
  g_bottom.clear();
  ASSERT_TRUE(waitFor([] { return g_bottom.size() >= 3; }, 10.0));
}

TEST(Driver, H_DroneRebootReconfigures)
{
  const auto count = []
  {
    const auto c = g_peer->configs();
    return std::count_if(c.begin(), c.end(), [](const auto& kv) { return kv.first == "general:navdata_demo"; });
  };
  const auto before = count();
  g_navdata.clear();
  g_peer->reboot();
  ASSERT_TRUE(waitFor([&] { return count() > before; }, 10.0));
  // Bootstrap packets (header only) were published as such, then full navdata again. (Packets
  // sent before the reboot may still arrive first.)
  const auto firstBootstrap = [](const std::vector<std::pair<ardrone_msgs::Navdata::ConstPtr, double>>& m)
  { return std::find_if(m.begin(), m.end(), [](const auto& x) { return x.first->navdata_bootstrap; }); };
  ASSERT_TRUE(waitFor(
      [&]
      {
        const auto m = g_navdata.copy();
        const auto b = firstBootstrap(m);
        return b != m.end() && !m.back().first->navdata_bootstrap;
      },
      10.0));
  const auto msgs = g_navdata.copy();
  const auto b = firstBootstrap(msgs);
  EXPECT_EQ(b->first->sequence, 1u);  // the restarted counter was accepted
  EXPECT_EQ(b->first->options_present, 0u);
  EXPECT_FLOAT_EQ(msgs.back().first->battery_percent, 73.0f);
  ASSERT_TRUE(waitFor([] { return lastLinkLevel() == diagnostic_msgs::DiagnosticStatus::OK; }, 15.0));
}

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
  ros::init(argc, argv, "driver_rostest");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  ardrone_driver::g_nh = &nh;
  ardrone_driver::PeerConfig config;
  config.model = pnh.param<int>("model", config.model);
  config.navdata_port = static_cast<uint16_t>(pnh.param<int>("navdata_port", config.navdata_port));
  config.at_port = static_cast<uint16_t>(pnh.param<int>("at_port", config.at_port));
  config.video_port = static_cast<uint16_t>(pnh.param<int>("video_port", config.video_port));
  config.control_port = static_cast<uint16_t>(pnh.param<int>("control_port", config.control_port));
  // One driver per .test file: the AR.Drone 2.0 suite or the 1.0 one.
  testing::GTEST_FLAG(filter) = config.model == 1 ? "Model1.*" : "Driver.*";
  ardrone_driver::FakeDronePeer peer(config);
  peer.start();
  ardrone_driver::g_peer = &peer;
  ardrone_driver::g_navdata.subscribe(nh, "ardrone/navdata");
  ardrone_driver::g_imu.subscribe(nh, "ardrone/imu");
  ardrone_driver::g_velocity.subscribe(nh, "ardrone/velocity");
  ardrone_driver::g_sonar.subscribe(nh, "ardrone/sonar");
  ardrone_driver::g_mag.subscribe(nh, "ardrone/mag");
  ardrone_driver::g_bottom.subscribe(nh, "ardrone/bottom/image_raw");
  ardrone_driver::g_bottom_info.subscribe(nh, "ardrone/bottom/camera_info");
  ardrone_driver::g_front.subscribe(nh, "ardrone/front/image_raw");
  ardrone_driver::g_front_info.subscribe(nh, "ardrone/front/camera_info");
  ardrone_driver::g_diagnostics.subscribe(nh, "/diagnostics");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  peer.stop();
  return result;
}
