#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ardrone_driver/ardrone1_camera.h"
#include "ardrone_driver/uvlc_video_link.h"
#include "ardrone_protocol/uvlc_video_server.h"

namespace ardrone_driver
{
namespace
{
using ardrone_protocol::psnr8;
using ardrone_protocol::rgbFromYuv;
using ardrone_protocol::UvlcEncoder;
using ardrone_protocol::UvlcError;
using ardrone_protocol::UvlcVideoServer;
using ardrone_protocol::YuvPicture;
// A 176x144 test card: gradients and a sine pattern.
std::vector<uint8_t> card(int w, int h, int phase)
{
  std::vector<uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      uint8_t* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
      p[0] = static_cast<uint8_t>((x + phase) * 255 / (w + phase));
      p[1] = static_cast<uint8_t>(y * 255 / h);
      p[2] = static_cast<uint8_t>(128 + 90 * std::sin((x + phase) * 0.3) * std::cos(y * 0.2));
    }
  }
  return rgb;
}

// The drone's side of the loopback: a UDP socket that answers on its own port.
struct FakeDrone
{
  ardrone_protocol::UdpSocket socket;
  ardrone_protocol::Endpoint client;
  FakeDrone()
  {
    socket.bind("127.0.0.1", 0);
  }
  // Waits for one datagram; true if it is the 1-byte wake-up.
  bool expectWakeup(double timeout_s = 1.0)
  {
    uint8_t b[16];
    size_t n = 0;
    ardrone_protocol::Endpoint from;
    if (socket.receive(b, sizeof(b), n, from, timeout_s) != ardrone_protocol::IoResult::kData)
    {
      return false;
    }
    client = from;
    return n == 1 && b[0] == 0x01;
  }
  bool nothingPending()
  {
    uint8_t b[16];
    size_t n = 0;
    ardrone_protocol::Endpoint from;
    return socket.receive(b, sizeof(b), n, from, 0.02) == ardrone_protocol::IoResult::kTimeout;
  }
  void send(const std::vector<uint8_t>& d)
  {
    ASSERT_TRUE(socket.sendTo(client, d.data(), d.size())) << socket.lastError();
  }
};

UvlcVideoLink::Params linkParams(const FakeDrone& drone)
{
  UvlcVideoLink::Params p;
  p.drone_ip = "127.0.0.1";
  p.drone_port = drone.socket.localPort();
  p.local_ip = "127.0.0.1";
  p.local_port = 0;
  p.wakeup_timeout_s = 1.0;
  return p;
}

// Polls (with a real receive wait, on the caller's clock value now_s) until an event other than
// kNothing arrives or `tries` polls passed.
UvlcVideoLink::Event pollFor(UvlcVideoLink& link, double now_s, YuvPicture& out, int tries = 20)
{
  UvlcVideoLink::Event e = UvlcVideoLink::Event::kNothing;
  for (int i = 0; i < tries && e == UvlcVideoLink::Event::kNothing; ++i)
  {
    e = link.poll(now_s, 0.05, out);
  }
  return e;
}

