// DroneClient's navdata, AT and control threads.
#include <cstdlib>
#include <string>
#include <vector>

#include "ardrone_driver/drone_client.h"
#include "ardrone_protocol/config_keys.h"

namespace ardrone_driver
{
using Level = ClientNotice::Level;
using Topic = ClientNotice::Topic;

void DroneClient::navdataLoop()
{
  std::vector<uint8_t> buffer(ardrone_protocol::kNavdataMaxBytes + 1);
  while (running_)
  {
    size_t size = 0;
    ardrone_protocol::Endpoint from;
    const ardrone_protocol::IoResult r = navdata_socket_.receive(buffer.data(), buffer.size(), size, from, 0.05);
    if (r == ardrone_protocol::IoResult::kError)
    {
      // ECONNREFUSED while nobody listens on the drone's navdata port: the trigger is re-sent.
      notify(Level::kDebug, Topic::kNavdata, "navdata socket: " + navdata_socket_.lastError(), "navdata socket");
      continue;
    }
    if (r != ardrone_protocol::IoResult::kData)
    {
      continue;
    }
    const double arrival = wallNow();
    if (from != navdata_ep_)
    {
      ++foreign_datagrams_;
      notify(Level::kWarn, Topic::kNavdata,
             formatText("ignoring a %zu-byte datagram from %s: navdata comes from %s", size, from.toString().c_str(),
                        navdata_ep_.toString().c_str()),
             "foreign navdata");
      continue;
    }
    ardrone_protocol::NavdataPacket packet;
    ardrone_protocol::NavdataStatus status = ardrone_protocol::NavdataStatus::kOk;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      status = link_.onNavdataDatagram(buffer.data(), size, monoNow(), packet);
    }
    if (status != ardrone_protocol::NavdataStatus::kOk)
    {
      notify(Level::kWarn, Topic::kNavdata,
             formatText("dropped a %zu-byte navdata datagram: %s", size, toString(status)), "navdata dropped");
      continue;
    }
    trackBattery(packet);
    if (callbacks_.navdata)
    {
      callbacks_.navdata(packet, arrival);
    }
    ++navdata_delivered_;
  }
}

void DroneClient::trackBattery(const ardrone_protocol::NavdataPacket& p)
{
  if (!p.demo && !p.raw_measures)
  {
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  have_battery_ = have_battery_ || p.demo.has_value();
  if (p.demo)
  {
    battery_percent_ = static_cast<float>(p.demo->battery_percent);
  }
  if (p.raw_measures)
  {
    battery_voltage_ = static_cast<float>(p.raw_measures->vbat_raw_mv * 1e-3);
  }
  battery_low_ = p.hasState(ardrone_protocol::kStateVbatLow);
}

void DroneClient::atLoop()
{
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(params_.at_period_s));
  auto next = std::chrono::steady_clock::now();
  while (running_)
  {
    DroneLink::TickOutput out;
    std::vector<LinkEvent> events;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      out = link_.tick(monoNow());
      events = link_.takeEvents();
    }
    for (const std::string& d : ardrone_protocol::packDatagrams(out.commands))
    {
      if (at_socket_.sendTo(at_ep_, reinterpret_cast<const uint8_t*>(d.data()), d.size()))
      {
        ++at_datagrams_;
      }
      else
      {
        ++at_send_errors_;
        notify(Level::kWarn, Topic::kLink, "AT send failed: " + at_socket_.lastError(), "AT send");
      }
    }
    if (out.send_navdata_trigger && !navdata_socket_.sendTo(navdata_ep_, ardrone_protocol::kNavdataTrigger,
                                                            sizeof(ardrone_protocol::kNavdataTrigger)))
    {
      notify(Level::kWarn, Topic::kLink, "navdata trigger failed: " + navdata_socket_.lastError(), "trigger");
    }
    handleEvents(events);
    next += period;
    const auto now = std::chrono::steady_clock::now();
    if (next < now - std::chrono::seconds(1))
    {
      next = now;  // we were suspended: do not burst to catch up
    }
    std::this_thread::sleep_until(next);
  }
}

