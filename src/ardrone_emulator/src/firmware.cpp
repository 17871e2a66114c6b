#include "ardrone_emulator/firmware.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "ardrone_emulator/navdata_composer.h"
#include "ardrone_protocol/config_keys.h"
#include "ardrone_protocol/navdata.h"

namespace ardrone_emulator
{
namespace
{
using ardrone_protocol::AtCommand;
using ardrone_protocol::Endpoint;
using Entry = DroneConfig::Entry;

constexpr char kDefaultId[] = "00000000";
constexpr double kRadToDeg = 180.0 / M_PI;
// The one live stream emulated, the SDK's outdoor defaults and the accepted ranges of the control
// keys are the protocol's (docs/PROTOCOL.md §3.2), shared with the driver.
using ardrone_protocol::kCodecH264_360p;
using ardrone_protocol::kCodecP264;
using ardrone_protocol::kCodecUvlc;
using ardrone_protocol::kOutdoorControlVzMaxMmS;
using ardrone_protocol::kOutdoorControlYawRadS;
using ardrone_protocol::kOutdoorEulerAngleMaxRad;

std::string numberText(double v)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(7);
  os << v;
  return os.str();
}

// A finite decimal number, the whole text (locale-independent).
bool parseDouble(const std::string& text, double* out)
{
  std::istringstream is(text);
  is.imbue(std::locale::classic());
  double v = 0.0;
  is >> v;
  if (is.fail() || !is.eof() || !std::isfinite(v))
  {
    return false;  // not a number, trailing text, NaN or infinity
  }
  *out = v;
  return true;
}

bool parseInt(const std::string& text, long long* out)  // NOLINT(runtime/int)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 0);  // NOLINT(runtime/int): decimal or 0x hex
  if (end == text.c_str() || *end != '\0')
  {
    return false;
  }
  *out = v;
  return true;
}

bool parseBool(const std::string& text, bool* out)
{
  std::string upper = text;
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
  if (upper == "TRUE")
  {
    *out = true;
    return true;
  }
  if (upper == "FALSE")
  {
    *out = false;
    return true;
  }
  return false;
}

