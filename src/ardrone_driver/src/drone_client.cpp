#include "ardrone_driver/drone_client.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <utility>

#include "ardrone_protocol/config_keys.h"

namespace ardrone_driver
{
using Level = ClientNotice::Level;
using Topic = ClientNotice::Topic;

std::string formatText(const char* fmt, ...)
{
  char buffer[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof(buffer), fmt, args);
  va_end(args);
  return buffer;
}

DroneClient::DroneClient(const DriverParams& params, Callbacks callbacks)
    : params_(params),
      callbacks_(std::move(callbacks)),
      start_(std::chrono::steady_clock::now()),
      navdata_ep_(ardrone_protocol::makeEndpoint(params.drone_ip, static_cast<uint16_t>(params.navdata_port))),
      at_ep_(ardrone_protocol::makeEndpoint(params.drone_ip, static_cast<uint16_t>(params.at_port))),
      video_ep_(ardrone_protocol::makeEndpoint(params.drone_ip, static_cast<uint16_t>(params.video_port))),
      control_ep_(ardrone_protocol::makeEndpoint(params.drone_ip, static_cast<uint16_t>(params.control_port))),
      link_(params.link)
{
  params_.validate();
  navdata_socket_.bind(params_.local_ip, static_cast<uint16_t>(params_.navdata_local_port));
  at_socket_.bind(params_.local_ip, static_cast<uint16_t>(params_.at_local_port));
  // As the SDK: a small send buffer keeps AT latency low; AT traffic marked as network control.
  at_socket_.setSendBuffer(256);
  at_socket_.setTos(0xE0);
}

DroneClient::~DroneClient()
{
  stop();
}

void DroneClient::start()
{
  if (running_.exchange(true))
  {
    return;
  }
  threads_.emplace_back(&DroneClient::navdataLoop, this);
  threads_.emplace_back(&DroneClient::atLoop, this);
  if (params_.link.model == 2)
  {
    threads_.emplace_back(&DroneClient::videoTcpLoop, this);
  }
  else
  {
    threads_.emplace_back(&DroneClient::videoUdpLoop, this);
  }
  if (params_.read_drone_config)
  {
    threads_.emplace_back(&DroneClient::controlLoop, this);
  }
}

void DroneClient::stop()
{
  running_ = false;
  for (std::thread& t : threads_)
  {
    t.join();
  }
  threads_.clear();
}

double DroneClient::monoNow() const
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double DroneClient::wallNow() const
{
  if (callbacks_.wall_clock)
  {
    return callbacks_.wall_clock();
  }
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void DroneClient::notify(Level level, Topic topic, const std::string& text, const char* throttle_key, double period_s)
{
  if (!callbacks_.notice)
  {
    return;
  }
  if (throttle_key)
  {
    std::lock_guard<std::mutex> lock(notice_mutex_);
    const double now = monoNow();
    auto it = last_notice_.find(throttle_key);
    if (it != last_notice_.end() && now - it->second < period_s)
    {
      return;
    }
    last_notice_[throttle_key] = now;
  }
  callbacks_.notice(ClientNotice{level, topic, text});
}

LinkState DroneClient::linkState() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return link_.state(monoNow());
}

int DroneClient::activeChannel() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return link_.activeVideoChannel();
}

bool DroneClient::setVelocity(const ardrone_protocol::VelocityCommand& cmd)
{
  std::lock_guard<std::mutex> lock(mutex_);
  return link_.setVelocity(cmd, monoNow());
}

void DroneClient::takeoff()
{
  std::lock_guard<std::mutex> lock(mutex_);
  link_.takeoff();
}

void DroneClient::land()
{
  std::lock_guard<std::mutex> lock(mutex_);
  link_.land();
}

void DroneClient::toggleEmergency()
{
  std::lock_guard<std::mutex> lock(mutex_);
  link_.toggleEmergency(monoNow());
}

void DroneClient::toggleCamera()
{
  std::lock_guard<std::mutex> lock(mutex_);
  link_.toggleCamera();
}

bool DroneClient::setVideoChannel(int channel)
{
  std::lock_guard<std::mutex> lock(mutex_);
  return link_.setVideoChannel(channel);
}

bool DroneClient::flatTrim()
{
  std::lock_guard<std::mutex> lock(mutex_);
  return link_.flatTrim();
}

void DroneClient::setLedAnimation(int animation, float frequency_hz, int duration_s)
{
  std::lock_guard<std::mutex> lock(mutex_);
  link_.setLedAnimation(animation, frequency_hz, duration_s);
}

bool DroneClient::setFlightAnimation(int animation, int duration_ms)
{
  std::lock_guard<std::mutex> lock(mutex_);
  return link_.setFlightAnimation(animation, duration_ms);
}

ClientStatus DroneClient::status() const
{
  ClientStatus s;
  {
    std::lock_guard<std::mutex> lock(video_mutex_);
    s.video = video_;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  s.now_s = monoNow();
  s.state = link_.state(s.now_s);
  s.have_navdata = link_.haveNavdata();
  s.navdata_age_s = s.have_navdata ? s.now_s - link_.lastNavdataTime() : -1.0;
  s.hovering = link_.hovering();
  s.active_channel = link_.activeVideoChannel();
  s.requested_channel = link_.requestedVideoChannel();
  s.drone_state = link_.lastDroneState();
  s.next_at_sequence = link_.nextAtSequence();
  s.navdata = link_.navdataStats();
  const ConfigHandshake& h = link_.handshake();
  s.config_acknowledged = h.acknowledgedCount();
  s.config_failed = h.failedCount();
  s.config_retries = h.retryCount();
  s.config_pending = h.pending();
  s.config_busy = h.busy();
  s.at_datagrams = at_datagrams_;
  s.at_send_errors = at_send_errors_;
  s.foreign_datagrams = foreign_datagrams_;
  s.navdata_delivered = navdata_delivered_;
  s.images_delivered = images_delivered_;
  s.firmware = firmware_;
  s.drone_name = drone_name_;
  s.have_battery = have_battery_;
  s.battery_percent = battery_percent_;
  s.battery_voltage = battery_voltage_;
  s.battery_low = battery_low_;
  return s;
}

}  // namespace ardrone_driver
