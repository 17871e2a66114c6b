// bench_driver --out DIR [--data DIR]: throughput and latency of the driver's hot paths on the real
// captures (test/data). Navdata: decode rate of the 2120-byte full packet; latency from the UDP
// receive returning to the decoded, converted messages being ready (what the node publishes: Navdata,
// Imu, velocity, Range, MagneticField), over 127.0.0.1. Video: H.264 640x360 decode rate (libavcodec
// + rgb8 conversion, pave.bin); latency from the TCP receive that completes a PaVE frame to the
// sensor_msgs/Image being ready. No ROS master is needed. Prints a table, writes DIR/driver.json (ardrone_common's
// bench report).

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "ardrone_common/bench_report.h"
#include "ardrone_driver/drone_link.h"
#include "ardrone_driver/ros/conversions.h"
#include "ardrone_driver/video_decoder.h"
#include "ardrone_protocol/navdata.h"
#include "ardrone_protocol/net.h"
#include "ardrone_protocol/pave.h"

namespace ardrone_driver
{
namespace
{
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

std::vector<uint8_t> readFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    std::fprintf(stderr, "bench_driver: cannot read %s (use --data DIR)\n", path.c_str());
    std::exit(1);
  }
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

double percentile(std::vector<double> v, double q)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

// Everything publishNavdata() builds for one packet.
void convertAll(const ardrone_protocol::NavdataPacket& p, const ros::Time& stamp)
{
  const ardrone_msgs::Navdata n = toNavdataMsg(p, stamp, "base_link");
  sensor_msgs::Imu imu;
  toImuMsg(p, stamp, "base_link", {0.01, 0.01, 0.1}, {0.01, 0.01, 0.01}, {0.5, 0.5, 0.5}, imu);
  geometry_msgs::TwistWithCovarianceStamped v;
  toVelocityMsg(p, stamp, "base_link", {0.1, 0.1, 0.1}, v);
  sensor_msgs::Range r;
  toRangeMsg(p, stamp, "sonar_link", 0.45, 0.2, 6.0, r);
  sensor_msgs::MagneticField m;
  toMagneticFieldMsg(p, stamp, "base_link", m);
  asm volatile("" : : "r"(&n), "r"(&imu), "r"(&v), "r"(&r), "r"(&m) : "memory");
}

// The figures, with the unit their name ends in.
struct Results
{
  ardrone_common::BenchReport report{
      "driver",
      "ardrone_driver (Release): navdata decode rate of the real 2120-byte full packet, decode + session + message "
      "conversion rate, UDP-receive-to-messages-ready latency over 127.0.0.1 (500 Hz), H.264 640x360 decode + rgb8 "
      "rate on pave.bin, TCP-receive-to-Image-ready latency"};
  void add(const std::string& name, double value)
  {
    static const std::vector<std::pair<std::string, std::string>> kUnits = {
        {"_hz", "Hz"}, {"_mb_s", "MB/s"}, {"_fps", "fps"},       {"_us", "us"},
        {"_ms", "ms"}, {"_percent", "%"}, {"_samples", "count"},
    };
    std::string unit;
    for (const auto& u : kUnits)
    {
      if (name.size() > u.first.size() && name.compare(name.size() - u.first.size(), u.first.size(), u.first) == 0)
      {
        unit = u.second;
      }
    }
    report.add(name, value, unit);
  }
};

void benchNavdataDecode(const std::vector<uint8_t>& capture, Results& r)
{
  ardrone_protocol::NavdataPacket p;
  size_t n = 0;
  const auto t0 = Clock::now();
  while (seconds(t0, Clock::now()) < 1.0)
  {
    for (int i = 0; i < 1000; ++i)
    {
      if (ardrone_protocol::decodeNavdata(capture.data(), capture.size(), p) != ardrone_protocol::NavdataStatus::kOk)
      {
        std::fprintf(stderr, "bench_driver: the capture does not decode\n");
        std::exit(1);
      }
    }
    n += 1000;
  }
  const double dt = seconds(t0, Clock::now());
  r.add("navdata_decode_rate_hz", n / dt);
  r.add("navdata_decode_throughput_mb_s", n * capture.size() / dt / 1e6);
  r.add("navdata_decode_cpu_share_at_200hz_percent", 200.0 / (n / dt) * 100.0);

  // Decode + sequence rule + session update + every message conversion.
  ardrone_protocol::NavdataPacket src;
  ardrone_protocol::decodeNavdata(capture.data(), capture.size(), src);
  std::vector<std::vector<uint8_t>> packets;
  for (uint32_t s = 1; s <= 1000; ++s)
  {
    src.sequence = s;
    packets.push_back(ardrone_protocol::encodeNavdata(src));
  }
  size_t m = 0;
  const auto t1 = Clock::now();
  double now = 0.0;
  while (seconds(t1, Clock::now()) < 1.0)
  {
    DroneLink link{DroneLink::Params{}};  // a fresh session: the sequence numbers start again
    for (const auto& d : packets)
    {
      link.onNavdataDatagram(d.data(), d.size(), now += 0.005, p);
      convertAll(p, ros::Time(1.0));
    }
    m += packets.size();
  }
  r.add("navdata_decode_and_convert_rate_hz", m / seconds(t1, Clock::now()));
}

void benchNavdataLatency(const std::vector<uint8_t>& capture, Results& r)
{
  ardrone_protocol::UdpSocket rx;
  rx.bind("127.0.0.1", 0);
  const ardrone_protocol::Endpoint to = ardrone_protocol::makeEndpoint("127.0.0.1", rx.localPort());
  ardrone_protocol::NavdataPacket src;
  ardrone_protocol::decodeNavdata(capture.data(), capture.size(), src);
  constexpr int kPackets = 1000;
  std::vector<std::atomic<double>> send_s(kPackets + 1);
  std::atomic<bool> done{false};
  const auto epoch = Clock::now();
  std::thread sender(
      [&]
      {
        ardrone_protocol::UdpSocket tx;
        tx.bind("127.0.0.1", 0);
        for (uint32_t s = 1; s <= kPackets && !done; ++s)
        {
          src.sequence = s;
          const std::vector<uint8_t> d = ardrone_protocol::encodeNavdata(src);
          send_s[s].store(seconds(epoch, Clock::now()));
          tx.sendTo(to, d.data(), d.size());
          std::this_thread::sleep_for(std::chrono::microseconds(2000));  // 500 Hz
        }
      });
  DroneLink link{DroneLink::Params{}};
  std::vector<uint8_t> buf(ardrone_protocol::kNavdataMaxBytes + 1);
  std::vector<double> in_process_us;
  std::vector<double> end_to_end_us;
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  while (static_cast<int>(in_process_us.size()) < kPackets && Clock::now() < deadline)
  {
    size_t size = 0;
    ardrone_protocol::Endpoint from;
    if (rx.receive(buf.data(), buf.size(), size, from, 0.1) != ardrone_protocol::IoResult::kData)
    {
      continue;
    }
    const auto t0 = Clock::now();
    ardrone_protocol::NavdataPacket p;
    if (link.onNavdataDatagram(buf.data(), size, seconds(epoch, t0), p) != ardrone_protocol::NavdataStatus::kOk)
    {
      continue;
    }
    convertAll(p, ros::Time(1.0));
    const auto t1 = Clock::now();
    in_process_us.push_back(seconds(t0, t1) * 1e6);
    end_to_end_us.push_back((seconds(epoch, t1) - send_s[p.sequence].load()) * 1e6);
  }
  done = true;
  sender.join();
  r.add("navdata_latency_samples", static_cast<double>(in_process_us.size()));
  r.add("navdata_receive_to_ready_median_us", percentile(in_process_us, 0.5));
  r.add("navdata_receive_to_ready_p99_us", percentile(in_process_us, 0.99));
  r.add("navdata_send_to_ready_median_us", percentile(end_to_end_us, 0.5));
  r.add("navdata_send_to_ready_p99_us", percentile(end_to_end_us, 0.99));
}

std::vector<ardrone_protocol::PaveFrame> parseFrames(const std::vector<uint8_t>& stream)
{
  ardrone_protocol::PaveParser parser;
  parser.feed(stream.data(), stream.size());
  std::vector<ardrone_protocol::PaveFrame> frames;
  ardrone_protocol::PaveFrame f;
  while (parser.next(f))
  {
    frames.push_back(f);
  }
  return frames;
}

void benchVideoDecode(const std::vector<ardrone_protocol::PaveFrame>& frames, Results& r)
{
  // Frames 3..19 of pave.bin: an IDR and 16 P-frames, 640x368 -> 640x360 rgb8.
  VideoDecoder decoder;
  DecodedImage img;
  size_t images = 0;
  const auto t0 = Clock::now();
  while (seconds(t0, Clock::now()) < 2.0)
  {
    decoder.reset();
    for (size_t i = 3; i < frames.size(); ++i)
    {
      images += decoder.decode(frames[i], img) == VideoDecodeStatus::kImage ? 1 : 0;
    }
  }
  const double fps = images / seconds(t0, Clock::now());
  r.add("h264_640x360_decode_fps", fps);
  r.add("h264_decode_cpu_share_at_30fps_percent", 30.0 / fps * 100.0);
}

void benchVideoLatency(const std::vector<ardrone_protocol::PaveFrame>& frames, Results& r)
{
  const int listen_fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof(a);
  ::bind(listen_fd, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  ::listen(listen_fd, 1);
  ::getsockname(listen_fd, reinterpret_cast<sockaddr*>(&a), &len);
  constexpr int kFrames = 170;
  std::thread server(
      [&]
      {
        const int fd = ::accept(listen_fd, nullptr, nullptr);
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
        for (int n = 0; n < kFrames; ++n)
        {
          const ardrone_protocol::PaveFrame& f = frames[3 + n % (frames.size() - 3)];
          const std::vector<uint8_t> wire =
              ardrone_protocol::encodePaveFrame(f.header, f.payload.data(), f.payload.size());
          ::send(fd, wire.data(), wire.size(), MSG_NOSIGNAL);
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        ::close(fd);
      });
  ardrone_protocol::TcpClient tcp;
  tcp.connect(ardrone_protocol::makeEndpoint("127.0.0.1", ntohs(a.sin_port)), 1.0);
  ardrone_protocol::PaveParser parser;
  VideoDecoder decoder;
  std::vector<uint8_t> buf(1 << 16);
  std::vector<double> latency_ms;
  while (true)
  {
    size_t size = 0;
    const ardrone_protocol::IoResult res = tcp.receive(buf.data(), buf.size(), size, 1.0);
    if (res != ardrone_protocol::IoResult::kData)
    {
      break;
    }
    const auto t0 = Clock::now();
    parser.feed(buf.data(), size);
    ardrone_protocol::PaveFrame f;
    while (parser.next(f))
    {
      DecodedImage img;
      if (decoder.decode(f, img) == VideoDecodeStatus::kImage)
      {
        sensor_msgs::Image msg;
        toImageMsg(img, ros::Time(1.0), "bottom_camera", msg);
        latency_ms.push_back(seconds(t0, Clock::now()) * 1e3);
      }
    }
  }
  server.join();
  ::close(listen_fd);
  r.add("video_latency_samples", static_cast<double>(latency_ms.size()));
  r.add("video_receive_to_image_median_ms", percentile(latency_ms, 0.5));
  r.add("video_receive_to_image_p99_ms", percentile(latency_ms, 0.99));
}
}  // namespace
}  // namespace ardrone_driver

int main(int argc, char** argv)
{
  ardrone_common::BenchArgs args("ardrone_driver: navdata and video hot paths on the real captures (test/data).");
  args.option("data", ARDRONE_DRIVER_TEST_DATA, "directory of navdata.bin and pave.bin");
  if (!args.parse(argc, argv))
  {
    return 2;
  }
  const std::string data_dir = args.get("data");
  using ardrone_driver::Results;
  Results r;
  const std::vector<uint8_t> capture = ardrone_driver::readFile(data_dir + "/navdata.bin");
  const std::vector<ardrone_protocol::PaveFrame> frames =
      ardrone_driver::parseFrames(ardrone_driver::readFile(data_dir + "/pave.bin"));
  if (frames.size() != 20)
  {
    std::fprintf(stderr, "bench_driver: pave.bin should hold 20 frames, got %zu\n", frames.size());
    return 1;
  }
  ardrone_driver::benchNavdataDecode(capture, r);
  ardrone_driver::benchNavdataLatency(capture, r);
  ardrone_driver::benchVideoDecode(frames, r);
  ardrone_driver::benchVideoLatency(frames, r);
  return ardrone_common::finishBench(r.report, args);
}
