#include "ardrone_protocol/uvlc_video_server.h"

#include <cmath>
#include <stdexcept>

#include "ardrone_protocol/ardrone1_camera.h"

namespace ardrone_protocol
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
    ardrone_protocol::Endpoint from;
    if (socket_.receive(buffer, sizeof(buffer), size, from, wait) != ardrone_protocol::IoResult::kData)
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
  const std::vector<uint8_t>* datagram = &last_;
  bool lost = false;
  if (filter_)
  {
    filtered_ = last_;
    lost = !filter_(filtered_);
    datagram = &filtered_;
  }
  if (!lost && !socket_.sendTo(client_, datagram->data(), datagram->size()))
  {
    return false;
  }
  ++sent_;
  bytes_ += datagram->size();
  return true;
}

bool UvlcVideoServer::sendCameraImages(int channel, const uint8_t* front_rgb, int front_w, int front_h,
                                       const uint8_t* bottom_rgb, int bottom_w, int bottom_h, uint32_t frame_number)
{
  const bool need_front = channel != 1;
  const bool need_bottom = channel != 0;
  if ((need_front && (front_rgb == nullptr || front_w <= 0 || front_h <= 0)) ||
      (need_bottom && (bottom_rgb == nullptr || bottom_w <= 0 || bottom_h <= 0)))
  {
    throw std::invalid_argument("UvlcVideoServer: channel " + std::to_string(channel) +
                                " needs the images of the cameras it shows");
  }
  front_.assign(static_cast<size_t>(kArdrone1FrontWidthPx) * kArdrone1FrontHeightPx * 3, 0);
  bottom_.assign(static_cast<size_t>(kArdrone1BottomWidthPx) * kArdrone1BottomHeightPx * 3, 0);
  if (need_front)
  {
    resizeRgbArea(front_rgb, front_w, front_h, front_.data(), kArdrone1FrontWidthPx, kArdrone1FrontHeightPx,
                  static_cast<size_t>(kArdrone1FrontWidthPx) * 3);
  }
  if (need_bottom)
  {
    resizeRgbArea(bottom_rgb, bottom_w, bottom_h, bottom_.data(), kArdrone1BottomWidthPx, kArdrone1BottomHeightPx,
                  static_cast<size_t>(kArdrone1BottomWidthPx) * 3);
  }
  return sendPicture(channel, front_.data(), bottom_.data(), frame_number);
}

}  // namespace ardrone_protocol
