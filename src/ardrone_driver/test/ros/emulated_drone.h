#ifndef ARDRONE_DRIVER_TEST_ROS_EMULATED_DRONE_H
#define ARDRONE_DRIVER_TEST_ROS_EMULATED_DRONE_H

// The drone of the driver's rostests: ardrone_emulator's Emulator in the test process, on the ports
// the .test file gives the driver, with its fault injection and what the tests look at.
#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "ardrone_emulator/emulator.h"
#include "ardrone_emulator/fault_injection.h"
#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/navdata.h"
#include "rostest_helpers.h"

namespace ardrone_driver
{
// The drone's model and ports (the .test file passes the same ones to its driver).
struct PeerConfig
{
  int model = 2;  // 1: an AR.Drone 1.0 (UVLC video over UDP, no magnetometer or barometer)
  uint16_t navdata_port = 47554;
  uint16_t at_port = 47556;
  uint16_t video_port = 47555;
  uint16_t control_port = 47559;
};

// Received AT command with its arrival time.
struct SeenCommand
{
  ardrone_protocol::AtCommand cmd;
  double time;
};

// The emulator with what the tests look at: every AT command on the wire (the emulator's AT tap),
// the configuration keys written, the send time of each navdata packet, the first video frame, and
// on a 1.0 the latest pictures composed for the UVLC stream (with its video faults).
class EmulatedDrone
{
public:
  explicit EmulatedDrone(const PeerConfig& config)
  {
    ardrone_sim::SimParams sim;
    sim.noise.enabled = false;
    sim.sensors.drone_model = config.model;
    auto world = std::make_shared<ardrone_sim::World>(
        ardrone_sim::loadWorld(std::string(ARDRONE_CONFIG_DIR) + "/worlds/gym.yaml"));
    ardrone_emulator::EmulatorParams e;
    e.navdata_port = config.navdata_port;
    e.at_port = config.at_port;
    e.video_port = config.video_port;
    e.control_port = config.control_port;
    e.drone_name = "rostest emulator";
    emulator_ = std::make_unique<ardrone_emulator::Emulator>(std::make_unique<ardrone_sim::Simulator>(sim, world), e);
    faults_ = std::make_unique<ardrone_emulator::NavdataFaults>(emulator_.get());
    faults_->setOverride([this](ardrone_protocol::NavdataPacket& p) { craft(p); });
    emulator_->setAtTap([this](const uint8_t* data, size_t size, double) { onAt(data, size); });
    if (config.model == 1)
    {
      video_faults_ = std::make_unique<ardrone_emulator::VideoFaults>(emulator_.get());
    }
    emulator_->setStreamCallback(
        [this, keep = config.model == 1](const ardrone_sim::CameraFrame&, const cv::Mat& picture)
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (first_video_send_ == 0.0)
          {
            first_video_send_ = wallNow();
          }
          if (keep)
          {
            pictures_.push_back(picture.clone());
            if (pictures_.size() > kPicturesKept)
            {
              pictures_.erase(pictures_.begin());
            }
          }
        });
  }

  void start()
  {
    emulator_->start();
  }
  void stop()
  {
    emulator_->stop();
  }
  // A restarted drone: bootstrap, sequence from 1, no known client.
  void reboot()
  {
    emulator_->rebootFirmware();
  }
  // Navdata stops while everything else goes on.
  void setNavdataPaused(bool paused)
  {
    faults_->setPaused(paused);
  }
  ardrone_emulator::NavdataFaults& faults()
  {
    return *faults_;
  }
  // AR.Drone 1.0 only: garbage datagrams and a pause of the UVLC stream.
  ardrone_emulator::VideoFaults& videoFaults()
  {
    return *video_faults_;
  }
  // AR.Drone 1.0: the latest pictures composed for the UVLC stream (rgb8), oldest first.
  std::vector<cv::Mat> composedPictures()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return pictures_;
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
    return static_cast<int>(emulator_->status().firmware.navdata_triggers);
  }
  // TCP video connections on a 2.0; on a 1.0, wake-up bytes received on the UDP video port.
  int videoConnections()
  {
    return static_cast<int>(emulator_->status().video_connections);
  }
  bool dumpSent()
  {
    return emulator_->status().config_dumps_sent > 0;
  }
  bool haveDriver()
  {
    return emulator_->status().navdata_client.has_value();
  }
  uint32_t sequence()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return sequence_;
  }
  // Wall time at which navdata `seq` was sent (0 if unknown); the sequence restarts after a reboot.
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
  // The drone is on the ground (flat trim is refused in flight).
  bool onTheGround()
  {
    return (emulator_->status().state & ardrone_protocol::kStateFlying) == 0;
  }

  // A valid packet marked battery 13 %, for the foreign sources.
  static std::vector<uint8_t> foreignPacket(uint32_t seq)
  {
    ardrone_protocol::NavdataPacket p;
    p.sequence = seq;
    p.demo = ardrone_protocol::NavdataDemo{};
    p.demo->battery_percent = 13;
    return ardrone_protocol::encodeNavdata(p);
  }