TEST(UvlcVideoLink, WakesTheStreamDecodesPicturesAndResendsOnSilence)
{
  FakeDrone drone;
  UvlcVideoLink link(linkParams(drone));
  YuvPicture pic;

  // Opening: the wake-up goes out at once, and not again within the timeout.
  EXPECT_EQ(link.poll(0.0, 0.01, pic), UvlcVideoLink::Event::kNothing);
  ASSERT_TRUE(drone.expectWakeup());
  EXPECT_EQ(drone.client.port, link.localPort());
  EXPECT_EQ(link.poll(0.5, 0.01, pic), UvlcVideoLink::Event::kNothing);
  EXPECT_TRUE(drone.nothingPending());
  EXPECT_EQ(link.wakeupsSent(), 1u);
  // 1 s of silence: sent again (the SDK's read timeout).
  link.poll(1.0, 0.01, pic);
  ASSERT_TRUE(drone.expectWakeup());
  EXPECT_EQ(link.wakeupsSent(), 2u);

  // The drone streams: pictures decode; while data flows no wake-up is sent.
  UvlcEncoder enc(UvlcEncoder::Params{2});
  for (int k = 0; k < 5; ++k)
  {
    const std::vector<uint8_t> rgb = card(176, 144, k);
    drone.send(enc.encodeRgb(rgb.data(), 176, 144, 176 * 3, 100 + k));
    const double now = 1.2 + 0.3 * k;
    ASSERT_EQ(pollFor(link, now, pic), UvlcVideoLink::Event::kPicture) << k;
    EXPECT_EQ(pic.header.frame_number, 100u + k);
    EXPECT_EQ(pic.header.width, 176);
    std::vector<uint8_t> out;
    ASSERT_TRUE(rgbFromYuv(pic, 0, 0, 176, 144, out));
    EXPECT_GT(psnr8(rgb.data(), out.data(), out.size()), 30.0);
    EXPECT_DOUBLE_EQ(link.lastDataTime(), now);
  }
  EXPECT_TRUE(drone.nothingPending());
  EXPECT_EQ(link.wakeupsSent(), 2u);
  EXPECT_EQ(link.datagrams(), 5u);

  // A malformed datagram is dropped and counted; the next picture decodes.
  drone.send({0xFF, 0xFF, 0xFF, 0xFF});
  EXPECT_EQ(pollFor(link, 2.6, pic), UvlcVideoLink::Event::kDropped);
  EXPECT_EQ(link.decoder().errorCount(UvlcError::kBadStartCode), 1u);
  const std::vector<uint8_t> rgb = card(176, 144, 9);
  drone.send(enc.encodeRgb(rgb.data(), 176, 144, 176 * 3, 200));
  EXPECT_EQ(pollFor(link, 2.7, pic), UvlcVideoLink::Event::kPicture);
  EXPECT_EQ(pic.header.frame_number, 200u);

  // A stranger's datagram is ignored and does not count as drone data.
  ardrone_protocol::UdpSocket stranger;
  stranger.bind("127.0.0.1", 0);
  const uint8_t junk[4] = {1, 2, 3, 4};
  ASSERT_TRUE(stranger.sendTo(ardrone_protocol::makeEndpoint("127.0.0.1", link.localPort()), junk, sizeof(junk)));
  EXPECT_EQ(pollFor(link, 2.8, pic), UvlcVideoLink::Event::kForeign);
  EXPECT_EQ(link.foreignDatagrams(), 1u);
  EXPECT_DOUBLE_EQ(link.lastDataTime(), 2.7);

  // The stream stops: 1 s after the last picture the wake-up goes out again.
  EXPECT_EQ(link.poll(3.5, 0.01, pic), UvlcVideoLink::Event::kNothing);
  EXPECT_TRUE(drone.nothingPending());
  link.poll(3.7, 0.01, pic);
  ASSERT_TRUE(drone.expectWakeup());
  EXPECT_EQ(link.wakeupsSent(), 3u);
}

