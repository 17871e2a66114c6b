// The protocol emulator over loopback, as the driver sees it: ardrone_driver's DroneLink (the
// driver node's session logic) configures the emulated drone, takes off and flies forward while
// this process receives the navdata and the video stream with the driver's own decoders. Reports
// the navdata rate and its worst gap, the video frame rate decoded, the encoder's time per frame,
// the delay from the simulator delivering a frame to its decoded picture, the H.264 bitrate, and
// the drone thread's pacing. Prints a table and writes DIR/emulator.json (ardrone_common's bench
// report; --seconds S, default 10).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "ardrone_common/bench_report.h"
#include "ardrone_driver/drone_link.h"
#include "ardrone_driver/video_decoder.h"
#include "ardrone_emulator/emulator.h"
#include "ardrone_protocol/net.h"
#include "ardrone_protocol/pave.h"

namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv)
{
  ardrone_common::BenchArgs args("ardrone_emulator over loopback with ardrone_driver's session as the client.");
  args.option("seconds", "10", "seconds of flight measured");
  if (!args.parse(argc, argv))
  {
    return 2;
  }
  double duration_s = 10.0;
  try
  {
    duration_s = args.getDouble("seconds");
  }
  catch (const std::invalid_argument& e)
  {
    std::fprintf(stderr, "bench_emulator: %s\n", e.what());
    return 2;
  }
  try
  {
    ardrone_sim::SimParams sp;  // all noise on, bottom camera 15 fps as config/sim.yaml
    auto world = std::make_shared<ardrone_sim::World>(
        ardrone_sim::loadWorld(std::string(ARDRONE_CONFIG_DIR) + "/worlds/gym.yaml"));
    ardrone_emulator::EmulatorParams ep;
    ep.navdata_port = ep.at_port = ep.video_port = ep.control_port = 0;
    ardrone_emulator::Emulator emulator(std::make_unique<ardrone_sim::Simulator>(sp, world), ep);
    std::mutex mutex;
    std::map<uint32_t, Clock::time_point> streamed_at;  // frame number -> handed to the encoder
    emulator.setStreamCallback(
        [&](const ardrone_sim::CameraFrame& f, const cv::Mat&)
        {
          std::lock_guard<std::mutex> lock(mutex);
          streamed_at[f.frame_number] = Clock::now();
        });
    emulator.start();

    const ardrone_protocol::Endpoint navdata_ep = ardrone_protocol::makeEndpoint("127.0.0.1", emulator.navdataPort());
    const ardrone_protocol::Endpoint at_ep = ardrone_protocol::makeEndpoint("127.0.0.1", emulator.atPort());
    ardrone_protocol::UdpSocket navdata, at;
    navdata.bind("127.0.0.1", 0);
    at.bind("127.0.0.1", 0);
    ardrone_driver::DroneLink::Params lp;
    lp.codec_fps = 15;
    ardrone_driver::DroneLink link(lp);
    ardrone_protocol::TcpClient video;
    ardrone_protocol::PaveParser parser;
    ardrone_driver::VideoDecoder decoder;
    std::vector<uint8_t> buffer(1 << 16);

    const Clock::time_point t0 = Clock::now();
    Clock::time_point next_tick = t0;
    Clock::time_point measure_start{};
    bool measuring = false, took_off = false;
    uint64_t packets = 0, images = 0, video_bytes = 0;
    double max_gap_s = 0.0, last_packet_s = -1.0;
    double delay_sum_ms = 0.0, delay_max_ms = 0.0;
    while (secondsSince(t0) < duration_s + 3.0)
    {
      const double now = secondsSince(t0);
      if (Clock::now() >= next_tick)
      {
        next_tick += std::chrono::milliseconds(30);
        const ardrone_driver::DroneLink::TickOutput out = link.tick(now);
        for (const std::string& d : ardrone_protocol::packDatagrams(out.commands))
        {
          at.sendTo(at_ep, reinterpret_cast<const uint8_t*>(d.data()), d.size());
        }
        if (out.send_navdata_trigger)
        {
          navdata.sendTo(navdata_ep, ardrone_protocol::kNavdataTrigger, sizeof(ardrone_protocol::kNavdataTrigger));
        }
        if (!took_off && link.state(now) == ardrone_driver::LinkState::kConnected)
        {
          took_off = true;
          link.takeoff();
          video.connect(ardrone_protocol::makeEndpoint("127.0.0.1", emulator.videoPort()), 1.0);
        }
        if (took_off && now > 3.0)
        {
          link.setVelocity({0.2, 0.0, 0.0, 0.0, 0.0, 0.0}, now);
        }
        if (!measuring && took_off && now > 3.0)
        {
          measuring = true;
          measure_start = Clock::now();
        }
        if (measuring && secondsSince(measure_start) >= duration_s)
        {
          break;
        }
      }
      uint8_t datagram[ardrone_protocol::kNavdataMaxBytes];
      size_t size = 0;
      ardrone_protocol::Endpoint from;
      while (navdata.receive(datagram, sizeof(datagram), size, from, 0.0) == ardrone_protocol::IoResult::kData)
      {
        ardrone_protocol::NavdataPacket p;
        if (link.onNavdataDatagram(datagram, size, secondsSince(t0), p) == ardrone_protocol::NavdataStatus::kOk &&
            measuring)
        {
          const double t = secondsSince(measure_start);
          ++packets;
          if (last_packet_s >= 0.0)
          {
            max_gap_s = std::max(max_gap_s, t - last_packet_s);
          }
          last_packet_s = t;
        }
      }
      if (video.connected())
      {
        if (video.receive(buffer.data(), buffer.size(), size, 0.001) == ardrone_protocol::IoResult::kData)
        {
          parser.feed(buffer.data(), size);
          ardrone_protocol::PaveFrame frame;
          while (parser.next(frame))
          {
            ardrone_driver::DecodedImage image;
            if (decoder.decode(frame, image) != ardrone_driver::VideoDecodeStatus::kImage || !measuring)
            {
              continue;
            }
            ++images;
            video_bytes += frame.payload.size();
            std::lock_guard<std::mutex> lock(mutex);
            const auto it = streamed_at.find(frame.header.frame_number);
            if (it != streamed_at.end())
            {
              const double ms = std::chrono::duration<double, std::milli>(Clock::now() - it->second).count();
              delay_sum_ms += ms;
              delay_max_ms = std::max(delay_max_ms, ms);
            }
          }
        }
      }
      else
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    const double measured_s = measuring ? secondsSince(measure_start) : 0.0;
    const ardrone_emulator::EmulatorStatus s = emulator.status();
    emulator.stop();
    if (!measuring || measured_s <= 0.0)
    {
      std::fprintf(stderr, "bench_emulator: the driver session never connected\n");
      return 1;
    }

    ardrone_common::BenchReport report(
        "emulator",
        "ardrone_emulator over loopback for " + std::to_string(measured_s) +
            " s of flight after ardrone_driver's DroneLink configured it (full navdata, bottom camera 15 fps, all "
            "noise "
            "on): navdata packets per second received and the longest gap, pictures per second decoded by the "
            "driver's decoder and their H.264 bitrate, the emulator's time per frame from the camera picture to the "
            "PaVE frame (upscale, RGB->YUV, libx264), the delay from handing a frame to the encoder to its decoded "
            "picture here, the drone thread's worst start after its 5 ms deadline and its pacing restarts, "
            "configuration writes refused and com-watchdog trips");
    report.add("navdata_rate_hz", packets / measured_s, "Hz");
    report.add("navdata_max_gap_ms", max_gap_s * 1000.0, "ms");
    report.add("video_fps", images / measured_s, "fps");
    report.add("video_bitrate_kbps", video_bytes * 8.0 / 1000.0 / measured_s, "kbit/s");
    report.add("video_encode_ms_mean", s.video_encode_ms_mean, "ms");
    report.add("video_encode_ms_max", s.video_encode_ms_max, "ms");
    report.add("video_encode_to_decoded_ms_mean", images > 0 ? delay_sum_ms / images : 0.0, "ms");
    report.add("video_encode_to_decoded_ms_max", delay_max_ms, "ms");
    report.add("drone_thread_max_lateness_ms", s.max_lateness_s * 1000.0, "ms");
    report.add("drone_thread_pacing_resets", static_cast<double>(s.pacing_resets), "count");
    report.add("config_rejected", static_cast<double>(s.firmware.config_rejected), "count");
    report.add("com_watchdog_events", static_cast<double>(s.firmware.com_watchdog_events), "count");
    return ardrone_common::finishBench(report, args);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "bench_emulator: %s\n", e.what());
    return 1;
  }
  return 0;
}
