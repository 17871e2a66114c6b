// The 640x360 stream: the upscale-and-crop geometry against hand-derived answers (a projected
// point lands on the pixel the scaled intrinsics give), libx264 encoding in PaVE decoded by
// ardrone_driver's parser and decoder (IDR with SPS/PPS first, P frames after, forced IDRs, the
// picture's PSNR), and the calibration YAML writer read back by the simulator's loader.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "ardrone_driver/video_decoder.h"
#include "ardrone_emulator/video_stream.h"
#include "ardrone_protocol/pave.h"
#include "ardrone_sim/camera.h"
#include "ardrone_sim/simulator.h"

namespace ardrone_emulator
{
namespace
{
TEST(StreamGeometry, TheBottomQvgaIsUpscaledTwiceAndCroppedBy60Rows)
{
  const StreamMapping m = streamMapping(320, 240);
  EXPECT_DOUBLE_EQ(m.scale_x, 2.0);
  EXPECT_DOUBLE_EQ(m.scale_y, 2.0);
  EXPECT_EQ(m.scaled_height_px, 480);
  EXPECT_EQ(m.crop_rows, 60);
  // Pixel centres: the camera's centre (159.5, 119.5) is the stream's (319.5, 179.5); the top-left
  // pixel centre (0, 0) covers stream pixels 0..1, centre 0.5.
  EXPECT_DOUBLE_EQ(m.u(159.5), 319.5);
  EXPECT_DOUBLE_EQ(m.v(119.5), 179.5);
  EXPECT_DOUBLE_EQ(m.u(0.0), 0.5);
  EXPECT_DOUBLE_EQ(m.v(30.0), 0.5);

  const StreamMapping same = streamMapping(640, 360);
  EXPECT_DOUBLE_EQ(same.scale_x, 1.0);
  EXPECT_EQ(same.crop_rows, 0);
  const StreamMapping wide = streamMapping(640, 240);  // shorter than the stream: padded
  EXPECT_EQ(wide.crop_rows, -60);
  EXPECT_THROW(streamMapping(0, 240), std::invalid_argument);
}

TEST(StreamGeometry, StreamIntrinsicsProjectLikeTheScaledImage)
{
  const visual_map::PinholeCamera bottom =
      ardrone_sim::resolveCamera(ardrone_sim::CameraId::kBottom, 2, ardrone_sim::CameraSetup());
  const visual_map::CameraIntrinsics s = streamIntrinsics(bottom.intrinsics());
  EXPECT_EQ(s.width_px, 640);
  EXPECT_EQ(s.height_px, 360);
  const double f = 160.0 / std::tan(32.0 * M_PI / 180.0);
  EXPECT_NEAR(s.fx, 2.0 * f, 1e-9);
  EXPECT_NEAR(s.fy, 2.0 * f, 1e-9);
  EXPECT_NEAR(s.cx, 319.5, 1e-12);
  EXPECT_NEAR(s.cy, 179.5, 1e-12);
  // Any point: its stream pixel = the mapping of its camera pixel.
  const visual_map::PinholeCamera stream(s);
  const StreamMapping m = streamMapping(320, 240);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.1, -0.05, 1.0), Eigen::Vector3d(-0.3, 0.2, 0.8)})
  {
    Eigen::Vector2d px_cam, px_stream;
    ASSERT_TRUE(bottom.projectPoint(p, &px_cam));
    ASSERT_TRUE(stream.projectPoint(p, &px_stream));
    EXPECT_NEAR(px_stream.x(), m.u(px_cam.x()), 1e-9);
    EXPECT_NEAR(px_stream.y(), m.v(px_cam.y()), 1e-9);
  }
}

TEST(StreamGeometry, AMarkedCameraPixelLandsOnItsStreamPixels)
{
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  image.at<cv::Vec3b>(100, 200) = cv::Vec3b(255, 255, 255);
  cv::Mat stream;
  toStreamImage(image, &stream);
  ASSERT_EQ(stream.cols, 640);
  ASSERT_EQ(stream.rows, 360);
  // Camera pixel (200, 100) covers stream columns 400..401 and rows 200..201 of the upscale,
  // rows 140..141 after the 60-row crop.
  cv::Point max_at;
  cv::Mat gray;
  cv::cvtColor(stream, gray, cv::COLOR_RGB2GRAY);
  cv::minMaxLoc(gray, nullptr, nullptr, nullptr, &max_at);
  EXPECT_GE(max_at.x, 400);
  EXPECT_LE(max_at.x, 401);
  EXPECT_GE(max_at.y, 140);
  EXPECT_LE(max_at.y, 141);
}

// Encodes `frames` pictures and decodes them with the driver's PaVE parser and decoder.
struct RoundTrip
{
  int idr = 0;
  int p = 0;
  int decoded = 0;
  double min_psnr = 1e9;
  std::vector<uint8_t> first_types;
};