// End to end on the loopback: the drone side (UvlcVideoServer, as the emulator runs it) learns the
// client from the link's wake-up and streams every channel; the link decodes and the channel's
// crops hold the two cameras' images.
TEST(UvlcVideoLink, AgainstTheDroneSideServerEveryChannel)
{
  UvlcVideoServer::Params sp;
  sp.bind_ip = "127.0.0.1";
  sp.port = 0;
  UvlcVideoServer server(sp);
  UvlcVideoLink::Params lp;
  lp.drone_ip = "127.0.0.1";
  lp.drone_port = server.localPort();
  lp.local_ip = "127.0.0.1";
  UvlcVideoLink link(lp);
  YuvPicture pic;

  const std::vector<uint8_t> front = card(320, 240, 0);
  const std::vector<uint8_t> bottom = card(176, 144, 40);
  EXPECT_FALSE(server.sendPicture(0, front.data(), bottom.data(), 1));  // no client yet
  link.poll(0.0, 0.01, pic);
  ASSERT_TRUE(server.pollWakeup(0.0, 1.0));
  ASSERT_TRUE(server.hasClient());
  EXPECT_EQ(server.client().port, link.localPort());

  for (int channel = 0; channel < 4; ++channel)
  {
    ASSERT_TRUE(server.sendPicture(channel, front.data(), bottom.data(), 10 + channel));
    ASSERT_EQ(pollFor(link, 0.1 * channel, pic), UvlcVideoLink::Event::kPicture) << channel;
    EXPECT_EQ(pic.header.frame_number, 10u + channel);
    EXPECT_EQ(pic.header.quant, 31);
    EXPECT_EQ(pic.header.width, channel == 0 || channel == 2 ? 320 : 176);
    Ardrone1Views v;
    ASSERT_TRUE(ardrone1Views(channel, pic.header.width, pic.header.height, v));
    const CropRect& large = channel == 0 || channel == 2 ? v.front : v.bottom;
    const std::vector<uint8_t>& src = channel == 0 || channel == 2 ? front : bottom;
    const int src_w = channel == 0 || channel == 2 ? 320 : 176;
    std::vector<uint8_t> got;
    ASSERT_TRUE(rgbFromYuv(pic, large.x, large.y, large.w, large.h, got));
    std::vector<uint8_t> expected;
    for (int y = large.y; y < large.y + large.h; ++y)
    {
      const auto row = src.begin() + (static_cast<size_t>(y) * src_w + large.x) * 3;
      expected.insert(expected.end(), row, row + large.w * 3);
    }
    EXPECT_GT(psnr8(expected.data(), got.data(), got.size()), 30.0) << channel;
    EXPECT_EQ(channel >= 2, !v.front.empty() && !v.bottom.empty()) << channel;
    // The same crops as labelled images, as the node publishes them.
    DecodedImage fi;
    DecodedImage bi;
    const int mask = ardrone1Images(pic, channel, 7.5, fi, bi);
    EXPECT_EQ(mask, channel == 0 ? kArdrone1Front : channel == 1 ? kArdrone1Bottom : kArdrone1Front | kArdrone1Bottom);
    const DecodedImage& li = channel == 0 || channel == 2 ? fi : bi;
    EXPECT_EQ(li.rgb, got);
    EXPECT_EQ(li.width, static_cast<uint32_t>(large.w));
    EXPECT_EQ(li.height, static_cast<uint32_t>(large.h));
    EXPECT_EQ(li.frame_number, 10u + channel);
    EXPECT_DOUBLE_EQ(li.arrival_s, 7.5);
    if (channel == 1)
    {
      EXPECT_EQ(bi.width, 176u);
      EXPECT_EQ(bi.height, 144u);
    }
  }
  EXPECT_EQ(server.picturesSent(), 4u);
  EXPECT_EQ(link.decoder().totalErrors(), 0u);

  // Camera images of other sizes (a simulator's 352x288 bottom camera) are resampled first; a
  // flat grey image stays flat grey.
  const std::vector<uint8_t> grey(352 * 288 * 3, 100);
  ASSERT_TRUE(server.sendCameraImages(1, nullptr, 0, 0, grey.data(), 352, 288, 20));
  ASSERT_EQ(pollFor(link, 1.0, pic), UvlcVideoLink::Event::kPicture);
  EXPECT_EQ(pic.header.width, 176);
  DecodedImage fi;
  DecodedImage bi;
  ASSERT_EQ(ardrone1Images(pic, 1, 1.0, fi, bi), kArdrone1Bottom);
  for (size_t i = 0; i < bi.rgb.size(); i += 997)
  {
    EXPECT_NEAR(bi.rgb[i], 100, 1) << i;
  }
  EXPECT_THROW(server.sendCameraImages(0, nullptr, 0, 0, grey.data(), 352, 288, 21), std::invalid_argument);
}

TEST(UvlcVideoLink, RefusesBadParameters)
{
  UvlcVideoLink::Params p;
  p.local_ip = "127.0.0.1";
  p.wakeup_timeout_s = 0.0;
  EXPECT_THROW(UvlcVideoLink{p}, std::invalid_argument);
  p.wakeup_timeout_s = 1.0;
  p.max_datagram_bytes = 10;
  EXPECT_THROW(UvlcVideoLink{p}, std::invalid_argument);
  p.max_datagram_bytes = 65536;
  p.drone_ip = "not-an-ip";
  EXPECT_THROW(UvlcVideoLink{p}, std::invalid_argument);
}

}  // namespace
}  // namespace ardrone_driver
