#ifndef ARDRONE_EMULATOR_FIRMWARE_H
#define ARDRONE_EMULATOR_FIRMWARE_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ardrone_emulator/drone_config.h"
#include "ardrone_emulator/emulator_params.h"
#include "ardrone_protocol/at_commands.h"
#include "ardrone_protocol/net.h"
#include "ardrone_sim/simulator.h"

namespace ardrone_emulator
{
// What one step (or one AT datagram) asks the emulator's sockets to do.
struct FirmwareOutput
{
  std::vector<uint8_t> navdata;                  // a packet for the navdata client; empty when none is due
  std::vector<ardrone_sim::CameraFrame> frames;  // camera frames delivered by this step
};

// Counters of everything the firmware received, refused and sent.
struct FirmwareCounters
{
  uint64_t at_datagrams = 0;            // from the controlling client
  uint64_t at_commands = 0;             // accepted by the sequence rule and executed
  uint64_t at_malformed_datagrams = 0;  // datagrams the AT parser found at least one error in
  uint64_t at_stale_commands = 0;       // sequence number not above the last accepted one (and not 1)
  uint64_t at_foreign_datagrams = 0;    // from another client than the controlling one: ignored
  uint64_t navdata_triggers = 0;        // datagrams on the navdata port
  uint64_t navdata_packets = 0;
  uint64_t config_writes = 0;  // AT*CONFIG received (each sets the ACK bit)
  uint64_t config_applied = 0;
  uint64_t config_rejected = 0;  // unknown key, read-only, bad value, missing multiconfig ids
  uint64_t config_dump_requests = 0;
  uint64_t com_watchdog_events = 0;  // the 50 ms watchdog tripped
  uint64_t com_lost_events = 0;      // general:com_watchdog elapsed without AT
  uint64_t takeoffs = 0;
  uint64_t landings = 0;
  uint64_t emergency_toggles = 0;
  uint64_t flat_trims = 0;
  uint64_t calibrations = 0;
  uint64_t led_commands = 0;
  uint64_t animations = 0;
};

// The configuration an AR.Drone 2.0 boots with, from the simulator's parameters (the active
// control limits) and the emulator's (firmware version, name, bitrate, com watchdog).
DroneConfig defaultDroneConfig(const ardrone_sim::SimParams& sim, const EmulatorParams& params);

// The AR.Drone 2.0 firmware over the Simulator: the protocol logic between the sockets and the
// model, on explicit time (seconds of a monotonic clock), not thread-safe.
//  - AT (docs/PROTOCOL.md §1.5, 2): every datagram parsed with ardrone_protocol's AtParser;
//    malformed ones counted; only the controlling client is obeyed (the first AT sender, on the
//    navdata client's address; released after general:com_watchdog of silence); sequence rule:
//    a command whose number is not above the last one is ignored, number 1 resets. REF take-off
//    on a rising START edge, land on START 0, emergency toggle on a rising SELECT edge; PCMD /
//    PCMD_MAG fractions of euler_angle_max / control_vz_max / control_yaw (flag bit 0 clear =
//    hover); FTRIM, CALIB (flying only), CONFIG (+ CONFIG_IDS), COMWDG, CTRL 4/5/6, LED, ANIM.
//  - CONFIG sets the ACK bit 6 until AT*CTRL=5; the value is applied when valid (ranges of
//    docs/PROTOCOL.md §3.2), keys outside COMMON need AT*CONFIG_IDS with the active ids once a
//    custom session is active, video_codec and codec_fps are writable in a session only.
//  - Navdata: bootstrap packets (bit 11, header only) until general:navdata_demo is written, then
//    demo (every demo_subsampling steps, blocks of general:navdata_options) or full (every 5 ms
//    step, every block) to the address that sent the last datagram to the navdata port.
//  - Watchdogs: no AT for com_watchdog_s -> bit 30, hover, the packet sequence restarts at 1;
//    no AT for general:com_watchdog s -> bit 13 (COM_LOST) and com_lost_action. Any accepted
//    command (AT*COMWDG included) clears both.
class DroneFirmware
{
public:
  // The firmware drives *sim (kept by the caller, outliving the firmware). Throws
  // std::invalid_argument for bad params.
  DroneFirmware(ardrone_sim::Simulator* sim, const EmulatorParams& params);

  void onAtDatagram(const uint8_t* data, size_t size, const ardrone_protocol::Endpoint& from, double now_s);
  // Any datagram on the navdata port (01 00 00 00, or any small payload) starts the stream to its
  // sender.
  void onNavdataDatagram(const uint8_t* data, size_t size, const ardrone_protocol::Endpoint& from, double now_s);
  // One simulation step at wall time now_s: watchdogs, Simulator::step(), the packet if due.
  FirmwareOutput step(double now_s);

