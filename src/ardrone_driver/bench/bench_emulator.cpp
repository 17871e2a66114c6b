// The protocol emulator over loopback, as the driver sees it: ardrone_driver's DroneLink (the
// driver node's session logic) configures the emulated drone, takes off and flies forward while
// this process receives the navdata and the video stream with the driver's own decoders. Reports
// the navdata rate and its worst gap, the video frame rate decoded, the encoder's time per frame,
// the delay from the simulator delivering a frame to its decoded picture, the H.264 bitrate, and
// the drone thread's pacing. Prints a table and writes DIR/emulator.json (ardrone_common's bench
// report). The same for an emulated AR.Drone 1.0 (drone_model 1: UVLC pictures over UDP, decoded by
// the driver's UvlcVideoLink, with their PSNR against the pictures the emulator composed) in
// DIR/emulator_model1.json. --model 1|2 runs one of them.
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
#include "ardrone_driver/uvlc_video_link.h"
#include "ardrone_driver/video_decoder.h"
#include "ardrone_emulator/emulator.h"
#include "ardrone_protocol/config_keys.h"
#include "ardrone_protocol/net.h"
#include "ardrone_protocol/pave.h"
#include "ardrone_protocol/uvlc_codec.h"

namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// One run against an emulated AR.Drone `model` (1 or 2), its report written into args.outDir(); 0 on
// success.
int runBench(int model, double duration_s, const ardrone_common::BenchArgs& args)
{
  const bool ardrone1 = model == 1;
  try
  {
    ardrone_sim::SimParams sp;  // all noise on, bottom camera 15 fps as config/sim.yaml
    sp.sensors.drone_model = model;
    auto world = std::make_shared<ardrone_sim::World>(
        ardrone_sim::loadWorld(std::string(ARDRONE_CONFIG_DIR) + "/worlds/gym.yaml"));
    ardrone_emulator::EmulatorParams ep;
    ep.navdata_port = ep.at_port = ep.video_port = ep.control_port = 0;
    ardrone_emulator::Emulator emulator(std::make_unique<ardrone_sim::Simulator>(sp, world), ep);
    std::mutex mutex;
    std::map<uint32_t, Clock::time_point> streamed_at;  // frame number -> handed to the encoder
    std::map<uint32_t, cv::Mat> composed;               // AR.Drone 1.0: frame number -> the picture sent
    emulator.setStreamCallback(
        [&](const ardrone_sim::CameraFrame& f, const cv::Mat& picture)
        {
          std::lock_guard<std::mutex> lock(mutex);
          streamed_at[f.frame_number] = Clock::now();
          if (ardrone1)
          {
            composed[f.frame_number] = picture.clone();
            while (composed.size() > 64)
            {
              composed.erase(composed.begin());
            }
          }
        });
    emulator.start();

    const ardrone_protocol::Endpoint navdata_ep = ardrone_protocol::makeEndpoint("127.0.0.1", emulator.navdataPort());
    const ardrone_protocol::Endpoint at_ep = ardrone_protocol::makeEndpoint("127.0.0.1", emulator.atPort());
    ardrone_protocol::UdpSocket navdata, at;
    navdata.bind("127.0.0.1", 0);
    at.bind("127.0.0.1", 0);
    ardrone_driver::DroneLink::Params lp;
    lp.codec_fps = 15;
    if (ardrone1)
    {
      lp.model = 1;
      lp.video_codec = ardrone_protocol::kCodecUvlc;
    }
    ardrone_driver::DroneLink link(lp);
    ardrone_protocol::TcpClient video;
    std::unique_ptr<ardrone_driver::UvlcVideoLink> uvlc;
    ardrone_protocol::YuvPicture picture;
    std::vector<uint8_t> rgb;
    double psnr_sum = 0.0, psnr_min = 1e9;
    uint64_t psnr_count = 0;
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
          if (ardrone1)
          {
            ardrone_driver::UvlcVideoLink::Params vp;
            vp.drone_ip = "127.0.0.1";
            vp.drone_port = emulator.videoPort();
            vp.local_ip = "127.0.0.1";
            uvlc = std::make_unique<ardrone_driver::UvlcVideoLink>(vp);
          }
          else
          {
            video.connect(ardrone_protocol::makeEndpoint("127.0.0.1", emulator.videoPort()), 1.0);
          }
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
      if (uvlc)
      {
        const uint64_t bytes_before = uvlc->bytes();
        if (uvlc->poll(secondsSince(t0), 0.001, picture) == ardrone_driver::UvlcVideoLink::Event::kPicture && measuring)
        {
          ++images;
          video_bytes += uvlc->bytes() - bytes_before;
          const int w = picture.header.width;
          const int h = picture.header.height;
          std::lock_guard<std::mutex> lock(mutex);
          const auto it = streamed_at.find(picture.header.frame_number);
          if (it != streamed_at.end())
          {
            const double ms = std::chrono::duration<double, std::milli>(Clock::now() - it->second).count();
            delay_sum_ms += ms;
            delay_max_ms = std::max(delay_max_ms, ms);
          }
          const auto c = composed.find(picture.header.frame_number);
          if (c != composed.end() && c->second.cols == w && c->second.rows == h &&
              ardrone_protocol::rgbFromYuv(picture, 0, 0, w, h, rgb))
          {
            const double db = ardrone_protocol::psnr8(rgb.data(), c->second.data, rgb.size());
            psnr_sum += db;
            psnr_min = std::min(psnr_min, db);
            ++psnr_count;
          }
        }
      }
      else if (video.connected())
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
      std::fprintf(stderr, "bench_emulator: the driver session never connected (model %d)\n", model);
      return 1;
    }

    ardrone_common::BenchReport report(
        ardrone1 ? "emulator_model1" : "emulator",
        ardrone1
            ? "ardrone_emulator as an AR.Drone 1.0 (drone_model 1) over loopback for measured_s of flight after "
              "ardrone_driver's DroneLink configured it in model 1 (full navdata, UVLC, bottom camera 15 fps, all "
              "noise on): navdata packets per second and the longest gap, UVLC pictures per second decoded by the "
              "driver's UvlcVideoLink (176x144) and their bitrate, the emulator's time per picture (compose, "
              "RGB->YUV, UVLC encode, send), the delay from the encoder to the decoded picture here, the decoded "
              "pictures' PSNR against the pictures the emulator composed, the drone thread's pacing, configuration "
              "writes refused and com-watchdog trips"
            : "ardrone_emulator over loopback for measured_s of flight after ardrone_driver's DroneLink configured "
              "it (full navdata, bottom camera 15 fps, all noise on): navdata packets per second received and the "
              "longest gap, pictures per second decoded by the driver's decoder and their H.264 bitrate, the "
              "emulator's time per frame from the camera picture to the PaVE frame (upscale, RGB->YUV, libx264), "
              "the delay from handing a frame to the encoder to its decoded picture here, the drone thread's worst "
              "start after its 5 ms deadline and its pacing restarts, configuration writes refused and "
              "com-watchdog trips");
    report.add("measured_s", measured_s, "s");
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
    if (ardrone1)
    {
      report.add("video_psnr_db_mean", psnr_count > 0 ? psnr_sum / psnr_count : 0.0, "dB");
      report.add("video_psnr_db_min", psnr_count > 0 ? psnr_min : 0.0, "dB");
      report.add("video_pictures_compared", static_cast<double>(psnr_count), "count");
      report.add("video_uvlc_errors", uvlc ? static_cast<double>(uvlc->decoder().totalErrors()) : 0.0, "count");
    }
    std::printf("AR.Drone %s\n", ardrone1 ? "1.0 (drone_model 1, UVLC over UDP)" : "2.0");
    return ardrone_common::finishBench(report, args);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "bench_emulator: %s\n", e.what());
    return 1;
  }
}
}  // namespace

int main(int argc, char** argv)
{
  ardrone_common::BenchArgs args(
      "ardrone_driver: the protocol emulator over loopback as the driver sees it, as an AR.Drone 2.0 "
      "(emulator.json) and 1.0 (emulator_model1.json).");
  args.option("seconds", "10", "seconds of flight measured per model");
  args.option("model", "both", "1 or 2: only that AR.Drone model");
  if (!args.parse(argc, argv))
  {
    return 2;
  }
  const std::string model = args.get("model");
  if (model != "both" && model != "1" && model != "2")
  {
    std::fprintf(stderr, "bench_emulator: --model must be 1 or 2\n");
    return 2;
  }
  double duration_s = 0.0;
  try
  {
    duration_s = args.getDouble("seconds");
  }
  catch (const std::invalid_argument& e)
  {
    std::fprintf(stderr, "bench_emulator: %s\n", e.what());
    return 2;
  }
  if (!(duration_s > 0.0))
  {
    std::fprintf(stderr, "bench_emulator: --seconds must be > 0\n");
    return 2;
  }
  int rc = 0;
  for (int m : {2, 1})
  {
    if (model == "both" || model == std::to_string(m))
    {
      rc |= runBench(m, duration_s, args);
    }
  }
  return rc;
}
