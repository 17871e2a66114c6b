// DroneClient's video threads: AR.Drone 2.0 TCP PaVE + H.264, AR.Drone 1.0 UDP UVLC.
#include <limits>

#include "ardrone_driver/ardrone1_camera.h"
#include "ardrone_driver/drone_client.h"
#include "ardrone_driver/uvlc_video_link.h"

namespace ardrone_driver
{
using Level = ClientNotice::Level;
using Topic = ClientNotice::Topic;

void DroneClient::videoTcpLoop()
{
  ardrone_protocol::PaveParser::Params pave_params;
  pave_params.max_payload_bytes = static_cast<size_t>(params_.video_max_payload_bytes);
  ardrone_protocol::PaveParser parser(pave_params);
  VideoDecoder decoder;
  ardrone_protocol::TcpClient tcp;
  std::vector<uint8_t> buffer(1 << 16);
  double last_attempt = -1e9;
  double last_data = 0.0;
  while (running_)
  {
    const double now = monoNow();
    const LinkState state = linkState();
    if (state == LinkState::kLost && tcp.connected())
    {
      tcp.close();
      notify(Level::kWarn, Topic::kVideo, "link lost: video connection closed, reconnecting");
    }
    if (!tcp.connected())
    {
      {
        std::lock_guard<std::mutex> lock(video_mutex_);
        video_.connected = false;
      }
      // Reconnect once navdata is back: a lost drone cannot stream either.
      if (state == LinkState::kLost || now - last_attempt < params_.video_reconnect_period_s)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      last_attempt = now;
      if (!tcp.connect(video_ep_, 1.0))
      {
        notify(Level::kWarn, Topic::kVideo, "video: " + tcp.lastError(), "video connect");
        continue;
      }
      notify(Level::kInfo, Topic::kVideo, "video stream connected (TCP " + video_ep_.toString() + ")");
      parser.reset();
      decoder.reset();  // wait for an IDR: no garbage after a reconnect
      last_data = monoNow();
      std::lock_guard<std::mutex> lock(video_mutex_);
      video_.connected = true;
      ++video_.connects;
      continue;
    }
    size_t size = 0;
    const ardrone_protocol::IoResult r = tcp.receive(buffer.data(), buffer.size(), size, 0.05);
    if (r == ardrone_protocol::IoResult::kData)
    {
      last_data = monoNow();
      parser.feed(buffer.data(), size, wallNow());
      {
        std::lock_guard<std::mutex> lock(video_mutex_);
        video_.bytes += size;
      }
      ardrone_protocol::PaveFrame frame;
      while (parser.next(frame))
      {
        handleFrame(frame, decoder);
      }
      std::lock_guard<std::mutex> lock(video_mutex_);
      for (size_t i = 0; i < video_.pave_errors.size(); ++i)
      {
        video_.pave_errors[i] = parser.errorCount(static_cast<ardrone_protocol::PaveError>(i));
      }
      for (size_t i = 0; i < video_.decode.size(); ++i)
      {
        video_.decode[i] = decoder.count(static_cast<VideoDecodeStatus>(i));
      }
      video_.frames = parser.framesParsed();
    }
    else if (r == ardrone_protocol::IoResult::kTimeout)
    {
      if (monoNow() - last_data > params_.video_timeout_s)
      {
        notify(Level::kWarn, Topic::kVideo, formatText("no video for %.1f s: reconnecting", params_.video_timeout_s));
        tcp.close();
      }
    }
    else
    {
      notify(Level::kWarn, Topic::kVideo,
             "video connection " +
                 (r == ardrone_protocol::IoResult::kClosed ? std::string("closed by the drone") : tcp.lastError()) +
                 ": reconnecting",
             "video closed");
      tcp.close();
    }
  }
}

void DroneClient::handleFrame(const ardrone_protocol::PaveFrame& frame, VideoDecoder& decoder)
{
  DecodedImage image;
  const VideoDecodeStatus status = decoder.decode(frame, image);
  if (status == VideoDecodeStatus::kImage)
  {
    const int channel = activeChannel();
    if (channel != 0 && channel != 1)
    {
      // Before video:video_channel is acknowledged the camera is unknown: better no image than a
      // bottom image labelled front.
      std::lock_guard<std::mutex> lock(video_mutex_);
      ++video_.unlabelled;
      return;
    }
    deliverImage(image, channel == 1, true);
  }
  else if (status == VideoDecodeStatus::kDecodeError || status == VideoDecodeStatus::kBadDimensions)
  {
    notify(Level::kWarn, Topic::kVideo,
           formatText("video frame %u dropped: %s", frame.header.frame_number, toString(status)), "frame dropped");
  }
  else if (status == VideoDecodeStatus::kUnsupportedCodec)
  {
    notify(Level::kWarn, Topic::kVideo,
           formatText("video codec %d is not decoded (AR.Drone 1.0 UVLC/P264?): no images", frame.header.video_codec),
           "unsupported codec", std::numeric_limits<double>::infinity());
  }
}

void DroneClient::deliverImage(DecodedImage& image, bool bottom, bool active)
{
  if (callbacks_.image)
  {
    callbacks_.image(image, bottom, active);
  }
  ++images_delivered_;
}

void DroneClient::videoUdpLoop()
{
  // AR.Drone 1.0: UVLC pictures over UDP (docs/VIDEO_ARDRONE1.md); the link sends the wake-up
  // byte on open and whenever the stream has been silent for 1 s, as the SDK does.
  UvlcVideoLink::Params lp;
  lp.drone_ip = params_.drone_ip;
  lp.drone_port = static_cast<uint16_t>(params_.video_port);
  lp.local_ip = params_.local_ip;
  lp.local_port = static_cast<uint16_t>(params_.video_local_port);
  UvlcVideoLink link(lp);
  YuvPicture picture;
  uint64_t foreign = 0;
  while (running_)
  {
    const UvlcVideoLink::Event e = link.poll(monoNow(), 0.1, picture);
    const double arrival_s = wallNow();
    foreign_datagrams_ += link.foreignDatagrams() - foreign;
    foreign = link.foreignDatagrams();
    {
      std::lock_guard<std::mutex> lock(video_mutex_);
      video_.connected = link.datagrams() > 0 && monoNow() - link.lastDataTime() < 2.0;
      video_.bytes = link.bytes();
      video_.udp_datagrams = link.datagrams();
      video_.uvlc_pictures = link.decoder().picturesDecoded();
      for (size_t k = 0; k < video_.uvlc_errors.size(); ++k)
      {
        video_.uvlc_errors[k] = link.decoder().errorCount(static_cast<UvlcError>(k));
      }
    }
    if (e == UvlcVideoLink::Event::kDropped)
    {
      notify(Level::kWarn, Topic::kVideo,
             formatText("UVLC datagram dropped: %s (%s)", toString(link.decoder().lastError()),
                        link.decoder().lastErrorDetail().c_str()),
             "uvlc dropped");
    }
    if (e != UvlcVideoLink::Event::kPicture)
    {
      continue;
    }
    const int channel = activeChannel();
    DecodedImage front;
    DecodedImage bottom;
    const int shown = channel < 0 ? 0 : ardrone1Images(picture, channel, arrival_s, front, bottom);
    if (shown == 0)
    {
      // Before video:video_channel is acknowledged the camera is unknown: no image rather than a
      // mislabelled one.
      std::lock_guard<std::mutex> lock(video_mutex_);
      ++video_.unlabelled;
      continue;
    }
    for (DecodedImage* view : {&front, &bottom})
    {
      view->view_channel = channel;
      view->picture_width = picture.header.width;
      view->picture_height = picture.header.height;
    }
    // ardrone/image_raw carries the large image of the channel (front on 0 and 2, bottom on 1 and 3).
    const bool bottom_large = channel == 1 || channel == 3;
    if (shown & kArdrone1Bottom)
    {
      deliverImage(bottom, true, bottom_large);
    }
    if (shown & kArdrone1Front)
    {
      deliverImage(front, false, !bottom_large);
    }
  }
}

}  // namespace ardrone_driver
