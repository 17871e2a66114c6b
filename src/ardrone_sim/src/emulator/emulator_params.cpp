#include "ardrone_sim/emulator/emulator_params.h"

#include <arpa/inet.h>

#include <cmath>
#include <stdexcept>

#include "../validation.h"
#include "../yaml_reader.h"

namespace ardrone_sim
{
namespace
{
constexpr char kWhere[] = "EmulatorParams";

void requirePort(const char* name, int port)
{
  if (port < 0 || port > 65535)
  {
    detail::fail(kWhere, name, port, "must be a port in [0, 65535] (0 = ephemeral)");
  }
}
}  // namespace

const char* toString(ComLostAction action)
{
  return action == ComLostAction::kLand ? "land" : "hover";
}

void EmulatorParams::validate() const
{
  in_addr addr{};
  if (inet_pton(AF_INET, bind_ip.c_str(), &addr) != 1)
  {
    throw std::invalid_argument(std::string(kWhere) + ": bind_ip = '" + bind_ip +
                                "' (must be a dotted-quad IPv4 address)");
  }
  requirePort("navdata_port", navdata_port);
  requirePort("at_port", at_port);
  requirePort("video_port", video_port);
  requirePort("control_port", control_port);
  const int ports[] = {navdata_port, at_port, video_port, control_port};
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      // UDP and TCP ports live in different spaces, but the drone never shares one: refuse it.
      if (ports[i] != 0 && ports[i] == ports[j])
      {
        detail::fail(kWhere, "navdata_port/at_port/video_port/control_port", ports[i], "must be distinct");
      }
    }
  }
  detail::requireRange(kWhere, "com_watchdog_s", com_watchdog_s, 0.01, 1.0, "must be in [0.01, 1] s");
  detail::requireRange(kWhere, "com_lost_timeout_s", com_lost_timeout_s, 1, 60, "must be in [1, 60] s");
  detail::requireRange(kWhere, "demo_subsampling", demo_subsampling, 1, 200, "must be in [1, 200] steps");
  detail::requireRange(kWhere, "video_gop_frames", video_gop_frames, 1, 300, "must be in [1, 300] frames");
  detail::requireRange(kWhere, "video_bitrate_kbps", video_bitrate_kbps, 100, 20000, "must be in [100, 20000] kbit/s");
  if (firmware_version.empty() || firmware_version.find_first_of("\r\n\"") != std::string::npos)
  {
    throw std::invalid_argument(std::string(kWhere) + ": firmware_version must be non-empty text without quotes");
  }
  if (drone_name.empty() || drone_name.find_first_of("\r\n\"") != std::string::npos)
  {
    throw std::invalid_argument(std::string(kWhere) + ": drone_name must be non-empty text without quotes");
  }
  detail::requireRange(kWhere, "max_lag_s", max_lag_s, 0.02, 5.0, "must be in [0.02, 5] s");
}

EmulatorParams emulatorParamsFromYaml(const YAML::Node& node, std::vector<std::string>* unknown_keys)
{
  EmulatorParams p;
  try
  {
    const detail::YamlReader r(node, "ardrone_emulator parameters", "emulator.");
    p.bind_ip = r.getString("bind_ip", p.bind_ip);
    p.navdata_port = r.getInt("navdata_port", p.navdata_port);
    p.at_port = r.getInt("at_port", p.at_port);
    p.video_port = r.getInt("video_port", p.video_port);
    p.control_port = r.getInt("control_port", p.control_port);
    p.com_watchdog_s = r.getDouble("com_watchdog_s", p.com_watchdog_s);
    p.com_lost_timeout_s = r.getInt("com_lost_timeout_s", p.com_lost_timeout_s);
    const std::string action = r.getString("com_lost_action", toString(p.com_lost_action));
    if (action == "land")
    {
      p.com_lost_action = ComLostAction::kLand;
    }
    else if (action == "hover")
    {
      p.com_lost_action = ComLostAction::kHover;
    }
    else
    {
      r.fail("com_lost_action", "must be 'land' or 'hover', got '" + action + "'");
    }
    p.demo_subsampling = r.getInt("demo_subsampling", p.demo_subsampling);
    p.video_gop_frames = r.getInt("video_gop_frames", p.video_gop_frames);
    p.video_bitrate_kbps = r.getInt("video_bitrate_kbps", p.video_bitrate_kbps);
    p.firmware_version = r.getString("firmware_version", p.firmware_version);
    p.drone_name = r.getString("drone_name", p.drone_name);
    p.expected_bottom_calibration = r.getString("expected_bottom_calibration", "");
    p.expected_front_calibration = r.getString("expected_front_calibration", "");
    p.max_lag_s = r.getDouble("max_lag_s", p.max_lag_s);
    if (unknown_keys != nullptr)
    {
      *unknown_keys = r.unknownKeys();
    }
  }
  catch (const std::runtime_error& e)
  {
    throw std::invalid_argument(e.what());
  }
  p.validate();
  return p;
}

EmulatorConfig emulatorConfigFromYaml(const YAML::Node& root, std::vector<std::string>* unknown_keys)
{
  EmulatorConfig c;
  YAML::Node sim_root = YAML::Clone(root);
  YAML::Node emulator_node;
  if (sim_root && sim_root.IsMap() && sim_root["emulator"])
  {
    emulator_node = sim_root["emulator"];
    sim_root.remove("emulator");
  }
  std::vector<std::string> unknown_sim;
  std::vector<std::string> unknown_emulator;
  c.sim = simConfigFromYaml(sim_root, &unknown_sim);
  c.emulator = emulatorParamsFromYaml(emulator_node, &unknown_emulator);
  if (c.sim.sim.sensors.drone_model != 2)
  {
    throw std::invalid_argument(
        "ardrone_emulator parameters: drone_model = " + std::to_string(c.sim.sim.sensors.drone_model) +
        " (the emulator speaks the AR.Drone 2.0 protocol only: set drone_model: 2)");
  }
  if (c.sim.node.speed != 1.0)
  {
    c.ignored.push_back("speed (the emulator runs at wall-clock rate: the protocol's watchdogs are real time)");
  }
  if (unknown_keys != nullptr)
  {
    *unknown_keys = unknown_sim;
    unknown_keys->insert(unknown_keys->end(), unknown_emulator.begin(), unknown_emulator.end());
  }
  return c;
}

}  // namespace ardrone_sim
