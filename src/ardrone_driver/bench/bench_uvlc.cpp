// bench_uvlc --out DIR [--data DIR]: AR.Drone 1.0 UVLC codec throughput on one core. The input is
// a real photograph: the first H.264 IDR picture of test/data/pave.bin (decoded once with
// libavcodec), cropped to 320x240 (the 1.0 stream picture) and 176x144 (its bottom camera).
// Rates are per second of the benchmark thread's CPU time (one core). Decode = UvlcDecoder::decode (bitstream to planar
// YCbCr) alone and followed by the rgb8 conversion the node publishes; encode = UvlcEncoder::encodeRgb. Quantizers 31
// (the 1.0 firmware's default: table mode, steps of 2), 6 (the SDK's host default) and 1 (finest). Prints a table,
// writes DIR/uvlc.json (ardrone_common's bench report). The goal: decode >= 1000 fps at 320x240, so decoding is never
// the bottleneck of a 15 fps stream.

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "../test/capture_pictures.h"
#include "ardrone_common/bench_report.h"
#include "ardrone_driver/video_decoder.h"
#include "ardrone_protocol/pave.h"
#include "ardrone_protocol/uvlc_codec.h"

namespace ardrone_driver
{
namespace
{
using ardrone_protocol::psnr8;
using ardrone_protocol::rgbFromYuv;
using ardrone_protocol::UvlcDecoder;
using ardrone_protocol::UvlcEncoder;
using ardrone_protocol::UvlcStatus;
using ardrone_protocol::YuvPicture;
using Clock = std::chrono::steady_clock;
constexpr double kMinSeconds = 1.0;

double threadCpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Runs body() until kMinSeconds of wall time have passed. Returns calls per second of this
// thread's CPU time (one core; robust to other processes sharing the machine); wall_rate gets the
// calls per second of wall time.
template <typename F>
double rate(F body, double& wall_rate)
{
  int n = 0;
  const Clock::time_point t0 = Clock::now();
  const double c0 = threadCpuSeconds();
  double elapsed = 0.0;
  do
  {
    for (int k = 0; k < 20; ++k)
    {
      body();
    }
    n += 20;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  } while (elapsed < kMinSeconds);
  wall_rate = n / elapsed;
  return n / (threadCpuSeconds() - c0);
}

void benchSize(const std::vector<uint8_t>& rgb, int w, int h, int quant,
               std::vector<std::pair<std::string, double>>& figures)
{
  const std::string tag = std::to_string(w) + "x" + std::to_string(h) + "_q" + std::to_string(quant);
  UvlcEncoder enc(UvlcEncoder::Params{quant});
  const std::vector<uint8_t> bytes = enc.encodeRgb(rgb.data(), w, h, static_cast<size_t>(w) * 3, 1);
  UvlcDecoder dec;
  YuvPicture pic;
  std::vector<uint8_t> out;
  if (dec.decode(bytes.data(), bytes.size(), pic) != UvlcStatus::kPicture || !rgbFromYuv(pic, 0, 0, w, h, out))
  {
    std::fprintf(stderr, "bench_uvlc: %s does not decode: %s\n", tag.c_str(), dec.lastErrorDetail().c_str());
    std::exit(1);
  }
  figures.emplace_back("picture_" + tag + "_bytes", static_cast<double>(bytes.size()));
  figures.emplace_back("psnr_" + tag + "_db", psnr8(rgb.data(), out.data(), out.size()));
  std::vector<uint8_t> encoded;
  const auto decode = [&] { dec.decode(bytes.data(), bytes.size(), pic); };
  const auto decode_rgb = [&]
  {
    dec.decode(bytes.data(), bytes.size(), pic);
    rgbFromYuv(pic, 0, 0, w, h, out);
  };
  const auto encode = [&] { encoded = enc.encodeRgb(rgb.data(), w, h, static_cast<size_t>(w) * 3, 1); };
  double wall = 0.0;
  figures.emplace_back("decode_" + tag + "_fps", rate(decode, wall));
  figures.emplace_back("decode_" + tag + "_wall_fps", wall);
  figures.emplace_back("decode_rgb_" + tag + "_fps", rate(decode_rgb, wall));
  figures.emplace_back("encode_" + tag + "_fps", rate(encode, wall));
  if (dec.totalErrors() != 0 || encoded != bytes)
  {
    std::fprintf(stderr, "bench_uvlc: %s: errors while timing\n", tag.c_str());
    std::exit(1);
  }
}
}  // namespace
}  // namespace ardrone_driver

int main(int argc, char** argv)
{
  ardrone_common::BenchArgs args("ardrone_driver: AR.Drone 1.0 UVLC codec throughput on one core.");
  args.option("data", ARDRONE_DRIVER_TEST_DATA, "directory of pave.bin");
  if (!args.parse(argc, argv))
  {
    return 2;
  }
  const std::string data_dir = args.get("data");
  uint32_t width = 0;
  uint32_t height = 0;
  const std::vector<std::vector<uint8_t>> photos =
      ardrone_driver::captureIdrPictures(data_dir + "/pave.bin", width, height);
  if (photos.empty())
  {
    std::fprintf(stderr, "bench_uvlc: no picture decoded from %s/pave.bin (use --data DIR)\n", data_dir.c_str());
    return 1;
  }
  const std::vector<uint8_t>& photo = photos.front();
  if (width < 320 || height < 240)
  {
    std::fprintf(stderr, "bench_uvlc: capture picture %ux%u is smaller than 320x240\n", width, height);
    return 1;
  }
  const std::vector<uint8_t> qvga = ardrone_driver::crop(photo, width, (width - 320) / 2, (height - 240) / 2, 320, 240);
  const std::vector<uint8_t> qcif = ardrone_driver::crop(photo, width, 40, 100, 176, 144);
  std::vector<std::pair<std::string, double>> figures;
  for (int quant : {31, 6, 1})
  {
    ardrone_driver::benchSize(qvga, 320, 240, quant, figures);
    ardrone_driver::benchSize(qcif, 176, 144, quant, figures);
  }

  ardrone_common::BenchReport report(
      "uvlc",
      "ardrone_driver UVLC codec (Release, one core): decode (bitstream to YCbCr 4:2:0), decode + rgb8, and encode "
      "rates on a real photograph (first IDR of pave.bin, cropped to 320x240 and 176x144), quantizers 31 (firmware "
      "default), 6 and 1; goal decode_320x240_q31_fps >= 1000. *_fps: pictures per second of one core's CPU time, "
      "*_wall_fps: per second of wall time (lower when other processes share the core)");
  for (const auto& f : figures)
  {
    const auto endsWith = [&](const std::string& suffix)
    {
      return f.first.size() > suffix.size() &&
             f.first.compare(f.first.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    report.add(f.first, f.second,
               endsWith("_fps")     ? "fps"
               : endsWith("_bytes") ? "bytes"
               : endsWith("_db")    ? "dB"
                                    : "");
  }
  return ardrone_common::finishBench(report, args);
}
