#include "ardrone_emulator/emulator_params.h"

#include <arpa/inet.h>

#include <stdexcept>

#include "ardrone_common/param_schema.h"

namespace ardrone_emulator
{
namespace
{
constexpr char kWhere[] = "ardrone_emulator parameters";

// Every key of the `emulator:` section, declared once with its unit, range and meaning
// (config/emulator.yaml documents them for users). com_lost_action is read as
// its text into `action`.
void declare(ardrone_common::ParamSchema* s, EmulatorParams* p, std::string* action)
{
  s->add("bind_ip", p->bind_ip).doc("IPv4 address the drone's sockets bind to");
  s->add("navdata_port", p->navdata_port).range(0, 65535).doc("UDP: navdata trigger in, navdata out; 0 = ephemeral");
  s->add("at_port", p->at_port).range(0, 65535).doc("UDP: AT commands in; 0 = ephemeral");
  s->add("video_port", p->video_port).range(0, 65535).doc("TCP: PaVE + H.264 live stream; 0 = ephemeral");
  s->add("control_port", p->control_port).range(0, 65535).doc("TCP: configuration dump on AT*CTRL=4; 0 = ephemeral");
  s->add("com_watchdog_s", p->com_watchdog_s).unit("s").range(0.01, 1.0).doc("without AT this long: state bit 30");
  s->add("com_lost_timeout_s", p->com_lost_timeout_s).unit("s").range(1, 60).doc("initial general:com_watchdog");
  s->add("com_lost_action", *action).oneOf({"land", "hover"}).doc("what the drone does once COM_LOST is set");
  s->add("demo_subsampling", p->demo_subsampling).range(1, 200).doc("5 ms steps per packet in demo and bootstrap");
  s->add("video_gop_frames", p->video_gop_frames).range(1, 300).doc("frames from one IDR to the next");
  s->add("video_bitrate_kbps", p->video_bitrate_kbps).unit("kbit/s").range(100, 20000).doc("initial video:bitrate");
  s->add("firmware_version", p->firmware_version).doc("general:num_version_soft");
  s->add("drone_name", p->drone_name).doc("general:ardrone_name");
  s->add("expected_bottom_calibration", p->expected_bottom_calibration).doc("camera_info YAML to check, or \"\"");
  s->add("expected_front_calibration", p->expected_front_calibration).doc("camera_info YAML to check, or \"\"");
  s->add("max_lag_s", p->max_lag_s).unit("s").range(0.02, 5.0).doc("behind the wall clock this far: stop catching up");
}

// The rules a schema range cannot say: an IPv4 address, distinct ports, texts the dump can hold.
void checkRest(const EmulatorParams& p, const ardrone_common::ParamSchema& s)
{
  in_addr addr{};
  if (inet_pton(AF_INET, p.bind_ip.c_str(), &addr) != 1)
  {
    s.fail("bind_ip", "'" + p.bind_ip + "' must be a dotted-quad IPv4 address");
  }
  const int ports[] = {p.navdata_port, p.at_port, p.video_port, p.control_port};
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      // UDP and TCP ports live in different spaces, but the drone never shares one: refuse it.
      if (ports[i] != 0 && ports[i] == ports[j])
      {
        s.fail("navdata_port/at_port/video_port/control_port", std::to_string(ports[i]) + " must be distinct");
      }
    }
  }
  for (const std::string* text : {&p.firmware_version, &p.drone_name})
  {
    if ((text->empty() && text != &p.firmware_version) || text->find_first_of("\r\n\"") != std::string::npos)
    {
      s.fail(text == &p.firmware_version ? "firmware_version" : "drone_name",
             text == &p.firmware_version ? "must be text without quotes" : "must be non-empty text without quotes");
    }
  }
}
}  // namespace

const char* toString(ComLostAction action)
{
  return action == ComLostAction::kLand ? "land" : "hover";
}

void EmulatorParams::validate() const
{
  EmulatorParams copy = *this;
  std::string action = toString(com_lost_action);
  ardrone_common::ParamSchema s(kWhere);
  declare(&s, &copy, &action);
  s.check();
  checkRest(copy, s);
}

EmulatorParams emulatorParamsFromYaml(const YAML::Node& node, std::vector<std::string>* unknown_keys)
{
  EmulatorParams p;
  std::string action = toString(p.com_lost_action);
  ardrone_common::ParamSchema s(kWhere);
  declare(&s, &p, &action);
  const std::vector<std::string> unknown = s.read(node);
  p.com_lost_action = action == "land" ? ComLostAction::kLand : ComLostAction::kHover;
  checkRest(p, s);
  if (unknown_keys != nullptr)
  {
    unknown_keys->clear();
    for (const std::string& key : unknown)
    {
      unknown_keys->push_back("emulator." + key);
    }
  }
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
  c.sim = ardrone_sim::simConfigFromYaml(sim_root, &unknown_sim);
  c.emulator = emulatorParamsFromYaml(emulator_node, &unknown_emulator);
  if (c.sim.sim.sensors.drone_model != 1 && c.sim.sim.sensors.drone_model != 2)
  {
    throw std::invalid_argument(
        "ardrone_emulator parameters: drone_model = " + std::to_string(c.sim.sim.sensors.drone_model) +
        " (the emulator speaks the AR.Drone 1.0 or 2.0 protocol: set drone_model: 1 or 2)");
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

}  // namespace ardrone_emulator
