#include "ardrone_emulator/fault_injection.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace ardrone_emulator
{
NavdataFaults::NavdataFaults(Emulator* emulator, std::string foreign_ip)
    : emulator_(emulator), foreign_ip_(std::move(foreign_ip))
{
  if (emulator_ == nullptr)
  {
    throw std::invalid_argument("NavdataFaults: no emulator");
  }
  emulator_->setNavdataFilter([this](std::vector<uint8_t>& datagram) { return filter(datagram); });
}

void NavdataFaults::setOverride(std::function<void(ardrone_protocol::NavdataPacket&)> f)
{
  std::lock_guard<std::mutex> lock(mutex_);
  override_ = std::move(f);
}

void NavdataFaults::setPaused(bool paused)
{
  std::lock_guard<std::mutex> lock(mutex_);
  paused_ = paused;
}

void NavdataFaults::replaceNext(const std::vector<uint8_t>& bytes, int count)
{
  std::lock_guard<std::mutex> lock(mutex_);
  for (int i = 0; i < count; ++i)
  {
    replacements_.push_back(bytes);
  }
}

bool NavdataFaults::filter(std::vector<uint8_t>& datagram)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (paused_)
  {
    ++counters_.paused;
    return false;
  }
  if (!replacements_.empty())
  {
    datagram = std::move(replacements_.front());
    replacements_.pop_front();
    ++counters_.replaced;
    return true;
  }
  if (override_)
  {
    ardrone_protocol::NavdataPacket packet;
    if (ardrone_protocol::decodeNavdata(datagram.data(), datagram.size(), packet) ==
        ardrone_protocol::NavdataStatus::kOk)
    {
      override_(packet);
      datagram = ardrone_protocol::encodeNavdata(packet);
      ++counters_.overridden;
    }
  }
  return true;
}

bool NavdataFaults::sendForeign(const std::vector<uint8_t>& bytes, ForeignSource source)
{
  const std::optional<ardrone_protocol::Endpoint> client = emulator_->status().navdata_client;
  if (!client)
  {
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  UdpPort& socket = source == ForeignSource::kOtherPort ? other_port_ : other_address_;
  if (socket.fd() < 0)
  {
    if (source == ForeignSource::kOtherPort)
    {
      socket.bind(emulator_->params().bind_ip, 0);
    }
    else
    {
      socket.bind(foreign_ip_, emulator_->navdataPort());
    }
  }
  const bool sent = socket.sendTo(*client, bytes.data(), bytes.size());
  counters_.foreign_sent += sent ? 1 : 0;
  return sent;
}

NavdataFaults::Counters NavdataFaults::counters() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

VideoFaults::VideoFaults(Emulator* emulator)
{
  if (emulator == nullptr || emulator->droneModel() != 1)
  {
    throw std::invalid_argument("VideoFaults: needs an emulated AR.Drone 1.0 (drone_model 1: UDP video)");
  }
  emulator->setVideoFilter([this](std::vector<uint8_t>& datagram) { return filter(datagram); });
}

void VideoFaults::replaceEvery(int n, const std::vector<uint8_t>& bytes)
{
  if (n < 0)
  {
    throw std::invalid_argument("VideoFaults::replaceEvery: n = " + std::to_string(n) + " (must be >= 0)");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  every_ = n;
  garbage_ = bytes;
  seen_ = 0;
}

void VideoFaults::setPaused(bool paused)
{
  std::lock_guard<std::mutex> lock(mutex_);
  paused_ = paused;
}

bool VideoFaults::filter(std::vector<uint8_t>& datagram)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (paused_)
  {
    ++counters_.paused;
    return false;
  }
  if (every_ > 0 && ++seen_ % static_cast<uint64_t>(every_) == 0)
  {
    datagram = garbage_;
    ++counters_.replaced;
  }
  return true;
}

VideoFaults::Counters VideoFaults::counters() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

}  // namespace ardrone_emulator
