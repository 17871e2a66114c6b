#ifndef ARDRONE_DRIVER_DRONE_LINK_H
#define ARDRONE_DRIVER_DRONE_LINK_H

#include <cstdint>
#include <string>
#include <vector>

#include "ardrone_driver/config_handshake.h"
#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/config_keys.h"
#include "ardrone_protocol/navdata.h"

namespace ardrone_driver
{
// Link state as the diagnostics report it.
enum class LinkState
{
  kWaiting,      // no navdata received yet
  kBootstrap,    // navdata in bootstrap mode, configuration not yet acknowledged
  kConfiguring,  // configuration entries still in flight
  kConnected,    // navdata flowing, configuration done
  kLost,         // no navdata for link_lost_timeout_s
};
const char* toString(LinkState state);

// Something the ROS layer should log or act on.
struct LinkEvent
{
  enum class Type
  {
    kLinkUp,          // first navdata, or navdata again after a loss
    kLinkLost,        // no navdata for link_lost_timeout_s: hovering, re-triggering
    kDroneRestarted,  // navdata back in bootstrap mode: configuration sent again
    kConfigAcked,
    kConfigFailed,
    kCmdVelTimeout,  // no cmd_vel for cmd_vel_timeout_s: hover
    kVideoChannelChanged,
  };
  Type type;
  std::string detail;
};

// One AR.Drone session: the protocol logic between the sockets and the ROS topics, on explicit
// time (seconds of a monotonic clock) so it runs under fake time in tests. Not thread-safe.
//  - bootstrap: on the first navdata it queues general:navdata_demo (full 200 Hz mode by default),
//    the multiconfig ids and the drone configuration (outdoor first), all through ConfigHandshake;
//  - keep-alive: tick() returns REF + PCMD every tick, COMWDG while the drone flags its com
//    watchdog, plus queued one-shot commands and the handshake's CONFIG / CTRL;
//  - safety: cmd_vel older than cmd_vel_timeout_s -> hover; no navdata for link_lost_timeout_s
//    -> lost, navdata re-triggered, motion command dropped so that only a cmd_vel received after
//    the link is back moves the drone again.
class DroneLink
{
public:
  struct Params
  {
    int model = 2;                             // AR.Drone 1 or 2
    double link_lost_timeout_s = 0.5;          // no navdata this long -> link lost
    double navdata_retrigger_period_s = 0.25;  // resend the navdata trigger this often while silent
    double cmd_vel_timeout_s = 0.5;            // no cmd_vel this long -> hover
    double emergency_toggle_timeout_s = 1.0;   // hold REF SELECT at most this long
    // Drone configuration, sent in this order through the ACK handshake.
    bool navdata_demo = false;           // false: full navdata at 200 Hz; true: demo at 15 Hz
    int navdata_options = 0x0FFFFFFF;    // general:navdata_options bitmask (demo mode only)
    bool outdoor = false;                // control:outdoor (selects the outdoor_* copies)
    bool flight_without_shell = false;   // control:flight_without_shell
    double euler_angle_max_rad = 0.21;   // control:euler_angle_max
    double control_vz_max_mm_s = 700.0;  // control:control_vz_max
    double control_yaw_rad_s = 1.75;     // control:control_yaw
    int altitude_max_mm = 3000;          // control:altitude_max
    int video_channel = 1;               // video:video_channel, 0 front, 1 bottom
    int video_codec = 0x81;              // video:video_codec (H264_360P on 2.0; UVLC 0x20 on 1.0)
    int codec_fps = 30;                  // video:codec_fps
    bool use_multiconfig = true;         // needed to write video_codec / codec_fps (firmware >= 1.6)
    // Multiconfig ids, 8 lowercase hex digits each. Defaults: CRC-32 of "ardrone_driver_session",
    // "ardrone_localization" and "ardrone_driver:0.1.0" (the SDK derives its ids from CRC-32 too).
    std::string session_id = "2236dff2";
    std::string user_id = "c84c5bf0";
    std::string application_id = "a7b2b6c2";
    ConfigHandshake::Params handshake;
    void validate() const;
  };