void DroneClient::handleEvents(const std::vector<LinkEvent>& events)
{
  const char* ip = params_.drone_ip.c_str();
  for (const LinkEvent& e : events)
  {
    switch (e.type)
    {
      case LinkEvent::Type::kLinkUp:
        notify(Level::kInfo, Topic::kLink, formatText("navdata from %s: %s", ip, e.detail.c_str()));
        break;
      case LinkEvent::Type::kLinkLost:
        notify(Level::kError, Topic::kLink,
               formatText("link to %s lost (%s): hovering, re-sending the navdata trigger", ip, e.detail.c_str()));
        break;
      case LinkEvent::Type::kDroneRestarted:
        config_dump_wanted_ = true;
        notify(Level::kWarn, Topic::kLink, e.detail);
        break;
      case LinkEvent::Type::kConfigAcked:
        notify(Level::kDebug, Topic::kConfig, "acknowledged: " + e.detail);
        break;
      case LinkEvent::Type::kConfigFailed:
        notify(Level::kWarn, Topic::kConfig, e.detail);
        break;
      case LinkEvent::Type::kCmdVelTimeout:
        notify(Level::kDebug, Topic::kLink, e.detail);
        break;
      case LinkEvent::Type::kVideoChannelChanged:
        notify(Level::kInfo, Topic::kVideo,
               formatText("active camera: %s (video_channel %s acknowledged)",
                          ardrone_protocol::videoChannelName(std::atoi(e.detail.c_str())), e.detail.c_str()));
        break;
    }
  }
}

void DroneClient::controlLoop()
{
  while (running_)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!config_dump_wanted_ || linkState() != LinkState::kConnected)
    {
      continue;
    }
    config_dump_wanted_ = false;
    ardrone_protocol::TcpClient tcp;
    if (!tcp.connect(control_ep_, 1.0))
    {
      notify(Level::kWarn, Topic::kConfig,
             formatText("cannot read the drone configuration on TCP %s: %s", control_ep_.toString().c_str(),
                        tcp.lastError().c_str()));
      continue;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      link_.requestConfigDump();
    }
    std::string dump;
    std::vector<uint8_t> buffer(4096);
    const double deadline = monoNow() + 2.0;
    while (running_ && monoNow() < deadline && dump.find('\0') == std::string::npos && dump.size() < (1u << 16))
    {
      size_t size = 0;
      const ardrone_protocol::IoResult r = tcp.receive(buffer.data(), buffer.size(), size, 0.1);
      if (r == ardrone_protocol::IoResult::kData)
      {
        dump.append(reinterpret_cast<const char*>(buffer.data()), size);
      }
      else if (r != ardrone_protocol::IoResult::kTimeout)
      {
        break;
      }
    }
    const std::string firmware = ardrone_protocol::findConfigValue(dump, "general:num_version_soft");
    const std::string name = ardrone_protocol::findConfigValue(dump, "general:ardrone_name");
    if (firmware.empty())
    {
      notify(Level::kWarn, Topic::kConfig,
             formatText("the configuration dump (%zu bytes) holds no general:num_version_soft", dump.size()));
      continue;
    }
    float battery = 0.0f;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      firmware_ = firmware;
      drone_name_ = name;
      battery = battery_percent_;
    }
    notify(Level::kInfo, Topic::kConfig,
           formatText("connected to '%s' (AR.Drone %d.0, firmware %s), battery %.0f%%", name.c_str(),
                      params_.link.model, firmware.c_str(), battery));
    if (firmware[0] == '0')
    {
      notify(Level::kWarn, Topic::kConfig,
             formatText("firmware %s looks like a pre-release (starts with 0)", firmware.c_str()));
    }
  }
}

}  // namespace ardrone_driver
