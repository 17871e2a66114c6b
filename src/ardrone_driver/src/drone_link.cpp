#include "ardrone_driver/drone_link.h"

#include <cmath>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace ardrone_driver
{
namespace
{
std::string boolText(bool v)
{
  return v ? "TRUE" : "FALSE";
}

// Locale-independent shortest decimal text of a double, as config values are sent.
std::string numberText(double v)
{
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(7);
  s << v;
  return s.str();
}

bool isConfigId(const std::string& id)
{
  if (id.size() != 8)
  {
    return false;
  }
  for (char c : id)
  {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')))
    {
      return false;
    }
  }
  return true;
}

void require(bool ok, const std::string& message)
{
  if (!ok)
  {
    throw std::invalid_argument(message);
  }
}

const char* kVideoChannelKey = "video:video_channel";
const char* kNavdataDemoKey = "general:navdata_demo";
}  // namespace

const char* toString(LinkState state)
{
  switch (state)
  {
    case LinkState::kWaiting:
      return "waiting";
    case LinkState::kBootstrap:
      return "bootstrap";
    case LinkState::kConfiguring:
      return "configuring";
    case LinkState::kConnected:
      return "connected";
    case LinkState::kLost:
      return "lost";
  }
  return "unknown";
}

void DroneLink::Params::validate() const
{
  require(model == 1 || model == 2, "model must be 1 (AR.Drone 1.0) or 2 (AR.Drone 2.0), got " + std::to_string(model));
  require(link_lost_timeout_s > 0.05 && link_lost_timeout_s <= 10.0,
          "link_lost_timeout_s must be in (0.05, 10] s, got " + std::to_string(link_lost_timeout_s));
  require(navdata_retrigger_period_s > 0.0 && navdata_retrigger_period_s <= 5.0,
          "navdata_retrigger_period_s must be in (0, 5] s, got " + std::to_string(navdata_retrigger_period_s));
  require(cmd_vel_timeout_s > 0.0 && cmd_vel_timeout_s <= 10.0,
          "cmd_vel_timeout_s must be in (0, 10] s, got " + std::to_string(cmd_vel_timeout_s));
  require(emergency_toggle_timeout_s > 0.0 && emergency_toggle_timeout_s <= 10.0,
          "emergency_toggle_timeout_s must be in (0, 10] s, got " + std::to_string(emergency_toggle_timeout_s));
  require(navdata_options >= 0 && navdata_options <= 0x3FFFFFFF,
          "navdata_options must be a bitmask in [0, 0x3FFFFFFF], got " + std::to_string(navdata_options));
  // Accepted ranges of the drone's config keys (docs/PROTOCOL.md §3.2).
  require(ardrone_protocol::eulerAngleMaxAccepted(euler_angle_max_rad),
          "euler_angle_max_rad must be in (0, 0.52] rad (the Developer Guide's limit), got " +
              std::to_string(euler_angle_max_rad));
  require(ardrone_protocol::controlVzMaxAccepted(control_vz_max_mm_s),
          "control_vz_max_mm_s must be in [200, 2000] mm/s, got " + std::to_string(control_vz_max_mm_s));
  require(ardrone_protocol::controlYawAccepted(control_yaw_rad_s),
          "control_yaw_rad_s must be in [0.7, 6.11] rad/s, got " + std::to_string(control_yaw_rad_s));
  require(ardrone_protocol::altitudeMaxAccepted(altitude_max_mm),
          "altitude_max_mm must be in [500, 100000] mm, got " + std::to_string(altitude_max_mm));
  const int channels = ardrone_protocol::videoChannelCount(model);
  require(video_channel >= 0 && video_channel < channels,
          "video_channel must be in [0, " + std::to_string(channels - 1) + "] for AR.Drone " + std::to_string(model) +
              ".0, got " + std::to_string(video_channel));
  if (model == 2)
  {
    require(video_codec >= ardrone_protocol::kCodecFirst20 && video_codec <= ardrone_protocol::kCodecLast20,
            "video_codec must be an AR.Drone 2.0 codec in [0x80, 0x88] (129 = H264_360P), got " +
                std::to_string(video_codec));
  }
  else
  {
    require(video_codec == ardrone_protocol::kCodecUvlc || video_codec == ardrone_protocol::kCodecP264,
            "video_codec must be 32 (UVLC) or 64 (P264) for AR.Drone 1.0, got " + std::to_string(video_codec));
  }
  require(codec_fps >= 1 && codec_fps <= 60, "codec_fps must be in [1, 60], got " + std::to_string(codec_fps));
  require(isConfigId(session_id), "session_id must be 8 lowercase hex digits, got '" + session_id + "'");
  require(isConfigId(user_id), "user_id must be 8 lowercase hex digits, got '" + user_id + "'");
  require(isConfigId(application_id), "application_id must be 8 lowercase hex digits, got '" + application_id + "'");
  handshake.validate();
}

DroneLink::DroneLink(const Params& params) : params_(params), handshake_(params.handshake)
{
  params_.validate();
}

void DroneLink::event(LinkEvent::Type type, const std::string& detail)
{
  events_.push_back(LinkEvent{type, detail});
}

std::vector<LinkEvent> DroneLink::takeEvents()
{
  std::vector<LinkEvent> out;
  out.swap(events_);
  return out;
}

std::vector<ConfigEntry> DroneLink::startupConfig() const
{
  const bool ids = params_.use_multiconfig;
  std::vector<ConfigEntry> c;
  // Leave bootstrap first (a COMMON key, no ids needed).
  c.push_back({kNavdataDemoKey, boolText(params_.navdata_demo), false});
  if (ids)
  {
    c.push_back({"custom:session_id", params_.session_id, true});
    c.push_back({"custom:profile_id", params_.user_id, true});
    c.push_back({"custom:application_id", params_.application_id, true});
  }
  if (params_.navdata_demo)
  {
    c.push_back({"general:navdata_options", std::to_string(params_.navdata_options), ids});
  }
  // outdoor first: it selects which indoor_/outdoor_ copies the following three keys land in.
  c.push_back({"control:outdoor", boolText(params_.outdoor), ids});
  c.push_back({"control:flight_without_shell", boolText(params_.flight_without_shell), ids});
  c.push_back({"control:euler_angle_max", numberText(params_.euler_angle_max_rad), ids});
  c.push_back({"control:control_vz_max", numberText(params_.control_vz_max_mm_s), ids});
  c.push_back({"control:control_yaw", numberText(params_.control_yaw_rad_s), ids});
  c.push_back({"control:altitude_max", std::to_string(params_.altitude_max_mm), ids});
  c.push_back({kVideoChannelKey, std::to_string(params_.video_channel), ids});
  if (ids)
  {
    // Writable only in a custom (multiconfig) session.
    c.push_back({"video:video_codec", std::to_string(params_.video_codec), true});
    c.push_back({"video:codec_fps", std::to_string(params_.codec_fps), true});
  }
  return c;
}

void DroneLink::queueStartupConfig()
{
  handshake_.clear();
  for (const ConfigEntry& e : startupConfig())
  {
    handshake_.enqueue(e);
  }
  requested_channel_ = params_.video_channel;
  startup_config_pending_ = true;
}

ardrone_protocol::NavdataStatus DroneLink::onNavdataDatagram(const uint8_t* data, size_t size, double now_s,
                                                             ardrone_protocol::NavdataPacket& out)
{
  const ardrone_protocol::NavdataStatus status = receiver_.receive(data, size, out);
  if (status != ardrone_protocol::NavdataStatus::kOk)
  {
    return status;
  }
  const bool first = !have_navdata_;
  if (first || lost_)
  {
    event(LinkEvent::Type::kLinkUp, first ? "first navdata" : "navdata back after a loss");
    if (lost_)
    {
      // Whatever cmd_vel was current before or during the loss is stale now.
      have_cmd_ = false;
      pcmd_ = ardrone_protocol::hoverPcmd();
      handshake_.restart();
    }
    lost_ = false;
  }
  have_navdata_ = true;
  last_navdata_s_ = now_s;
  last_state_ = out.state;
  handshake_.onNavdataState(out.state);

  const bool bootstrap = (out.state & ardrone_protocol::kStateNavdataBootstrap) != 0;
  if (first)
  {
    queueStartupConfig();
  }
  else if (bootstrap && !startup_config_pending_ && now_s - startup_config_done_s_ > 1.0)
  {
    event(LinkEvent::Type::kDroneRestarted, "navdata is in bootstrap mode again: sending the configuration again");
    queueStartupConfig();
  }

  const bool emergency = (out.state & ardrone_protocol::kStateEmergency) != 0;
  if (select_ && emergency != emergency_at_toggle_)
  {
    select_ = false;
  }
  if (emergency)
  {
    start_ = false;  // never re-take off by itself after an emergency recovery
  }
  return status;
}

DroneLink::TickOutput DroneLink::tick(double now_s)
{
  TickOutput out;
  const bool alive = have_navdata_ && now_s - last_navdata_s_ < params_.link_lost_timeout_s;
  if (have_navdata_ && !alive && !lost_)
  {
    lost_ = true;
    have_cmd_ = false;
    pcmd_ = ardrone_protocol::hoverPcmd();
    receiver_.resetSequence();
    event(LinkEvent::Type::kLinkLost, "no navdata for " + numberText(now_s - last_navdata_s_) + " s");
  }
  if (!alive && now_s - last_trigger_s_ >= params_.navdata_retrigger_period_s)
  {
    out.send_navdata_trigger = true;
    last_trigger_s_ = now_s;
  }
  if (have_cmd_ && now_s - cmd_time_s_ > params_.cmd_vel_timeout_s)
  {
    have_cmd_ = false;
    pcmd_ = ardrone_protocol::hoverPcmd();
    event(LinkEvent::Type::kCmdVelTimeout, "no cmd_vel for " + numberText(params_.cmd_vel_timeout_s) + " s: hover");
  }
  if (select_ && now_s - select_since_s_ > params_.emergency_toggle_timeout_s)
  {
    select_ = false;
  }

  out.commands.push_back(encoder_.ref(start_, select_));
  // While the link is lost nothing moves the drone; after it, only a cmd_vel received afterwards.
  out.commands.push_back(encoder_.pcmd(have_cmd_ && !lost_ ? pcmd_ : ardrone_protocol::hoverPcmd()));
  const bool bootstrap = (last_state_ & ardrone_protocol::kStateNavdataBootstrap) != 0;
  if (alive && (last_state_ & ardrone_protocol::kStateComWatchdog) != 0 && !bootstrap)
  {
    out.commands.push_back(encoder_.comwdg());
  }
  for (const OneShot& o : one_shots_)
  {
    switch (o.kind)
    {
      case OneShot::Kind::kFlatTrim:
        out.commands.push_back(encoder_.ftrim());
        break;
      case OneShot::Kind::kCalibrateMagnetometer:
        out.commands.push_back(encoder_.calib(0));
        break;
      case OneShot::Kind::kLed:
        out.commands.push_back(encoder_.led(o.animation, o.frequency_hz, o.duration));
        break;
      case OneShot::Kind::kConfigDump:
        out.commands.push_back(encoder_.ctrl(ardrone_protocol::kCtrlConfigGet));
        break;
    }
  }
  one_shots_.clear();

  if (alive)
  {
    const ConfigHandshake::Output h = handshake_.poll(now_s);
    if (h.action == ConfigHandshake::Action::kSendConfig)
    {
      if (h.entry.with_ids)
      {
        out.commands.push_back(encoder_.configIds(params_.session_id, params_.user_id, params_.application_id));
      }
      out.commands.push_back(encoder_.config(h.entry.key, h.entry.value));
    }
    else if (h.action == ConfigHandshake::Action::kSendAckCtrl)
    {
      out.commands.push_back(encoder_.ctrl(ardrone_protocol::kCtrlAck));
    }
    for (const ConfigHandshake::Result& r : handshake_.takeResults())
    {
      const std::string what = r.entry.key + " = " + r.entry.value;
      if (!r.acknowledged)
      {
        event(LinkEvent::Type::kConfigFailed,
              what + " not acknowledged after " + std::to_string(r.attempts) + " tries");
        continue;
      }
      event(LinkEvent::Type::kConfigAcked, what);
      if (r.entry.key == kVideoChannelKey)
      {
        active_channel_ = std::stoi(r.entry.value);
        event(LinkEvent::Type::kVideoChannelChanged, r.entry.value);
      }
    }
    if (startup_config_pending_ && !handshake_.busy())
    {
      startup_config_pending_ = false;
      startup_config_done_s_ = now_s;
    }
  }
  return out;
}

bool DroneLink::setVelocity(const ardrone_protocol::VelocityCommand& cmd, double now_s)
{
  if (!ardrone_protocol::isFinite(cmd))
  {
    have_cmd_ = false;
    pcmd_ = ardrone_protocol::hoverPcmd();
    return false;
  }
  pcmd_ = ardrone_protocol::cmdVelToPcmd(cmd);
  have_cmd_ = pcmd_.flag != 0;
  cmd_time_s_ = now_s;
  return true;
}

void DroneLink::takeoff()
{
  start_ = true;
}

void DroneLink::land()
{
  start_ = false;
}

void DroneLink::toggleEmergency(double now_s)
{
  select_ = true;
  emergency_at_toggle_ = (last_state_ & ardrone_protocol::kStateEmergency) != 0;
  select_since_s_ = now_s;
}

bool DroneLink::flatTrim()
{
  if ((last_state_ & ardrone_protocol::kStateFlying) != 0)
  {
    return false;
  }
  one_shots_.push_back({OneShot::Kind::kFlatTrim, 0, 0.0f, 0});
  return true;
}

bool DroneLink::calibrateMagnetometer()
{
  if ((last_state_ & ardrone_protocol::kStateFlying) == 0)
  {
    return false;
  }
  one_shots_.push_back({OneShot::Kind::kCalibrateMagnetometer, 0, 0.0f, 0});
  return true;
}

void DroneLink::setLedAnimation(int animation, float frequency_hz, int duration_s)
{
  one_shots_.push_back({OneShot::Kind::kLed, animation, frequency_hz, duration_s});
}

bool DroneLink::setFlightAnimation(int animation, int duration_ms)
{
  const int default_ms = ardrone_protocol::flightAnimationDefaultDurationMs(animation);
  if (default_ms < 0 || duration_ms < 0)
  {
    return false;
  }
  const int ms = duration_ms == 0 ? default_ms : duration_ms;
  handshake_.enqueue(
      {"control:flight_anim", std::to_string(animation) + "," + std::to_string(ms), params_.use_multiconfig});
  return true;
}

bool DroneLink::setVideoChannel(int channel)
{
  if (channel < 0 || channel >= channelCount())
  {
    return false;
  }
  requested_channel_ = channel;
  handshake_.enqueue({kVideoChannelKey, std::to_string(channel), params_.use_multiconfig});
  return true;
}

void DroneLink::toggleCamera()
{
  const int current = requested_channel_ >= 0 ? requested_channel_ : params_.video_channel;
  setVideoChannel((current + 1) % channelCount());
}

void DroneLink::requestConfigDump()
{
  one_shots_.push_back({OneShot::Kind::kConfigDump, 0, 0.0f, 0});
}

LinkState DroneLink::state(double now_s) const
{
  if (!have_navdata_)
  {
    return LinkState::kWaiting;
  }
  if (lost_ || now_s - last_navdata_s_ >= params_.link_lost_timeout_s)
  {
    return LinkState::kLost;
  }
  if ((last_state_ & ardrone_protocol::kStateNavdataBootstrap) != 0)
  {
    return LinkState::kBootstrap;
  }
  if (startup_config_pending_)
  {
    return LinkState::kConfiguring;
  }
  return LinkState::kConnected;
}

}  // namespace ardrone_driver