bool isConfigId(const std::string& id)
{
  return id.size() == 8 &&
         std::all_of(id.begin(), id.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

std::string boolText(bool v)
{
  return v ? "TRUE" : "FALSE";
}

// "a,b,c" with `count` integers.
bool parseIntList(const std::string& text, size_t count)
{
  std::stringstream ss(text);
  std::string item;
  size_t n = 0;
  while (std::getline(ss, item, ','))
  {
    long long v = 0;  // NOLINT(runtime/int)
    if (!parseInt(item, &v))
    {
      return false;
    }
    ++n;
  }
  return n == count;
}

Entry key(const std::string& name, const std::string& value, ConfigCategory category, bool read_only = false)
{
  return Entry{name, value, category, read_only};
}
}  // namespace

DroneConfig defaultDroneConfig(const ardrone_sim::SimParams& sim, const EmulatorParams& params)
{
  const ardrone_sim::MotionParams& m = sim.motion;
  const ConfigCategory kC = ConfigCategory::kCommon, kA = ConfigCategory::kAppli, kU = ConfigCategory::kUser,
                       kS = ConfigCategory::kSession;
  const std::string bitrate = std::to_string(params.video_bitrate_kbps);
  const bool ardrone1 = sim.sensors.drone_model == 1;
  // An AR.Drone 1.0 streams UVLC (0x20) at 15 fps from 15 fps cameras (docs/VIDEO_ARDRONE1.md); a
  // 2.0 H.264 360p at up to 30. The last firmware of each generation is the default version.
  const std::string version =
      !params.firmware_version.empty() ? params.firmware_version : (ardrone1 ? "1.11.5" : "2.4.8");
  const std::string fps = ardrone1 ? "15" : "30";
  const std::string codec = std::to_string(ardrone1 ? kCodecUvlc : kCodecH264_360p);
  return DroneConfig({
      key("general:num_version_config", "1", kC, true),
      key("general:num_version_mb", "34", kC, true),
      key("general:num_version_soft", version, kC, true),
      key("general:drone_serial", "EMULATOR000001", kC, true),
      key("general:soft_build_date", "emulated", kC, true),
      key("general:motor1_soft", "1.43", kC, true),
      key("general:motor2_soft", "1.43", kC, true),
      key("general:motor3_soft", "1.43", kC, true),
      key("general:motor4_soft", "1.43", kC, true),
      key("general:ardrone_name", params.drone_name, kC),
      key("general:flying_time", "0", kC, true),
      key("general:navdata_demo", "FALSE", kC),
      key("general:navdata_options", "65537", kA),
      key("general:com_watchdog", std::to_string(params.com_lost_timeout_s), kC),
      key("general:video_enable", "TRUE", kC),
      key("general:vision_enable", "TRUE", kC),
      key("general:vbat_min", numberText(m.battery_empty_voltage_v * 1000.0), kC, true),
      key("control:euler_angle_max", numberText(m.euler_angle_max_rad), kU),
      key("control:altitude_max", numberText(m.altitude_max_m * 1000.0), kC),
      key("control:altitude_min", numberText(m.altitude_min_m * 1000.0), kC),
      key("control:control_vz_max", numberText(m.control_vz_max_mps * 1000.0), kU),
      key("control:control_yaw", numberText(m.control_yaw_radps), kU),
      key("control:outdoor", "FALSE", kC),
      key("control:flight_without_shell", "FALSE", kC),
      key("control:indoor_euler_angle_max", numberText(m.euler_angle_max_rad), kU),
      key("control:indoor_control_vz_max", numberText(m.control_vz_max_mps * 1000.0), kU),
      key("control:indoor_control_yaw", numberText(m.control_yaw_radps), kU),
      key("control:outdoor_euler_angle_max", numberText(kOutdoorEulerAngleMaxRad), kU),
      key("control:outdoor_control_vz_max", numberText(kOutdoorControlVzMaxMmS), kU),
      key("control:outdoor_control_yaw", numberText(kOutdoorControlYawRadS), kU),
      key("control:control_level", "0", kA),
      key("control:flying_mode", "0", kS),
      key("control:hovering_range", "1000", kS),
      key("control:flight_anim", "0,0", kC),
      key("network:ssid_single_player", ardrone1 ? "ardrone_emulator" : "ardrone2_emulator", kC),
      key("network:wifi_mode", "0", kC),
      key("network:owner_mac", "00:00:00:00:00:00", kC),
      key("pic:ultrasound_freq", "8", kC),
      key("pic:ultrasound_watchdog", "3", kC),
      key("video:camif_fps", fps, kS, true),
      key("video:codec_fps", fps, kS),
      key("video:bitrate", bitrate, kA),
      key("video:max_bitrate", bitrate, kS),
      key("video:bitrate_ctrl_mode", "0", kA),
      key("video:video_codec", codec, kS),
      key("video:video_channel", std::to_string(sim.video_channel), kS),
      key("video:video_on_usb", "FALSE", kC),
      key("video:video_file_index", "1", kC),
      key("leds:leds_anim", "0,0,0", kC),
      key("detect:enemy_colors", "1", kC),
      key("detect:enemy_without_shell", "0", kC),
      key("detect:groundstripe_colors", "16", kS),
      key("detect:detect_type", "3", kS),
      key("detect:detections_select_h", "0", kS),
      key("detect:detections_select_v_hsync", "0", kS),
      key("detect:detections_select_v", "0", kS),
      key("userbox:userbox_cmd", "0", kS),
      key("gps:latitude", "500", kS),
      key("gps:longitude", "500", kS),
      key("gps:altitude", "500", kS),
      key("custom:application_id", kDefaultId, kA),
      key("custom:application_desc", "Default application configuration", kA),
      key("custom:profile_id", kDefaultId, kU),
      key("custom:profile_desc", "Default profile configuration", kU),
      key("custom:session_id", kDefaultId, kS),
      key("custom:session_desc", "Default session configuration", kS),
  });
}

DroneFirmware::DroneFirmware(ardrone_sim::Simulator* sim, const EmulatorParams& params)
    : sim_(sim), params_(params), config_(defaultDroneConfig(sim->params(), params))
{
  if (sim_ == nullptr)
  {
    throw std::invalid_argument("DroneFirmware: no simulator");
  }
  params_.validate();
  const int model = sim_->params().sensors.drone_model;
  if (model != 1 && model != 2)
  {
    throw std::invalid_argument("DroneFirmware: drone_model " + std::to_string(model) +
                                " (the emulator speaks the AR.Drone 1.0 or 2.0 protocol: 1 or 2)");
  }
}

bool DroneFirmware::ardrone1() const
{
  return sim_->params().sensors.drone_model == 1;
}

int DroneFirmware::codecFps() const
{
  return std::atoi(config_.get("video:codec_fps").c_str());
}

int DroneFirmware::videoBitrateKbps() const
{
  const bool dynamic = config_.get("video:bitrate_ctrl_mode") == "1";
  return std::atoi(config_.get(dynamic ? "video:max_bitrate" : "video:bitrate").c_str());
}

int DroneFirmware::takeConfigDumpRequests()
{
  return std::exchange(config_dump_requests_, 0);
}

int DroneFirmware::takeCustomConfigDumpRequests()
{
  return std::exchange(custom_dump_requests_, 0);
}

std::string DroneFirmware::customConfigDump() const
{
  std::string out;
  for (const char* k : {"custom:application_id", "custom:profile_id", "custom:session_id"})
  {
    out += std::string(k) + " = " + config_.get(k) + "\n";
  }
  out.push_back('\0');
  return out;
}

bool DroneFirmware::sessionActive() const
{
  return config_.get("custom:session_id") != kDefaultId;
}

bool DroneFirmware::idsMatchActive() const
{
  return pending_ids_ && (*pending_ids_)[0] == config_.get("custom:session_id") &&
         (*pending_ids_)[1] == config_.get("custom:profile_id") &&
         (*pending_ids_)[2] == config_.get("custom:application_id");
}

void DroneFirmware::onNavdataDatagram(const uint8_t* data, size_t size, const Endpoint& from, double now_s)
{
  (void)data;
  (void)now_s;
  if (size == 0)
  {
    return;
  }
  ++counters_.navdata_triggers;
  navdata_client_ = from;
}

void DroneFirmware::onAtDatagram(const uint8_t* data, size_t size, const Endpoint& from, double now_s)
{
  if (at_owner_ && *at_owner_ != from)
  {
    const bool owner_gone = now_s - last_at_s_ > params_.com_lost_timeout_s;
    if (!owner_gone)
    {
      ++counters_.at_foreign_datagrams;
      return;
    }
  }
  if (navdata_client_ && navdata_client_->address != from.address)
  {
    ++counters_.at_foreign_datagrams;
    return;
  }
  at_owner_ = from;
  ++counters_.at_datagrams;
  const uint64_t errors_before = parser_.totalErrors();
  const std::vector<AtCommand> commands = parser_.parse(data, size);
  if (parser_.totalErrors() != errors_before)
  {
    ++counters_.at_malformed_datagrams;
  }
  for (const AtCommand& cmd : commands)
  {
    // Sequence rule (docs/PROTOCOL.md §1.5): 1 resets the counter; otherwise the number must
    // grow.
    if (cmd.sequence != 1 && have_at_sequence_ && cmd.sequence <= last_at_sequence_)
    {
      ++counters_.at_stale_commands;
      continue;
    }
    have_at_sequence_ = true;
    last_at_sequence_ = cmd.sequence;
    ++counters_.at_commands;
    last_at_s_ = now_s;
    ever_commanded_ = true;
    com_watchdog_ = false;
    com_lost_ = false;
    execute(cmd, now_s);
  }
}

void DroneFirmware::execute(const AtCommand& cmd, double now_s)
{
  if (cmd.name == "REF")
  {
    uint32_t input = 0;
    if (ardrone_protocol::decodeRef(cmd, input))
    {
      handleRef(input);
    }
  }
  else if (cmd.name == "PCMD" || cmd.name == "PCMD_MAG")
  {
    ardrone_protocol::PcmdArgs args;
    if (ardrone_protocol::decodePcmd(cmd, args))
    {
      handlePcmd(args, cmd.sequence, now_s);
    }
  }
  else if (cmd.name == "FTRIM")
  {
    if (sim_->flatTrim())
    {
      ++counters_.flat_trims;
    }
  }
  else if (cmd.name == "CALIB")
  {
    int32_t device = -1;
    // Magnetometer calibration (device 0) needs the drone in the air.
    if (ardrone_protocol::argInt(cmd, 0, device) && device == 0 && sim_->truth().airborne())
    {
      ++counters_.calibrations;
    }
  }
  else if (cmd.name == "CONFIG_IDS")
  {
    pending_ids_ = std::array<std::string, 3>{cmd.args[0].text, cmd.args[1].text, cmd.args[2].text};
  }
  else if (cmd.name == "CONFIG")
  {
    std::string key, value;
    if (ardrone_protocol::decodeConfig(cmd, key, value))
    {
      handleConfig(key, value);
    }
    pending_ids_.reset();
  }
  else if (cmd.name == "CTRL")
  {
    int mode = -1;
    if (ardrone_protocol::decodeCtrl(cmd, mode))
    {
      if (mode == ardrone_protocol::kCtrlAck)
      {
        ack_ = false;
      }
      else if (mode == ardrone_protocol::kCtrlConfigGet)
      {
        ++config_dump_requests_;
        ++counters_.config_dump_requests;
      }
      else if (mode == ardrone_protocol::kCtrlCustomConfigGet)
      {
        ++custom_dump_requests_;
      }
    }
  }
  else if (cmd.name == "LED")
  {
    ++counters_.led_commands;
  }
  else if (cmd.name == "ANIM")
  {
    ++counters_.animations;
  }
  // COMWDG: its arrival (accepted above) is all it does.
}

void DroneFirmware::handleRef(uint32_t input)
{
  const bool start = (input & ardrone_protocol::kRefStartBit) != 0;
  const bool select = (input & ardrone_protocol::kRefSelectBit) != 0;
  if (select && !ref_select_)
  {
    if (sim_->toggleEmergency())
    {
      ++counters_.emergency_toggles;
    }
  }
  const ardrone_sim::FlightState fs = sim_->truth().flight_state;
  if (start && !ref_start_ && fs == ardrone_sim::FlightState::kLanded)
  {
    if (sim_->takeoff())
    {
      ++counters_.takeoffs;
    }
  }
  else if (!start && (fs == ardrone_sim::FlightState::kTakingOff || fs == ardrone_sim::FlightState::kHovering ||
                      fs == ardrone_sim::FlightState::kFlying))
  {
    if (sim_->land())
    {
      ++counters_.landings;
    }
  }
  ref_start_ = start;
  ref_select_ = select;
}

void DroneFirmware::handlePcmd(const ardrone_protocol::PcmdArgs& args, uint32_t sequence, double now_s)
{
  (void)now_s;
  pcmd_ = args;
  pcmd_sequence_ = sequence;
  pcmd_drone_time_s_ = sim_->time();
  ardrone_sim::PilotCommand c;
  c.hover = (args.flag & ardrone_protocol::kPcmdProgressive) == 0;
  if (!c.hover)
  {
    // Drone axes -> REP-103 (command.h): pitch < 0 = nose down = forward, roll < 0 = bank left,
    // yaw < 0 = turn left (counter-clockwise).
    c.forward = -args.pitch;
    c.left = -args.roll;
    c.up = args.gaz;
    c.yaw_left = -args.yaw;
  }
  sim_->setCommand(c);
}

void DroneFirmware::handleConfig(const std::string& key, const std::string& value)
{
  ++counters_.config_writes;
  ack_ = true;  // the drone acknowledges the command, whether or not it takes the value
  std::string why;
  std::string stored = value;
  if (!config_.has(key))
  {
    why = "unknown key";
  }
  else if (config_.entry(key).read_only)
  {
    why = "read-only key";
  }
  else if (key.rfind("custom:", 0) != 0 && config_.entry(key).category != ConfigCategory::kCommon && sessionActive() &&
           !idsMatchActive())
  {
    why = "a custom session is active: AT*CONFIG_IDS with its ids must precede this key";
  }
  else if ((key == "video:video_codec" || key == "video:codec_fps") && !sessionActive())
  {
    why = "writable in a custom (multiconfig) session only";
  }
  else
  {
    why = applyConfig(key, value, &stored);
  }
  if (!why.empty())
  {
    ++counters_.config_rejected;
    last_rejection_ = key + " = \"" + value + "\": " + why;
    return;
  }
  config_.set(key, stored);
  ++counters_.config_applied;
}

std::string DroneFirmware::applyControlLimits(bool outdoor)
{
  const std::string prefix = outdoor ? "control:outdoor_" : "control:indoor_";
  double euler = 0.0, vz_mm_s = 0.0, yaw = 0.0, alt_max_mm = 0.0, alt_min_mm = 0.0;
  parseDouble(config_.get(prefix + "euler_angle_max"), &euler);
  parseDouble(config_.get(prefix + "control_vz_max"), &vz_mm_s);
  parseDouble(config_.get(prefix + "control_yaw"), &yaw);
  parseDouble(config_.get("control:altitude_max"), &alt_max_mm);
  parseDouble(config_.get("control:altitude_min"), &alt_min_mm);
  ardrone_sim::MotionParams m = sim_->params().motion;
  m.euler_angle_max_rad = euler;
  m.control_vz_max_mps = vz_mm_s * 1e-3;
  m.control_yaw_radps = yaw;
  m.altitude_max_m = alt_max_mm * 1e-3;
  m.altitude_min_m = alt_min_mm * 1e-3;
  try
  {
    sim_->setMotionParams(m);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  config_.set("control:euler_angle_max", numberText(euler));
  config_.set("control:control_vz_max", numberText(vz_mm_s));
  config_.set("control:control_yaw", numberText(yaw));
  return "";
}

std::string DroneFirmware::applyConfig(const std::string& key, const std::string& value, std::string* stored)
{
  bool b = false;
  long long i = 0;  // NOLINT(runtime/int)
  double d = 0.0;
  const bool outdoor = config_.get("control:outdoor") == "TRUE";
  // Control limits: the bare keys write the copy control:outdoor selects.
  struct Limit
  {
    const char* name;
    bool (*accepted)(double);
    const char* range;
  };
  static const Limit kLimits[] = {{"euler_angle_max", ardrone_protocol::eulerAngleMaxAccepted, "(0, 0.52]"},
                                  {"control_vz_max", ardrone_protocol::controlVzMaxAccepted, "[200, 2000]"},
                                  {"control_yaw", ardrone_protocol::controlYawAccepted, "[0.7, 6.11]"}};
  for (const Limit& l : kLimits)
  {
    for (const char* copy : {"", "indoor_", "outdoor_"})
    {
      if (key != std::string("control:") + copy + l.name)
      {
        continue;
      }
      if (!parseDouble(value, &d) || !l.accepted(d))
      {
        return std::string("must be a number in ") + l.range;
      }
      const bool bare = copy[0] == '\0';
      const std::string target = bare ? std::string("control:") + (outdoor ? "outdoor_" : "indoor_") + l.name : key;
      const std::string old = config_.get(target);
      config_.set(target, numberText(d));
      const bool active = bare || (std::string(copy) == "outdoor_") == outdoor;
      if (active)
      {
        const std::string why = applyControlLimits(outdoor);
        if (!why.empty())
        {
          config_.set(target, old);
          return why;
        }
      }
      *stored = numberText(d);  // the bare key shows the active copy's value
      return "";
    }
  }
  if (key == "control:outdoor" || key == "control:flight_without_shell" || key == "general:video_enable" ||
      key == "general:vision_enable" || key == "video:video_on_usb" || key == "general:navdata_demo")
  {
    if (!parseBool(value, &b))
    {
      return "must be TRUE or FALSE";
    }
    *stored = boolText(b);
    if (key == "general:navdata_demo")
    {
      demo_ = b;
      bootstrap_ = false;
    }
    else if (key == "control:outdoor" && b != outdoor)
    {
      return applyControlLimits(b);
    }
    return "";
  }
  if (key == "control:altitude_max" || key == "control:altitude_min")
  {
    const bool max = key == "control:altitude_max";
    if (!parseDouble(value, &d) ||
        !(max ? ardrone_protocol::altitudeMaxAccepted(d) : ardrone_protocol::altitudeMinAccepted(d)))
    {
      return max ? "must be in [500, 100000] mm" : "must be in [50, 10000] mm";
    }
    const std::string old = config_.get(key);
    config_.set(key, numberText(d));
    const std::string why = applyControlLimits(outdoor);
    if (!why.empty())
    {
      config_.set(key, old);
      return why;
    }
    *stored = numberText(d);
    return "";
  }
  if (key == "general:navdata_options")
  {
    if (!parseInt(value, &i) || i < 0 || i > 0x7FFFFFFF)
    {
      return "must be a non-negative integer bitmask";
    }
    navdata_options_ = static_cast<uint32_t>(i);
    *stored = std::to_string(i);
    return "";
  }
  if (key == "general:com_watchdog")
  {
    if (!parseInt(value, &i) || i < 1 || i > 60)
    {
      return "must be an integer in [1, 60] s";
    }
    params_.com_lost_timeout_s = static_cast<int>(i);
    return "";
  }
  if (key == "video:video_channel")
  {
    // 0 front, 1 bottom, 4 = next (ZAP_VIDEO_CHANNEL); the picture-in-picture modes 2 (large front,
    // small bottom) and 3 (large bottom, small front) are AR.Drone 1 only.
    if (ardrone1())
    {
      if (!parseInt(value, &i) || i < 0 || i > 4)
      {
        return "must be 0 (front), 1 (bottom), 2 or 3 (picture-in-picture) or 4 (next) on an AR.Drone 1.0";
      }
    }
    else if (!parseInt(value, &i) || !(i == 0 || i == 1 || i == 4))
    {
      return "must be 0 (front), 1 (bottom) or 4 (next) on an AR.Drone 2.0";
    }
    if (i == 4)
    {
      sim_->toggleCamera();
    }
    else
    {
      sim_->setVideoChannel(static_cast<int>(i));
    }
    *stored = std::to_string(sim_->videoChannel());
    return "";
  }
  if (key == "video:video_codec")
  {
    if (ardrone1())
    {
      if (parseInt(value, &i) && i == kCodecP264)
      {
        return "64 (P264) is not emulated: only 32 (UVLC) is";
      }
      if (!parseInt(value, &i) || i != kCodecUvlc)
      {
        return "only 32 (UVLC, 320x240 / 176x144 over UDP) is emulated on an AR.Drone 1.0";
      }
      return "";
    }
    if (!parseInt(value, &i) || i != kCodecH264_360p)
    {
      return "only 129 (H264_360P, 640x360) is emulated";
    }
    return "";
  }
  if (key == "video:codec_fps")
  {
    if (!parseInt(value, &i) || i < 1 || i > 60)
    {
      return "must be an integer in [1, 60] fps";
    }
    *stored = std::to_string(i);
    return "";
  }
  if (key == "video:bitrate" || key == "video:max_bitrate")
  {
    if (!parseInt(value, &i) || i < 100 || i > 20000)
    {
      return "must be an integer in [100, 20000] kbit/s";
    }
    *stored = std::to_string(i);
    return "";
  }
  if (key == "video:bitrate_ctrl_mode")
  {
    if (!parseInt(value, &i) || i < 0 || i > 2)
    {
      return "must be 0 (off), 1 (dynamic) or 2 (manual)";
    }
    return "";
  }
  if (key == "pic:ultrasound_freq")
  {
    if (!parseInt(value, &i) || (i != 7 && i != 8))
    {
      return "must be 7 (22.22 Hz) or 8 (25 Hz)";
    }
    return "";
  }
  if (key == "control:flight_anim")
  {
    return parseIntList(value, 2) ? "" : "must be \"animation,duration_ms\"";
  }
  if (key == "leds:leds_anim")
  {
    return parseIntList(value, 3) ? "" : "must be \"animation,frequency_bits,duration_s\"";
  }
  if (key == "custom:session_id" || key == "custom:profile_id" || key == "custom:application_id")
  {
    if (value == "-all" || (value.size() == 9 && value[0] == '-' && isConfigId(value.substr(1))))
    {
      *stored = kDefaultId;  // deleting the ids returns to the default configuration
      return "";
    }
    return isConfigId(value) ? "" : "must be 8 lowercase hex digits, -<id> or -all";
  }
  if (key == "gps:latitude" || key == "gps:longitude" || key == "gps:altitude")
  {
    return parseDouble(value, &d) ? "" : "must be a number";
  }
  if (key == "general:ardrone_name" || key.rfind("custom:", 0) == 0 || key.rfind("network:", 0) == 0 ||
      key == "userbox:userbox_cmd")
  {
    return value.empty() && key == "general:ardrone_name" ? "must not be empty" : "";
  }
  // The remaining integer keys (detection, control_level, flying_mode, ...).
  if (!parseInt(value, &i))
  {
    return "must be an integer";
  }
  return "";
}

FirmwareOutput DroneFirmware::step(double now_s)
{
  FirmwareOutput out;
  const double silent_s = ever_commanded_ ? now_s - last_at_s_ : std::numeric_limits<double>::infinity();
  if (silent_s > params_.com_watchdog_s && !com_watchdog_)
  {
    com_watchdog_ = true;
    restart_sequence_ = true;
    ++counters_.com_watchdog_events;
    sim_->setCommand(ardrone_sim::PilotCommand());  // hover until the client speaks again
  }
  if (ever_commanded_ && silent_s > params_.com_lost_timeout_s && !com_lost_)
  {
    com_lost_ = true;
    ++counters_.com_lost_events;
    if (params_.com_lost_action == ComLostAction::kLand && sim_->land())
    {
      ++counters_.landings;
    }
  }

  sim_->step();
  ++steps_;
  out.frames = sim_->takeFrames();
  const ardrone_sim::SensorSample& sample = sim_->sensors();
  updateState(sample);

  if (!navdata_client_)
  {
    return out;
  }
  const bool subsampled = bootstrap_ || demo_;
  if (subsampled && (steps_ - 1) % static_cast<uint64_t>(params_.demo_subsampling) != 0)
  {
    return out;
  }
  if (restart_sequence_)
  {
    sequence_ = 0;
    restart_sequence_ = false;
  }
  ++sequence_;
  ardrone_protocol::NavdataPacket packet;
  if (bootstrap_)
  {
    packet = bootstrapNavdata(state_, sequence_);
  }
  else
  {
    NavdataContext c;
    c.state = state_;
    c.sequence = sequence_;
    c.ctrl_state_minor = ctrl_minor_;
    c.pcmd = pcmd_;
    c.pcmd_sequence = pcmd_sequence_;
    c.pcmd_time_s = pcmd_drone_time_s_;
    c.video_frame_number = sample.video_frame_number;
    c.heading_fusion_unwrapped_deg = heading_unwrapped_deg_;
    c.watchdog_ms = ever_commanded_ ? static_cast<int32_t>(std::min(silent_s * 1000.0, 2.0e9)) : 0;
    uint32_t options = demo_ ? navdata_options_ : 0xFFFFFFFFu;
    if (ardrone1())
    {
      options &= kArdrone1NavdataOptions;  // the blocks a 1.0 firmware sends
    }
    packet = composeNavdata(sample, sim_->truth(), sim_->params().motion, c, options);
  }
  out.navdata = ardrone_protocol::encodeNavdata(packet);
  ++counters_.navdata_packets;
  return out;
}

void DroneFirmware::updateState(const ardrone_sim::SensorSample& sample)
{
  uint32_t w = sample.state_word;
  if (ack_)
  {
    w |= ardrone_protocol::kStateCommandAck;
  }
  if (bootstrap_)
  {
    w |= ardrone_protocol::kStateNavdataBootstrap;
  }
  else if (demo_)
  {
    w |= ardrone_protocol::kStateNavdataDemo;
  }
  if (com_lost_)
  {
    w |= ardrone_protocol::kStateComLost;
  }
  if (com_watchdog_)
  {
    w |= ardrone_protocol::kStateComWatchdog;
  }
  state_ = w;

  // Minor states of docs/PROTOCOL.md §4.4.
  switch (sample.flight_state)
  {
    case ardrone_sim::FlightState::kHovering:
      ctrl_minor_ = com_watchdog_ || com_lost_ ? 8 : 0;  // LOST_COM
      break;
    case ardrone_sim::FlightState::kTakingOff:
      ctrl_minor_ = 1;  // AUTO
      break;
    default:
      ctrl_minor_ = 0;  // FLYING OK, LANDING CLOSED_LOOP, LANDED, DEFAULT
      break;
  }

  if (sample.has_magnetometer)
  {
    const double heading_deg = -sample.magneto_heading_rad * kRadToDeg;  // clockwise, as the drone
    if (have_heading_)
    {
      heading_unwrapped_deg_ += std::remainder(heading_deg - last_heading_deg_, 360.0);
    }
    else
    {
      heading_unwrapped_deg_ = heading_deg;
      have_heading_ = true;
    }
    last_heading_deg_ = heading_deg;
  }
}

}  // namespace ardrone_emulator
