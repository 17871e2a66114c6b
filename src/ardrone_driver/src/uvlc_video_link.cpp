#include "ardrone_driver/uvlc_video_link.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ardrone_protocol/config_keys.h"

namespace ardrone_driver
{
void UvlcVideoLink::Params::validate() const
{
  if (!(wakeup_timeout_s > 0.0) || !std::isfinite(wakeup_timeout_s))
  {
    throw std::invalid_argument("UvlcVideoLink: wakeup_timeout_s = " + std::to_string(wakeup_timeout_s) +
                                " (must be positive)");
  }
  if (max_datagram_bytes < 64 || max_datagram_bytes > 65536)
  {
    throw std::invalid_argument("UvlcVideoLink: max_datagram_bytes = " + std::to_string(max_datagram_bytes) +
                                " (must be in [64, 65536])");
  }
  if (drone_port == 0)
  {
    throw std::invalid_argument("UvlcVideoLink: drone_port must not be 0");
  }
}

UvlcVideoLink::UvlcVideoLink(const Params& params) : params_(params)
{
  params_.validate();
  drone_ = ardrone_protocol::makeEndpoint(params_.drone_ip, params_.drone_port);
  socket_.bind(params_.local_ip, params_.local_port);
  buffer_.resize(params_.max_datagram_bytes);
}

UvlcVideoLink::Event UvlcVideoLink::poll(double now_s, double timeout_s, YuvPicture& out)
{
  const double silent_since = last_data_s_ < 0.0 ? -1e18 : last_data_s_;
  if (now_s - silent_since >= params_.wakeup_timeout_s && now_s - last_wakeup_s_ >= params_.wakeup_timeout_s)
  {
    // The SDK sends the wake-up when the socket opens and again after every read timeout.
    if (socket_.sendTo(drone_, &ardrone_protocol::kVideoWakeup, 1))
    {
      ++wakeups_;
    }
    last_wakeup_s_ = now_s;
  }
  size_t size = 0;
  ardrone_protocol::Endpoint from;
  const ardrone_protocol::IoResult r =
      socket_.receive(buffer_.data(), buffer_.size(), size, from, std::max(0.0, timeout_s));
  if (r == ardrone_protocol::IoResult::kTimeout)
  {
    return Event::kNothing;
  }
  if (r != ardrone_protocol::IoResult::kData)
  {
    return Event::kSocketError;
  }
  if (from != drone_)
  {
    ++foreign_;
    return Event::kForeign;
  }
  ++datagrams_;
  bytes_ += size;
  last_data_s_ = now_s;
  switch (decoder_.decode(buffer_.data(), size, out))
  {
    case UvlcStatus::kPicture:
      return Event::kPicture;
    case UvlcStatus::kIncomplete:
      return Event::kIncomplete;
    case UvlcStatus::kDropped:
      break;
  }
  return Event::kDropped;
}

}  // namespace ardrone_driver
