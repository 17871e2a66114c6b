#include "ardrone_driver/uvlc_video_server.h"

#include <cmath>
#include <stdexcept>

#include "ardrone_driver/ardrone1_camera.h"

namespace ardrone_driver
{
void UvlcVideoServer::Params::validate() const
{
  UvlcEncoder::Params{quant}.validate();
  if (!(client_timeout_s >= 0.0) || !std::isfinite(client_timeout_s))
  {
    throw std::invalid_argument("UvlcVideoServer: client_timeout_s = " + std::to_string(client_timeout_s) +
                                " (must be >= 0)");
  }
}

UvlcVideoServer::UvlcVideoServer(const Params& params) : params_(params), encoder_(UvlcEncoder::Params{params.quant})
{
  params_.validate();
  socket_.bind(params_.bind_ip, params_.port);
}

bool UvlcVideoServer::pollWakeup(double now_s, double timeout_s)
{
  bool woke = false;
  uint8_t buffer[64];
  double wait = timeout_s;
  while (true)
  {
    size_t size = 0;
    Endpoint from;
    if (socket_.receive(buffer, sizeof(buffer), size, from, wait) != IoResult::kData)
    {
      break;
    }
    wait = 0.0;
    if (size == 1 && (buffer[0] == 0x01 || buffer[0] == 0x02))
    {
      client_ = from;
      has_client_ = true;
      last_wakeup_s_ = now_s;
      ++wakeups_;
      woke = true;
    }
  }
  if (has_client_ && params_.client_timeout_s > 0.0 && now_s - last_wakeup_s_ > params_.client_timeout_s)
  {
    has_client_ = false;
  }
  return woke;
}

bool UvlcVideoServer::sendPicture(int channel, const uint8_t* front_rgb, const uint8_t* bottom_rgb,
                                  uint32_t frame_number)
{
  int width = 0;
  int height = 0;
  composeArdrone1Picture(channel, front_rgb, bottom_rgb, picture_, width, height);
  if (!has_client_)
  {
    return false;
  }
  last_ = encoder_.encodeRgb(picture_.data(), width, height, static_cast<size_t>(width) * 3, frame_number);
  if (!socket_.sendTo(client_, last_.data(), last_.size()))
  {
    return false;
  }
  ++sent_;
  bytes_ += last_.size();
  return true;
}

}  // namespace ardrone_driver
