#ifndef ARDRONE_DRIVER_UVLC_VIDEO_LINK_H
#define ARDRONE_DRIVER_UVLC_VIDEO_LINK_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ardrone_protocol/net.h"
#include "ardrone_protocol/uvlc_codec.h"

namespace ardrone_driver
{
// The UVLC codec is ardrone_protocol's (shared with the emulator); the driver's client side of the
// link uses its names unqualified.
using ardrone_protocol::toString;
using ardrone_protocol::UvlcDecoder;
using ardrone_protocol::UvlcError;
using ardrone_protocol::UvlcStatus;
using ardrone_protocol::YuvPicture;

// The AR.Drone 1.0 video link (docs/VIDEO_ARDRONE1.md): UDP to the drone's port 5555, woken by a
// one-byte 0x01 datagram that is sent again whenever nothing has arrived for wakeup_timeout_s (the
// SDK's 1 s read timeout); every datagram from the drone's video endpoint goes to a UvlcDecoder.
// ROS-free and single-threaded: call poll() from one thread in a loop.
class UvlcVideoLink
{
public:
  struct Params
  {
    std::string drone_ip = "192.168.1.1";
    uint16_t drone_port = 5555;
    std::string local_ip = "0.0.0.0";
    uint16_t local_port = 0;  // 0 = ephemeral
    double wakeup_timeout_s = 1.0;
    size_t max_datagram_bytes = 65536;
    void validate() const;
  };

  enum class Event : int
  {
    kNothing = 0,  // timeout (a wake-up may have been sent)
    kPicture,      // `out` holds a new picture
    kIncomplete,   // part of a picture; more datagrams needed
    kDropped,      // the decoder refused the datagram (decoder().lastError() says why)
    kForeign,      // a datagram from another endpoint, ignored
    kSocketError,  // receive failed (lastError())
  };

  // Binds the socket (throws std::runtime_error / std::invalid_argument on bad parameters).
  explicit UvlcVideoLink(const Params& params);

  // Sends the wake-up when due, then waits up to timeout_s for one datagram and decodes it.
  // now_s is a monotonic clock in seconds (the caller's, so that tests can drive time).
  Event poll(double now_s, double timeout_s, YuvPicture& out);

  uint16_t localPort() const
  {
    return socket_.localPort();
  }
  const UvlcDecoder& decoder() const
  {
    return decoder_;
  }
  uint64_t wakeupsSent() const
  {
    return wakeups_;
  }
  uint64_t datagrams() const
  {
    return datagrams_;
  }
  uint64_t bytes() const
  {
    return bytes_;
  }
  uint64_t foreignDatagrams() const
  {
    return foreign_;
  }
  // The arrival time (now_s of poll) of the last datagram from the drone; negative before any.
  double lastDataTime() const
  {
    return last_data_s_;
  }
  const std::string& lastError() const
  {
    return socket_.lastError();
  }

private:
  Params params_;
  ardrone_protocol::Endpoint drone_;
  ardrone_protocol::UdpSocket socket_;
  UvlcDecoder decoder_;
  std::vector<uint8_t> buffer_;
  double last_data_s_ = -1.0;
  double last_wakeup_s_ = -1e18;
  uint64_t wakeups_ = 0;
  uint64_t datagrams_ = 0;
  uint64_t bytes_ = 0;
  uint64_t foreign_ = 0;
};

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_UVLC_VIDEO_LINK_H
