// DroneClient (the driver's sockets, threads and reconnect policy, no ROS) against the real
// Emulator over loopback sockets, in process, on ephemeral ports: the start-up handshake and the
// configuration dump, navdata and images handed to the callbacks, commands on the wire, a Wi-Fi
// outage and the reconnection, a drone reboot, and foreign datagrams. Waits are bounded, never
// timed: the machine may be loaded.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "ardrone_driver/drone_client.h"
#include "ardrone_emulator/emulator.h"
#include "ardrone_protocol/navdata.h"
#include "ardrone_protocol/net.h"

namespace ardrone_driver
{
namespace
{
using Clock = std::chrono::steady_clock;

bool waitFor(const std::function<bool()>& done, double timeout_s)
{
  const Clock::time_point end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  while (Clock::now() < end)
  {
    if (done())
    {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

double steadySeconds()
{
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

// What the callbacks received.
struct Received
{
  std::mutex mutex;
  std::vector<ardrone_protocol::NavdataPacket> navdata;
  std::vector<double> navdata_arrivals;
  int bottom_images = 0;
  int front_images = 0;
  uint32_t last_width = 0;
  uint32_t last_height = 0;
  std::vector<ClientNotice> notices;

  size_t navdataCount()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return navdata.size();
  }
  int bottomImages()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return bottom_images;
  }
  bool noticed(const std::string& text)
  {
    std::lock_guard<std::mutex> lock(mutex);
    return std::any_of(notices.begin(), notices.end(),
                       [&](const ClientNotice& n) { return n.text.find(text) != std::string::npos; });
  }
};

class DroneClientTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ardrone_sim::SimParams p;
    p.noise.enabled = false;
    auto world = std::make_shared<ardrone_sim::World>(
        ardrone_sim::loadWorld(std::string(ARDRONE_CONFIG_DIR) + "/worlds/gym.yaml"));
    ardrone_emulator::EmulatorParams e;
    e.navdata_port = 0;
    e.at_port = 0;
    e.video_port = 0;
    e.control_port = 0;
    emulator_ = std::make_unique<ardrone_emulator::Emulator>(std::make_unique<ardrone_sim::Simulator>(p, world), e);
    emulator_->start();

    DriverParams d;
    d.drone_ip = "127.0.0.1";
    d.local_ip = "127.0.0.1";
    d.navdata_port = emulator_->navdataPort();
    d.at_port = emulator_->atPort();
    d.video_port = emulator_->videoPort();
    d.control_port = emulator_->controlPort();
    d.link.model = 2;
    d.link.video_channel = 1;
    DroneClient::Callbacks c;
    // The stamps' clock is the caller's: here the steady clock shifted by 1000 s.
    c.wall_clock = [] { return 1000.0 + steadySeconds(); };
    t0_s_ = steadySeconds();
    c.navdata = [this](const ardrone_protocol::NavdataPacket& packet, double arrival_s)
    {
      std::lock_guard<std::mutex> lock(received_.mutex);
      received_.navdata.push_back(packet);
      received_.navdata_arrivals.push_back(arrival_s);
    };
    c.image = [this](DecodedImage& image, bool bottom, bool active)
    {
      std::lock_guard<std::mutex> lock(received_.mutex);
      EXPECT_TRUE(active);
      (bottom ? received_.bottom_images : received_.front_images)++;
      received_.last_width = image.width;
      received_.last_height = image.height;
    };
    c.notice = [this](const ClientNotice& n)
    {
      std::lock_guard<std::mutex> lock(received_.mutex);
      received_.notices.push_back(n);
    };
    client_ = std::make_unique<DroneClient>(d, std::move(c));
    client_->start();
  }

  void TearDown() override
  {
    client_->stop();
    emulator_->stop();
  }

  void waitConnected(double timeout_s = 20.0)
  {
    ASSERT_TRUE(waitFor([this] { return client_->status().state == LinkState::kConnected; }, timeout_s))
        << toString(client_->status().state);
  }

  double t0_s_ = 0.0;
  std::unique_ptr<ardrone_emulator::Emulator> emulator_;
  Received received_;
  std::unique_ptr<DroneClient> client_;
};

TEST_F(DroneClientTest, ConnectsConfiguresAndDeliversNavdataAndBottomImages)
{
  waitConnected();
  // The configuration dump on the control port names the emulated firmware.
  ASSERT_TRUE(waitFor([this] { return !client_->status().firmware.empty(); }, 10.0));
  ClientStatus s = client_->status();
  EXPECT_EQ(s.firmware, "2.4.8");
  EXPECT_EQ(s.drone_name, "ardrone_emulator");
  EXPECT_EQ(s.config_failed, 0u);
  EXPECT_GE(s.config_acknowledged, 13u);
  EXPECT_EQ(s.active_channel, 1);
  EXPECT_TRUE(s.have_battery);
  EXPECT_GT(s.battery_percent, 0.0f);
  EXPECT_TRUE(waitFor([this] { return received_.noticed("connected to 'ardrone_emulator'"); }, 5.0));
  // Full navdata (200 Hz mode): every packet in order, stamped by the injected clock.
  ASSERT_TRUE(waitFor([this] { return received_.navdataCount() >= 200; }, 10.0));
  {
    std::lock_guard<std::mutex> lock(received_.mutex);
    const ardrone_protocol::NavdataPacket& last = received_.navdata.back();
    EXPECT_TRUE(last.demo.has_value());
    EXPECT_TRUE(last.phys_measures.has_value());
    EXPECT_FALSE(last.hasState(ardrone_protocol::kStateNavdataBootstrap));
    for (size_t i = 1; i < received_.navdata.size(); ++i)
    {
      if (!received_.navdata[i].hasState(ardrone_protocol::kStateComWatchdog))
      {
        EXPECT_GT(received_.navdata[i].sequence, received_.navdata[i - 1].sequence);
      }
      EXPECT_GE(received_.navdata_arrivals[i], received_.navdata_arrivals[i - 1]);
    }
    EXPECT_GT(received_.navdata_arrivals.front(), 1000.0 + t0_s_);
    EXPECT_LT(received_.navdata_arrivals.back(), 1000.0 + steadySeconds());
  }
  // Images of the acknowledged channel, 640x360 as the 2.0 streams them, none labelled front.
  ASSERT_TRUE(waitFor([this] { return received_.bottomImages() >= 5; }, 20.0));
  s = client_->status();
  EXPECT_TRUE(s.video.connected);
  EXPECT_EQ(s.video.connects, 1u);
  EXPECT_GE(s.images_delivered, 5u);
  std::lock_guard<std::mutex> lock(received_.mutex);
  EXPECT_EQ(received_.front_images, 0);
  EXPECT_EQ(received_.last_width, 640u);
  EXPECT_EQ(received_.last_height, 360u);
  EXPECT_EQ(s.foreign_datagrams, 0u);
  EXPECT_EQ(s.at_send_errors, 0u);
}

TEST_F(DroneClientTest, CommandsReachTheDrone)
{
  waitConnected();
  EXPECT_TRUE(client_->status().hovering);
  client_->takeoff();
  ASSERT_TRUE(waitFor([this] { return emulator_->status().flight_state != ardrone_sim::FlightState::kLanded; }, 10.0));
  ardrone_protocol::VelocityCommand v;
  v.linear_x = 0.5;
  ASSERT_TRUE(client_->setVelocity(v));
  // pitch = -linear.x: the drone flies forward.
  ASSERT_TRUE(waitFor([this] { return emulator_->status().last_pcmd.pitch < -0.49f; }, 5.0));
  EXPECT_FALSE(client_->status().hovering);
  v.linear_x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(client_->setVelocity(v)) << "a NaN command is refused";
  ASSERT_TRUE(waitFor([this] { return emulator_->status().last_pcmd.flag == 0; }, 5.0)) << "and the drone hovers";
  // The front camera once the drone acknowledges the channel.
  ASSERT_TRUE(client_->setVideoChannel(0));
  EXPECT_FALSE(client_->setVideoChannel(2)) << "a 2.0 has two channels";
  ASSERT_TRUE(waitFor([this] { return client_->status().active_channel == 0; }, 10.0));
  EXPECT_EQ(emulator_->status().video_channel, 0);
  ASSERT_TRUE(waitFor(
      [this]
      {
        std::lock_guard<std::mutex> lock(received_.mutex);
        return received_.front_images >= 3;
      },
      20.0));
  client_->land();
  ASSERT_TRUE(waitFor([this] { return emulator_->status().flight_state == ardrone_sim::FlightState::kLanded; }, 20.0));
}

TEST_F(DroneClientTest, OutageIsLostThenReconnectedWithVideo)
{
  waitConnected();
  ASSERT_TRUE(waitFor([this] { return client_->status().video.connected; }, 20.0));
  const uint64_t connects = client_->status().video.connects;
  emulator_->setLinkUp(false);
  ASSERT_TRUE(waitFor([this] { return client_->status().state == LinkState::kLost; }, 10.0));
  // The notice follows on the next AT tick.
  EXPECT_TRUE(waitFor([this] { return received_.noticed("lost"); }, 5.0));
  // While lost the video connection is closed, and opened again once navdata is back.
  ASSERT_TRUE(waitFor([this] { return !client_->status().video.connected; }, 10.0));
  emulator_->setLinkUp(true);
  waitConnected();
  ASSERT_TRUE(waitFor([&] { return client_->status().video.connects > connects; }, 20.0));
  const int images = received_.bottomImages();
  ASSERT_TRUE(waitFor([&] { return received_.bottomImages() >= images + 3; }, 20.0));
}

TEST_F(DroneClientTest, RebootedDroneIsConfiguredAgainAndItsDumpReadAgain)
{
  waitConnected();
  ASSERT_TRUE(waitFor([this] { return emulator_->status().config_dumps_sent >= 1; }, 10.0));
  const uint64_t acked = client_->status().config_acknowledged;
  const uint64_t dumps = emulator_->status().config_dumps_sent;
  emulator_->rebootFirmware();
  ASSERT_TRUE(waitFor([&] { return client_->status().config_acknowledged >= acked + 13; }, 20.0));
  waitConnected();
  EXPECT_FALSE(emulator_->status().bootstrap);
  ASSERT_TRUE(waitFor([&] { return emulator_->status().config_dumps_sent > dumps; }, 10.0));
  EXPECT_TRUE(waitFor([this] { return received_.noticed("bootstrap mode again"); }, 5.0));
}

TEST_F(DroneClientTest, ForeignDatagramsAreCountedAndNeverDelivered)
{
  waitConnected();
  ardrone_protocol::UdpSocket other;
  other.bind("127.0.0.1", 0);
  ardrone_protocol::NavdataPacket p;
  p.sequence = 1000000;
  p.demo = ardrone_protocol::NavdataDemo{};
  p.demo->battery_percent = 13;
  const std::vector<uint8_t> bytes = ardrone_protocol::encodeNavdata(p);
  const ardrone_protocol::Endpoint to = ardrone_protocol::makeEndpoint("127.0.0.1", client_->navdataLocalPort());
  for (int i = 0; i < 20; ++i)
  {
    ASSERT_TRUE(other.sendTo(to, bytes.data(), bytes.size()));
  }
  ASSERT_TRUE(waitFor([this] { return client_->status().foreign_datagrams >= 20; }, 5.0));
  std::lock_guard<std::mutex> lock(received_.mutex);
  for (const ardrone_protocol::NavdataPacket& q : received_.navdata)
  {
    EXPECT_NE(q.sequence, 1000000u);
  }
}

}  // namespace
}  // namespace ardrone_driver
