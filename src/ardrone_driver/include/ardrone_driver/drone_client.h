#ifndef ARDRONE_DRIVER_DRONE_CLIENT_H
#define ARDRONE_DRIVER_DRONE_CLIENT_H

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ardrone_driver/driver_params.h"
#include "ardrone_driver/drone_link.h"
#include "ardrone_driver/uvlc_video_link.h"
#include "ardrone_driver/video_decoder.h"
#include "ardrone_protocol/net.h"
#include "ardrone_protocol/pave.h"

namespace ardrone_driver
{
// printf-style formatting for notices.
std::string formatText(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// Something the client wants logged, already throttled (at most one per key every few seconds).
struct ClientNotice
{
  enum class Level
  {
    kDebug,
    kInfo,
    kWarn,
    kError
  };
  enum class Topic
  {
    kLink,
    kNavdata,
    kVideo,
    kConfig
  };
  Level level;
  Topic topic;
  std::string text;
};

// Video counters shown in diagnostics.
struct VideoCounters
{
  uint64_t bytes = 0;
  uint64_t frames = 0;
  uint64_t connects = 0;
  uint64_t unlabelled = 0;  // images before the video channel was acknowledged (dropped)
  uint64_t udp_datagrams = 0;
  std::array<uint64_t, static_cast<size_t>(ardrone_protocol::PaveError::kCount)> pave_errors{};
  std::array<uint64_t, static_cast<size_t>(VideoDecodeStatus::kCount)> decode{};
  uint64_t uvlc_pictures = 0;  // AR.Drone 1.0: UVLC pictures decoded
  std::array<uint64_t, static_cast<size_t>(UvlcError::kCount)> uvlc_errors{};
  bool connected = false;
};

// A consistent snapshot of the client for diagnostics and tests.
struct ClientStatus
{
  double now_s = 0.0;  // the client's monotonic clock (s since construction)
  LinkState state = LinkState::kWaiting;
  bool have_navdata = false;
  double navdata_age_s = -1.0;  // -1 before the first navdata
  bool hovering = true;
  int active_channel = -1;
  int requested_channel = -1;
  uint32_t drone_state = 0;
  uint32_t next_at_sequence = 0;
  ardrone_protocol::NavdataStats navdata;
  uint64_t config_acknowledged = 0;
  uint64_t config_failed = 0;
  uint64_t config_retries = 0;
  size_t config_pending = 0;
  bool config_busy = false;
  uint64_t at_datagrams = 0;
  uint64_t at_send_errors = 0;
  uint64_t foreign_datagrams = 0;  // navdata and 1.0 video datagrams from another endpoint
  uint64_t navdata_delivered = 0;  // packets handed to the navdata callback
  uint64_t images_delivered = 0;   // images handed to the image callback
  std::string firmware;            // from the configuration dump
  std::string drone_name;
  bool have_battery = false;
  float battery_percent = 0.0f;
  float battery_voltage = 0.0f;
  bool battery_low = false;
  VideoCounters video;
};

// The connection to one AR.Drone, ROS-free: the sockets, the threads and the reconnect policy around
// a DroneLink session. Threads (started by start()):
//  - navdata: receives on the navdata socket, drops datagrams from any endpoint but the drone's
//    navdata port, decodes through DroneLink, hands each accepted packet to `navdata`;
//  - AT: every at_period_s sends DroneLink::tick()'s commands (and the navdata trigger);
//  - video: AR.Drone 2.0 TCP PaVE + H.264 (reconnects after video_timeout_s of silence, a closed
//    stream or a lost link, and waits for an IDR after each reconnection); AR.Drone 1.0 UDP UVLC
//    (wake-up byte, re-sent on silence). Images go to `image` labelled by the acknowledged channel;
//    images before the drone acknowledged video:video_channel are counted and dropped;
//  - control (read_drone_config): reads the configuration dump on TCP control_port once the link
//    is connected, and again after each drone restart.
// The callbacks run on those threads and must be thread-safe; the command methods may be called
// from any thread.
class DroneClient
{
public:
  struct Callbacks
  {
    // The clock of the stamps (s), called at each arrival; default: the system clock.
    std::function<double()> wall_clock;
    std::function<void(const ardrone_protocol::NavdataPacket& packet, double arrival_s)> navdata;
    // image.arrival_s is the wall_clock time its last byte arrived. `active`: the large image of the
    // channel (the one ardrone/image_raw carries).
    std::function<void(DecodedImage& image, bool bottom, bool active)> image;
    std::function<void(const ClientNotice& notice)> notice;
  };

  // Validates params and binds the navdata and AT sockets (throws std::invalid_argument /
  // std::runtime_error).
  DroneClient(const DriverParams& params, Callbacks callbacks);
  ~DroneClient();
  DroneClient(const DroneClient&) = delete;
  DroneClient& operator=(const DroneClient&) = delete;

  void start();
  // Stops and joins the threads (idempotent).
  void stop();

  // The local ports (ephemeral ones resolved).
  uint16_t navdataLocalPort() const
  {
    return navdata_socket_.localPort();
  }
  uint16_t atLocalPort() const
  {
    return at_socket_.localPort();
  }

  // Commands, forwarded to the session on the next AT tick (see DroneLink).
  bool setVelocity(const ardrone_protocol::VelocityCommand& cmd);
  void takeoff();
  void land();
  void toggleEmergency();
  void toggleCamera();
  bool setVideoChannel(int channel);
  bool flatTrim();
  void setLedAnimation(int animation, float frequency_hz, int duration_s);
  bool setFlightAnimation(int animation, int duration_ms);

  ClientStatus status() const;
  const DriverParams& params() const
  {
    return params_;
  }

private:
  double monoNow() const;
  double wallNow() const;
  void notify(ClientNotice::Level level, ClientNotice::Topic topic, const std::string& text,
              const char* throttle_key = nullptr, double period_s = 5.0);
  void navdataLoop();
  void atLoop();
  void controlLoop();
  void videoTcpLoop();
  void videoUdpLoop();
  void handleFrame(const ardrone_protocol::PaveFrame& frame, VideoDecoder& decoder);
  void deliverImage(DecodedImage& image, bool bottom, bool active);
  void handleEvents(const std::vector<LinkEvent>& events);
  void trackBattery(const ardrone_protocol::NavdataPacket& p);
  LinkState linkState() const;
  int activeChannel() const;

  DriverParams params_;
  Callbacks callbacks_;
  std::chrono::steady_clock::time_point start_;
  ardrone_protocol::Endpoint navdata_ep_;
  ardrone_protocol::Endpoint at_ep_;
  ardrone_protocol::Endpoint video_ep_;
  ardrone_protocol::Endpoint control_ep_;
  ardrone_protocol::UdpSocket navdata_socket_;
  ardrone_protocol::UdpSocket at_socket_;

  mutable std::mutex mutex_;  // guards link_ and the status strings and battery
  DroneLink link_;
  std::string firmware_;
  std::string drone_name_;
  bool have_battery_ = false;
  float battery_percent_ = 0.0f;
  float battery_voltage_ = 0.0f;
  bool battery_low_ = false;

  mutable std::mutex video_mutex_;  // guards video_
  VideoCounters video_;

  std::mutex notice_mutex_;  // guards last_notice_
  std::map<std::string, double> last_notice_;

  std::atomic<bool> running_{false};
  std::atomic<bool> config_dump_wanted_{true};
  std::atomic<uint64_t> foreign_datagrams_{0};
  std::atomic<uint64_t> navdata_delivered_{0};
  std::atomic<uint64_t> images_delivered_{0};
  std::atomic<uint64_t> at_datagrams_{0};
  std::atomic<uint64_t> at_send_errors_{0};
  std::vector<std::thread> threads_;
};

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_DRONE_CLIENT_H