  struct TickOutput
  {
    std::vector<std::string> commands;  // AT commands, pack with packDatagrams()
    bool send_navdata_trigger = false;
  };

  explicit DroneLink(const Params& params);

  // A navdata datagram that came from the drone's address. Decodes it, applies the sequence rule
  // and updates the session. Returns the decode status; `out` is valid on kOk.
  ardrone_protocol::NavdataStatus onNavdataDatagram(const uint8_t* data, size_t size, double now_s,
                                                    ardrone_protocol::NavdataPacket& out);
  // Everything to send on this AT tick.
  TickOutput tick(double now_s);

  // cmd_vel. Returns false (and hovers) for a non-finite command.
  bool setVelocity(const ardrone_protocol::VelocityCommand& cmd, double now_s);
  void takeoff();
  void land();
  // Emergency toggle: holds REF SELECT until the drone's emergency bit flips (or a timeout).
  void toggleEmergency(double now_s);
  // Returns false while flying (flat trim is for the ground only).
  bool flatTrim();
  // Returns false unless flying (the drone must turn a full circle).
  bool calibrateMagnetometer();
  void setLedAnimation(int animation, float frequency_hz, int duration_s);
  // Returns false for an id outside 0..19. duration_ms 0 = the animation's default.
  bool setFlightAnimation(int animation, int duration_ms);
  // Returns false for a channel the model does not have. The active channel changes on the ACK.
  bool setVideoChannel(int channel);
  // Next channel modulo 2 (AR.Drone 2.0) or 4 (1.0).
  void toggleCamera();
  // Asks for the configuration dump on the control port (AT*CTRL=4). The drone may leave bit 6 set
  // afterwards; the handshake clears a stale ACK before its next CONFIG.
  void requestConfigDump();

  LinkState state(double now_s) const;
  // The channel the drone acknowledged last (images are labelled by it).
  int activeVideoChannel() const
  {
    return active_channel_;
  }
  int requestedVideoChannel() const
  {
    return requested_channel_;
  }
  uint32_t lastDroneState() const
  {
    return last_state_;
  }
  double lastNavdataTime() const
  {
    return last_navdata_s_;
  }
  bool haveNavdata() const
  {
    return have_navdata_;
  }
  bool hovering() const
  {
    return !have_cmd_;
  }
  const ardrone_protocol::NavdataStats& navdataStats() const
  {
    return receiver_.stats();
  }
  const ConfigHandshake& handshake() const
  {
    return handshake_;
  }
  uint32_t nextAtSequence() const
  {
    return encoder_.nextSequence();
  }
  std::vector<LinkEvent> takeEvents();
  // The configuration entries a (re)started drone gets, in order.
  std::vector<ConfigEntry> startupConfig() const;

private:
  void event(LinkEvent::Type type, const std::string& detail = std::string());
  void queueStartupConfig();
  int channelCount() const
  {
    return params_.model == 1 ? 4 : 2;
  }

  Params params_;
  ardrone_protocol::AtEncoder encoder_;
  ConfigHandshake handshake_;
  ardrone_protocol::NavdataReceiver receiver_;
  std::vector<LinkEvent> events_;
  // Commands sent once, on the next tick.
  struct OneShot
  {
    enum class Kind
    {
      kFlatTrim,
      kCalibrateMagnetometer,
      kLed,
      kConfigDump,
    };
    Kind kind;
    int animation;
    float frequency_hz;
    int duration;
  };
  std::vector<OneShot> one_shots_;

  bool have_navdata_ = false;
  bool lost_ = false;
  double last_navdata_s_ = 0.0;
  double last_trigger_s_ = -1e9;
  uint32_t last_state_ = 0;
  bool startup_config_pending_ = false;
  double startup_config_done_s_ = 0.0;

  bool have_cmd_ = false;
  ardrone_protocol::PcmdArgs pcmd_;
  double cmd_time_s_ = 0.0;

  bool start_ = false;
  bool select_ = false;
  bool emergency_at_toggle_ = false;
  double select_since_s_ = 0.0;

  int active_channel_ = -1;
  int requested_channel_ = -1;
};

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_DRONE_LINK_H
