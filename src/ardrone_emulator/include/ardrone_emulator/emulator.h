#ifndef ARDRONE_EMULATOR_EMULATOR_H
#define ARDRONE_EMULATOR_EMULATOR_H

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "ardrone_emulator/emulator_params.h"
#include "ardrone_emulator/firmware.h"
#include "ardrone_emulator/sockets.h"
#include "ardrone_emulator/video_stream.h"
#include "ardrone_protocol/uvlc_video_server.h"
#include "ardrone_sim/simulator.h"

namespace ardrone_emulator
{
// A snapshot of the emulator for diagnostics and tests.
struct EmulatorStatus
{
  bool running = false;
  bool link_up = true;
  FirmwareCounters firmware;
  std::string last_config_rejection;
  uint32_t state = 0;  // navdata state word
  bool bootstrap = true;
  bool demo = false;
  bool com_watchdog = true;
  bool com_lost = false;
  ardrone_sim::FlightState flight_state = ardrone_sim::FlightState::kLanded;
  int video_channel = 1;
  std::optional<ardrone_protocol::Endpoint> navdata_client;
  std::optional<ardrone_protocol::Endpoint> at_client;
  ardrone_protocol::PcmdArgs last_pcmd;
  uint32_t last_pcmd_sequence = 0;
  uint64_t at_parse_errors = 0;
  // Pacing of the simulation thread (wall clock).
  uint64_t steps = 0;
  uint64_t pacing_resets = 0;   // fell more than max_lag_s behind: pacing restarted
  double max_lateness_s = 0.0;  // worst step start after its due time
  uint64_t navdata_send_errors = 0;
  // Video (TCP 5555 on a 2.0; UDP 5555 on a 1.0, where a connection is a wake-up byte received and
  // every picture is intra).
  bool video_connected = false;
  uint64_t video_connections = 0;
  uint64_t video_frames_in = 0;       // camera frames delivered by the simulator
  uint64_t video_frames_sent = 0;     // PaVE frames written to the client
  uint64_t video_frames_skipped = 0;  // not streamed: no client, link down, codec_fps cap, queue full
  uint64_t video_idr_frames = 0;
  uint64_t video_bytes_sent = 0;
  uint64_t video_encode_errors = 0;
  double video_encode_ms_mean = 0.0;  // RGB -> PaVE, per frame
  double video_encode_ms_max = 0.0;
  double video_latency_ms_mean = 0.0;  // frame delivery by the simulator -> written to the socket
  // Control (TCP 5559).
  uint64_t control_connections = 0;
  uint64_t config_dumps_sent = 0;
};

// The fake AR.Drone 2.0 (or 1.0, drone_model 1) on the network: the Simulator at wall-clock rate behind DroneFirmware,
// with the drone's sockets (docs/PROTOCOL.md §1.1), bound on params.bind_ip:
//  - the drone thread: every 5 ms step of wall time, reads the AT (UDP) and navdata-port (UDP)
//    datagrams that arrived, steps the firmware and sends the navdata packet that is due; the
//    time between steps is spent waiting on both sockets, so a command is applied within 5 ms;
//  - the video thread (AR.Drone 1.0, drone_model 1: UDP video_port, UVLC pictures of the active
//    channel, 0..3 with the picture-in-picture modes, to the sender of the last wake-up byte;
//    docs/VIDEO_ARDRONE1.md); on a 2.0: accepts one client on TCP video_port, encodes the delivered frames of the
//    active camera (H264Encoder, the 640x360 stream picture) and writes them as PaVE frames; a new
//    client gets an IDR first; frames are skipped above video:codec_fps and when the client is
//    slower than the camera (latency before completeness, as the SDK's TCP stage);
//  - the control thread: accepts TCP control_port clients and sends the configuration dump each
//    AT*CTRL=4 asks for.
// setLinkUp(false) emulates a Wi-Fi outage: nothing is received (AT and triggers are dropped) or
// sent on any port while the drone itself keeps flying and its watchdogs run. rebootFirmware()
// emulates a drone that restarts (meant for one on the ground): the firmware starts over with the
// model's current values as its configuration, no known client, bootstrap navdata and sequence
// numbers from 1, as a client sees after a power cycle.
class Emulator
{
public:
  // Takes the simulator. Throws std::invalid_argument for bad params or a drone_model other than 1, 2.
  Emulator(std::unique_ptr<ardrone_sim::Simulator> sim, const EmulatorParams& params);
  ~Emulator();
  Emulator(const Emulator&) = delete;
  Emulator& operator=(const Emulator&) = delete;

  // Binds every port (throws std::runtime_error naming the port) and starts the threads.
  void start();
  // Stops the threads and closes the sockets (idempotent).
  void stop();

  void setLinkUp(bool up);
  void rebootFirmware();
  bool linkUp() const
  {
    return link_up_;
  }

