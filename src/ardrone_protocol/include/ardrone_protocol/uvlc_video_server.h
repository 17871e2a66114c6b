#ifndef ARDRONE_PROTOCOL_UVLC_VIDEO_SERVER_H
#define ARDRONE_PROTOCOL_UVLC_VIDEO_SERVER_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "ardrone_protocol/net.h"
#include "ardrone_protocol/uvlc_codec.h"

namespace ardrone_protocol
{
// The drone's side of the AR.Drone 1.0 video link, for emulators and tests: a UDP socket on the
// video port that learns its client from the wake-up byte and sends it one UVLC picture per
// datagram, composed for the active video channel (composeArdrone1Picture) and encoded as the
// firmware does. ROS-free; not thread-safe.
class UvlcVideoServer
{
public:
  struct Params
  {
    std::string bind_ip = "0.0.0.0";
    uint16_t port = 5555;  // 0 = ephemeral (tests)
    int quant = 31;        // the firmware's default (table mode)
    // Stop sending when no wake-up arrived for this long (the client went away); the SDK re-sends
    // the wake-up only when its stream stalls, so this must exceed any picture gap: 0 = never stop.
    double client_timeout_s = 0.0;
    void validate() const;
  };

  explicit UvlcVideoServer(const Params& params);

  // Reads pending datagrams for up to timeout_s; a 1-byte 0x01 (or 0x02) makes its sender the
  // client. Returns true if a wake-up arrived.
  bool pollWakeup(double now_s, double timeout_s);
  bool hasClient() const
  {
    return has_client_;
  }
  const ardrone_protocol::Endpoint& client() const
  {
    return client_;
  }

  // Composes, encodes and sends one picture to the client (front 320x240 and bottom 176x144 rgb8
  // images, channel 0..3). Returns false without a client or if the send failed; throws
  // std::invalid_argument on a bad channel.
  bool sendPicture(int channel, const uint8_t* front_rgb, const uint8_t* bottom_rgb, uint32_t frame_number);

  // The same from camera images of any size (packed rgb8, rows 3 * width bytes): each is first
  // resampled (area average) to the 1.0's 320x240 front / 176x144 bottom picture. A camera that is
  // not shown on `channel` may be passed as nullptr.
  bool sendCameraImages(int channel, const uint8_t* front_rgb, int front_w, int front_h, const uint8_t* bottom_rgb,
                        int bottom_w, int bottom_h, uint32_t frame_number);

  // Fault injection for a client's tests: f(datagram) is called with each encoded picture before it
  // is sent; it may rewrite it (garbage the client must drop), or return false to lose it on the way
  // (the picture still counts as sent, as over a lossy link). Null = off.
  void setFilter(std::function<bool(std::vector<uint8_t>& datagram)> f)
  {
    filter_ = std::move(f);
  }

  uint16_t localPort() const
  {
    return socket_.localPort();
  }
  uint64_t picturesSent() const
  {
    return sent_;
  }
  uint64_t bytesSent() const
  {
    return bytes_;
  }
  uint64_t wakeupsReceived() const
  {
    return wakeups_;
  }
  // The last picture sent (the encoder's output), for tests.
  const std::vector<uint8_t>& lastDatagram() const
  {
    return last_;
  }

private:
  Params params_;
  ardrone_protocol::UdpSocket socket_;
  UvlcEncoder encoder_;
  ardrone_protocol::Endpoint client_;
  bool has_client_ = false;
  double last_wakeup_s_ = 0.0;
  std::vector<uint8_t> picture_;
  std::vector<uint8_t> front_;
  std::vector<uint8_t> bottom_;
  std::vector<uint8_t> last_;
  std::function<bool(std::vector<uint8_t>&)> filter_;
  std::vector<uint8_t> filtered_;  // the datagram the filter made of last_
  uint64_t sent_ = 0;
  uint64_t bytes_ = 0;
  uint64_t wakeups_ = 0;
};

}  // namespace ardrone_protocol

#endif  // ARDRONE_PROTOCOL_UVLC_VIDEO_SERVER_H
