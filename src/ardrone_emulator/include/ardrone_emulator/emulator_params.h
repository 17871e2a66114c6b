#ifndef ARDRONE_EMULATOR_EMULATOR_PARAMS_H
#define ARDRONE_EMULATOR_EMULATOR_PARAMS_H

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "ardrone_sim/sim_config.h"

namespace ardrone_emulator
{
// What the emulated drone does once it has heard no AT command for general:com_watchdog seconds
// (state bit 13, COM_LOST). The SDK comments say the firmware lands; hovering is kept as an
// option because the 2.x behaviour is unverified (docs/PROTOCOL.md §1.4).
enum class ComLostAction
{
  kLand,
  kHover
};

// The protocol emulator's own parameters (the `emulator:` section of the node's parameters; see
// config/emulator.yaml for every key). Ports are the drone's (docs/PROTOCOL.md
// §1.1); 0 binds an ephemeral port (tests), whose number Emulator reports after start().
struct EmulatorParams
{
  std::string bind_ip = "127.0.0.1";
  int navdata_port = 5554;  // UDP: trigger in, navdata out
  int at_port = 5556;       // UDP: AT commands in
  int video_port = 5555;    // TCP: PaVE + H.264 (AR.Drone 2.0); UDP: UVLC after a wake-up byte (1.0)
  int control_port = 5559;  // TCP: configuration dump (AT*CTRL=4)
  // No AT command for this long -> state bit 30 (com watchdog), hover, navdata sequence restarts.
  double com_watchdog_s = 0.05;
  // Initial general:com_watchdog (s): no AT command for this long -> COM_LOST and com_lost_action.
  int com_lost_timeout_s = 2;
  ComLostAction com_lost_action = ComLostAction::kLand;
  // Model steps (5 ms) per packet in demo and bootstrap mode: 13 -> 15.4 Hz (config.h
  // NAVDATA_SUBSAMPLING).
  int demo_subsampling = 13;
  // H.264 stream: frames between IDR frames, and the initial video:bitrate / video:max_bitrate.
  int video_gop_frames = 30;
  int video_bitrate_kbps = 2000;
  // Reported in the configuration dump (general:num_version_soft, general:ardrone_name); an empty
  // firmware_version reports the model's last release (1.11.5 on an AR.Drone 1.0, 2.4.8 on a 2.0).
  std::string firmware_version;
  std::string drone_name = "ardrone_emulator";
  // camera_info YAMLs the driver is given for the emulated cameras (relative paths: against the
  // node's config_dir; "" = no check). The node warns at start-up when they do not describe the
  // stream picture (streamIntrinsics of the simulated camera).
  std::string expected_bottom_calibration;
  std::string expected_front_calibration;
  // The simulation thread falls this far behind the wall clock -> it stops catching up and
  // restarts its pacing from now (s).
  double max_lag_s = 0.25;

  void validate() const;
};

// Everything ardrone_emulator_node runs on: the simulator's configuration (config/sim.yaml, read by
// simConfigFromYaml) and the emulator section.
struct EmulatorConfig
{
  ardrone_sim::SimConfig sim;
  EmulatorParams emulator;
  // Keys of sim.yaml that the emulator reads but cannot honour (e.g. speed != 1: the protocol's
  // watchdogs run on the wall clock), with the reason, for the node to warn about.
  std::vector<std::string> ignored;
};

// Reads the `emulator:` map (null = defaults). Throws std::invalid_argument naming the key for a
// wrong type or a bad value; unknown keys are returned as full paths ("emulator.foo").
EmulatorParams emulatorParamsFromYaml(const YAML::Node& node, std::vector<std::string>* unknown_keys);

// Reads the node's whole parameter tree: config/sim.yaml's layout plus `emulator:`. Throws
// std::invalid_argument (also for a drone_model other than 1 and 2).
EmulatorConfig emulatorConfigFromYaml(const YAML::Node& root, std::vector<std::string>* unknown_keys);

const char* toString(ComLostAction action);

}  // namespace ardrone_emulator

#endif  // ARDRONE_EMULATOR_EMULATOR_PARAMS_H