  // Called by the drone thread after every step, with the lock released; must be quick (the ROS
  // node publishes the ground truth from it). Set before start().
  void setStepCallback(std::function<void(const ardrone_sim::DroneState& truth)> callback);
  // Called by the video thread with each camera frame and the stream picture made of it, before
  // it is encoded (tests compare decoded pictures with it): 640x360 on a 2.0; on a 1.0 the picture
  // of the channel (320x240 or 176x144, insets composed in). Set before start().
  void setStreamCallback(
      std::function<void(const ardrone_sim::CameraFrame& frame, const cv::Mat& stream_rgb)> callback);

  // Fault injection (fault_injection.h): called on the drone thread with every navdata datagram
  // before it is sent; it may rewrite it, or return false to drop it. Set before start().
  void setNavdataFilter(std::function<bool(std::vector<uint8_t>& datagram)> filter);
  // Fault injection for an AR.Drone 1.0 (drone_model 1): called on the video thread with every UVLC
  // datagram before it is sent; it may rewrite it, or return false to lose it (UvlcVideoServer::setFilter).
  // Unused on a 2.0. Set before start().
  void setVideoFilter(std::function<bool(std::vector<uint8_t>& datagram)> filter);
  // Called on the drone thread with every AT datagram received while the link is up (tests watch
  // the commands on the wire with it). Set before start().
  void setAtTap(std::function<void(const uint8_t* data, size_t size, double now_s)> tap);
  const EmulatorParams& params() const
  {
    return params_;
  }
  // 1 (AR.Drone 1.0) or 2, as the simulator's sensors.drone_model.
  int droneModel() const
  {
    return ardrone1_ ? 1 : 2;
  }

  // Bound ports (the actual ones when the parameters asked for 0).
  uint16_t navdataPort() const
  {
    return navdata_port_;
  }
  uint16_t atPort() const
  {
    return at_port_;
  }
  uint16_t videoPort() const
  {
    return video_port_;
  }
  uint16_t controlPort() const
  {
    return control_port_;
  }

  EmulatorStatus status() const;
  // Runs f(simulator, firmware) under the emulator's lock (between two steps).
  template <class F>
  void inspect(F&& f) const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    f(static_cast<const ardrone_sim::Simulator&>(*sim_), static_cast<const DroneFirmware&>(*firmware_));
  }

private:
  struct VideoJob
  {
    ardrone_sim::CameraFrame frame;
    double delivered_s = 0.0;  // wall clock (monotonic) when the simulator delivered it
    int codec_fps = 30;
    int bitrate_kbps = 2000;
    int video_channel = 0;  // video:video_channel when the frame was delivered
  };

  double monoNow() const;
  void droneLoop();
  void videoLoop();
  void uvlcVideoLoop();
  // The video threads' shared steps: publish whether a client is connected and wait up to 20 ms for
  // the next frame (false: none); count one frame sent (video_mutex_ held).
  bool nextVideoJob(bool client_connected, VideoJob* job);
  void countSentLocked(double encode_ms, double latency_ms, uint64_t bytes, bool idr);
  void controlLoop();
  void readUdp(double now_s);

  EmulatorParams params_;
  std::unique_ptr<ardrone_sim::Simulator> sim_;
  std::unique_ptr<DroneFirmware> firmware_;
  mutable std::mutex mutex_;  // guards sim_, firmware_ and the pacing figures

  UdpPort navdata_socket_;
  UdpPort at_socket_;
  TcpListener video_listener_;
  std::unique_ptr<ardrone_protocol::UvlcVideoServer> uvlc_server_;  // AR.Drone 1.0: UDP video
  bool ardrone1_ = false;
  TcpListener control_listener_;
  uint16_t navdata_port_ = 0;
  uint16_t at_port_ = 0;
  uint16_t video_port_ = 0;
  uint16_t control_port_ = 0;

  std::atomic<bool> running_{false};
  std::atomic<bool> link_up_{true};
  std::vector<std::thread> threads_;
  std::chrono::steady_clock::time_point start_time_;
  std::function<void(const ardrone_sim::DroneState&)> step_callback_;
  std::function<void(const ardrone_sim::CameraFrame&, const cv::Mat&)> stream_callback_;
  std::function<bool(std::vector<uint8_t>&)> navdata_filter_;
  std::function<bool(std::vector<uint8_t>&)> video_filter_;
  std::function<void(const uint8_t*, size_t, double)> at_tap_;

  uint64_t steps_ = 0;
  uint64_t pacing_resets_ = 0;
  double max_lateness_s_ = 0.0;
  uint64_t navdata_send_errors_ = 0;

  mutable std::mutex video_mutex_;  // guards the queue and the video figures
  std::condition_variable video_cv_;
  std::deque<VideoJob> video_queue_;
  EmulatorStatus video_status_;  // only the video fields are used

  mutable std::mutex control_mutex_;
  std::condition_variable control_cv_;
  std::vector<std::string> control_queue_;  // dumps to send
  uint64_t control_connections_ = 0;
  uint64_t config_dumps_sent_ = 0;
};

}  // namespace ardrone_emulator

#endif  // ARDRONE_EMULATOR_EMULATOR_H