  // AT*CTRL=4 / AT*CTRL=6 requests since the last call (the control port sends the dumps).
  int takeConfigDumpRequests();
  int takeCustomConfigDumpRequests();
  // "section:key = value" lines and the terminating NUL (AT*CTRL=4).
  std::string configDump() const
  {
    return config_.dump();
  }
  // The multiconfig ids in use (AT*CTRL=6).
  std::string customConfigDump() const;

  const DroneConfig& config() const
  {
    return config_;
  }
  const FirmwareCounters& counters() const
  {
    return counters_;
  }
  // Why the last rejected AT*CONFIG was rejected ("" if none was).
  const std::string& lastConfigRejection() const
  {
    return last_rejection_;
  }
  // The state word of the last step (docs/PROTOCOL.md §4.2).
  uint32_t state() const
  {
    return state_;
  }
  uint16_t ctrlStateMinor() const
  {
    return ctrl_minor_;
  }
  bool bootstrap() const
  {
    return bootstrap_;
  }
  bool demoMode() const
  {
    return demo_;
  }
  uint32_t navdataOptions() const
  {
    return navdata_options_;
  }
  bool ackBit() const
  {
    return ack_;
  }
  bool comWatchdog() const
  {
    return com_watchdog_;
  }
  bool comLost() const
  {
    return com_lost_;
  }
  const std::optional<ardrone_protocol::Endpoint>& navdataClient() const
  {
    return navdata_client_;
  }
  const std::optional<ardrone_protocol::Endpoint>& atClient() const
  {
    return at_owner_;
  }
  // The last PCMD / PCMD_MAG received and its sequence number (0: none yet).
  const ardrone_protocol::PcmdArgs& lastPcmd() const
  {
    return pcmd_;
  }
  uint32_t lastPcmdSequence() const
  {
    return pcmd_sequence_;
  }
  // True when the simulator is an AR.Drone 1.0 (drone_model 1): UVLC video over UDP, channels
  // 0..3, no magnetometer or pressure navdata.
  bool ardrone1() const;
  // video:codec_fps, and the encoder bitrate the configuration asks for (kbit/s).
  int codecFps() const;
  int videoBitrateKbps() const;
  const ardrone_protocol::AtParser& parser() const
  {
    return parser_;
  }

private:
  void execute(const ardrone_protocol::AtCommand& cmd, double now_s);
  void handleRef(uint32_t input);
  void handlePcmd(const ardrone_protocol::PcmdArgs& args, uint32_t sequence, double now_s);
  void handleConfig(const std::string& key, const std::string& value);
  // Validates and applies one value; returns "" or the reason for refusing it.
  std::string applyConfig(const std::string& key, const std::string& value, std::string* stored);
  std::string applyControlLimits(bool outdoor);
  bool sessionActive() const;
  bool idsMatchActive() const;
  void updateState(const ardrone_sim::SensorSample& sample);

  ardrone_sim::Simulator* sim_;
  EmulatorParams params_;
  DroneConfig config_;
  ardrone_protocol::AtParser parser_;
  FirmwareCounters counters_;
  std::string last_rejection_;

  std::optional<ardrone_protocol::Endpoint> at_owner_;
  std::optional<ardrone_protocol::Endpoint> navdata_client_;
  bool have_at_sequence_ = false;
  uint32_t last_at_sequence_ = 0;
  bool ever_commanded_ = false;
  double last_at_s_ = 0.0;
  std::optional<std::array<std::string, 3>> pending_ids_;  // AT*CONFIG_IDS for the next CONFIG

  bool ref_start_ = false;
  bool ref_select_ = false;
  ardrone_protocol::PcmdArgs pcmd_;
  uint32_t pcmd_sequence_ = 0;
  double pcmd_drone_time_s_ = 0.0;

  bool ack_ = false;
  bool bootstrap_ = true;
  bool demo_ = false;
  uint32_t navdata_options_ = (1u << 0) | (1u << 16);
  bool com_watchdog_ = true;  // no AT traffic yet
  bool com_lost_ = false;
  bool restart_sequence_ = false;
  uint32_t sequence_ = 0;
  uint64_t steps_ = 0;
  uint32_t state_ = 0;
  uint16_t ctrl_minor_ = 0;
  int config_dump_requests_ = 0;
  int custom_dump_requests_ = 0;

  bool have_heading_ = false;
  double last_heading_deg_ = 0.0;
  double heading_unwrapped_deg_ = 0.0;
};

}  // namespace ardrone_emulator

#endif  // ARDRONE_EMULATOR_FIRMWARE_H