private:
  // Pins the values the tests check (the drone's conventions; docs/PROTOCOL.md §4.5); bootstrap
  // packets stay header-only.
  void craft(ardrone_protocol::NavdataPacket& p)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      sequence_ = p.sequence;
      send_times_[p.sequence] = wallNow();
    }
    if (p.hasState(ardrone_protocol::kStateNavdataBootstrap) || !p.demo)
    {
      return;
    }
    p.demo->ctrl_state = static_cast<uint32_t>(ardrone_protocol::kCtrlHovering) << 16;
    p.demo->battery_percent = 73;
    p.demo->theta_mdeg = 1000.0f;  // 1 deg nose up
    p.demo->phi_mdeg = -2000.0f;   // 2 deg left wing down
    p.demo->psi_mdeg = 90000.0f;   // 90 deg clockwise
    p.demo->altitude_mm = 812;
    p.demo->vx_mm_s = 500.0f;
    p.demo->vy_mm_s = -250.0f;  // to the left
    p.demo->vz_mm_s = 100.0f;   // down
    p.time = ardrone_protocol::NavdataTime{ardrone_protocol::droneTimeRaw(100.0 + p.sequence * 0.005)};
    if (p.raw_measures)
    {
      p.raw_measures->vbat_raw_mv = 12000;
      p.raw_measures->alt_temp_raw_mm = 800;
    }
    if (p.phys_measures)
    {
      p.phys_measures->phys_accs_mg = {0.0f, 0.0f, -1000.0f};
      p.phys_measures->phys_gyros_deg_s = {10.0f, 0.0f, -20.0f};
    }
    if (p.altitude)
    {
      p.altitude->altitude_raw_mm = 805;
    }
    if (p.magneto)
    {
      p.magneto->magneto_raw_mg = {200.0f, 100.0f, -300.0f};
    }
    if (p.pressure_raw)
    {
      p.pressure_raw->pressure_pa = 101325;
    }
  }

  void onAt(const uint8_t* data, size_t size)
  {
    const double t = wallNow();
    std::lock_guard<std::mutex> lock(mutex_);
    ++datagrams_;
    bool ref = false;
    bool pcmd = false;
    for (const ardrone_protocol::AtCommand& c : parser_.parse(data, size))
    {
      seen_.push_back({c, t});
      ref = ref || c.name == "REF";
      pcmd = pcmd || c.name == "PCMD";
      std::string key;
      std::string value;
      if (ardrone_protocol::decodeConfig(c, key, value))
      {
        configs_.emplace_back(key, value);
      }
    }
    if (!ref || !pcmd || size > ardrone_protocol::kMaxAtDatagramBytes)
    {
      keepalive_ok_ = false;
    }
  }

  std::unique_ptr<ardrone_emulator::Emulator> emulator_;
  static constexpr size_t kPicturesKept = 16;
  std::unique_ptr<ardrone_emulator::NavdataFaults> faults_;
  std::unique_ptr<ardrone_emulator::VideoFaults> video_faults_;
  std::mutex mutex_;
  ardrone_protocol::AtParser parser_;
  uint32_t sequence_ = 0;
  int datagrams_ = 0;
  bool keepalive_ok_ = true;
  double first_video_send_ = 0.0;
  std::vector<SeenCommand> seen_;
  std::vector<std::pair<std::string, std::string>> configs_;
  std::map<uint32_t, double> send_times_;
  std::vector<cv::Mat> pictures_;
};

// The AR.Drone 2.0 the driver node of driver.test flies, and the AR.Drone 1.0 its model1/ driver
// node flies, with that node's topics.
inline EmulatedDrone* g_peer = nullptr;
inline EmulatedDrone* g_peer1 = nullptr;
inline DriverTopics g_driver1;

inline std::string pcmdArgs(const ardrone_protocol::AtCommand& c)
{
  std::string s;
  for (const ardrone_protocol::AtArgument& a : c.args)
  {
    s += (s.empty() ? "" : ",") + a.text;
  }
  return s;
}

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_TEST_ROS_EMULATED_DRONE_H