RoundTrip encodeAndDecode(const std::vector<cv::Mat>& pictures, const std::vector<int>& force_idr_at)
{
  H264Encoder::Params params;
  params.fps = 15;
  params.gop_frames = 30;
  params.bitrate_kbps = 2000;
  H264Encoder encoder(params);
  ardrone_protocol::PaveParser parser;
  ardrone_driver::VideoDecoder decoder;
  RoundTrip r;
  uint64_t position = 0;
  for (size_t i = 0; i < pictures.size(); ++i)
  {
    const bool force = std::find(force_idr_at.begin(), force_idr_at.end(), static_cast<int>(i)) != force_idr_at.end();
    EncodedFrame f;
    EXPECT_TRUE(encoder.encode(pictures[i], force || i == 0, &f));
    const std::vector<uint8_t> bytes = paveFrame(f, static_cast<uint32_t>(i), static_cast<uint32_t>(i * 66), position);
    position += f.annexb.size();
    parser.feed(bytes.data(), bytes.size());
    ardrone_protocol::PaveFrame frame;
    EXPECT_TRUE(parser.next(frame));
    EXPECT_EQ(frame.header.frame_number, i);
    EXPECT_EQ(frame.header.timestamp_ms, i * 66);
    r.first_types.push_back(frame.header.frame_type);
    if (frame.header.frame_type == ardrone_protocol::kPaveFrameIdr)
    {
      ++r.idr;
      EXPECT_GT(frame.header.header1_size, 0);
      EXPECT_GT(frame.header.header2_size, 0);
    }
    else
    {
      ++r.p;
    }
    ardrone_driver::DecodedImage image;
    if (decoder.decode(frame, image) == ardrone_driver::VideoDecodeStatus::kImage)
    {
      ++r.decoded;
      EXPECT_EQ(image.width, 640u);
      EXPECT_EQ(image.height, 360u);
      r.min_psnr = std::min(r.min_psnr, cv::PSNR(cv::Mat(360, 640, CV_8UC3, image.rgb.data()), pictures[i]));
    }
  }
  return r;
}

TEST(H264Stream, RenderedFloorSurvivesEncodingInPave)
{
  ardrone_sim::SimParams sp;
  sp.noise.enabled = false;
  ardrone_sim::Simulator sim(sp, std::make_shared<ardrone_sim::World>(
                                     ardrone_sim::loadWorld(std::string(ARDRONE_CONFIG_DIR) + "/worlds/gym.yaml")));
  ASSERT_TRUE(sim.takeoff());
  ardrone_sim::PilotCommand forward;
  forward.hover = false;
  forward.forward = 0.3;
  sim.setCommand(forward);
  std::vector<cv::Mat> pictures;
  for (int i = 0; i < 1200 && pictures.size() < 45; ++i)  // 6 s at 200 Hz; a render every ~66 ms
  {
    sim.step();
    if (i >= 400 && i % 13 == 0)
    {
      cv::Mat render, stream;
      sim.render(ardrone_sim::CameraId::kBottom, &render);
      toStreamImage(render, &stream);
      pictures.push_back(stream);
    }
  }
  ASSERT_EQ(pictures.size(), 45u);
  const RoundTrip r = encodeAndDecode(pictures, {40});
  EXPECT_EQ(r.decoded, 45);
  EXPECT_EQ(r.first_types[0], ardrone_protocol::kPaveFrameIdr);
  EXPECT_EQ(r.first_types[1], ardrone_protocol::kPaveFrameP);
  EXPECT_EQ(r.first_types[30], ardrone_protocol::kPaveFrameIdr) << "GOP of 30";
  EXPECT_EQ(r.first_types[40], ardrone_protocol::kPaveFrameIdr) << "forced IDR";
  EXPECT_EQ(r.idr, 3);
  EXPECT_EQ(r.p, 42);
  EXPECT_GT(r.min_psnr, 28.0);
  std::cout << "worst PSNR over 45 frames of a moving floor at 2 Mbit/s: " << r.min_psnr << " dB\n";
}

TEST(H264Stream, RefusesPicturesOfTheWrongSize)
{
  H264Encoder encoder(H264Encoder::Params{});
  EncodedFrame f;
  EXPECT_FALSE(encoder.encode(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(9)), true, &f));
  EXPECT_FALSE(encoder.encode(cv::Mat(360, 640, CV_8UC1, cv::Scalar::all(9)), true, &f));
  H264Encoder::Params bad;
  bad.bitrate_kbps = 5;
  EXPECT_THROW(H264Encoder{bad}, std::invalid_argument);
}

TEST(StreamGeometry, CalibrationYamlReadsBackThroughTheSimulatorsLoader)
{
  const visual_map::CameraIntrinsics s = streamIntrinsics(
      ardrone_sim::resolveCamera(ardrone_sim::CameraId::kBottom, 2, ardrone_sim::CameraSetup()).intrinsics());
  const std::string path = ::testing::TempDir() + "/stream_calibration.yaml";
  {
    std::ofstream out(path);
    out << cameraInfoYaml(s, "ardrone_bottom");
  }
  const visual_map::CameraIntrinsics back = ardrone_sim::loadCameraCalibration(path);
  EXPECT_EQ(compareIntrinsics(back, s, 1e-6), "");
  visual_map::CameraIntrinsics moved = s;
  moved.cy += 2.0;
  EXPECT_NE(compareIntrinsics(moved, s, 0.5).find("cy"), std::string::npos);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace ardrone_emulator
