// The Simulator facade: the hover statistics of section 4.1.1, bit-for-bit repeatability with a
// seed, camera scheduling (rate, latency, drops, channels) and the image effects.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "ardrone_sim/simulator.h"

namespace ardrone_sim
{
namespace
{
std::shared_ptr<World> checkerWorld()
{
  return std::make_shared<World>(loadWorld(std::string(ARDRONE_SIM_TEST_DATA_DIR) + "/checker_world.yaml"));
}

SimParams quietParams()
{
  SimParams p;
  p.noise.enabled = false;
  p.bottom_camera.fps = 30.0;
  p.front_camera.fps = 30.0;
  return p;
}

void stepFor(Simulator* sim, double seconds)
{
  const int steps = static_cast<int>(std::lround(seconds / sim->params().step_s));
  for (int i = 0; i < steps; ++i)
  {
    sim->step();
  }
}

void takeoffAndSettle(Simulator* sim)
{
  ASSERT_TRUE(sim->takeoff());
  stepFor(sim, 5.0);
  ASSERT_EQ(sim->truth().flight_state, FlightState::kHovering);
}

// FNV-1a over raw bytes.
struct Hash
{
  uint64_t h = 1469598103934665603ULL;
  void add(const void* data, std::size_t n)
  {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i)
    {
      h = (h ^ p[i]) * 1099511628211ULL;
    }
  }
  void add(double v)
  {
    add(&v, sizeof v);
  }
  void add(const Eigen::Vector3d& v)
  {
    add(v.data(), 3 * sizeof(double));
  }
};

// Hash of the navdata stream, the truth and every delivered image of a 4 s flight with all
// noise on.
uint64_t runHash(uint64_t seed)
{
  SimParams p;
  p.seed = seed;
  p.bottom_camera.fps = 30.0;
  Simulator sim(p, checkerWorld());
  Hash hash;
  PilotCommand forward;
  forward.hover = false;
  forward.forward = 0.05;
  forward.yaw_left = 0.1;
  sim.takeoff();
  for (int i = 0; i < 800; ++i)
  {
    if (i == 400)
    {
      sim.setCommand(forward);
    }
    sim.step();
    const SensorSample& s = sim.sensors();
    hash.add(s.roll_rad);
    hash.add(s.pitch_rad);
    hash.add(s.yaw_rad);
    hash.add(s.velocity_mps);
    hash.add(s.linear_acceleration_mps2);
    hash.add(s.angular_velocity_radps);
    hash.add(s.altitude_m);
    hash.add(s.sonar_range_m);
    hash.add(s.magnetic_field_t);
    hash.add(s.pressure_pa);
    hash.add(sim.truth().position_m);
    for (const CameraFrame& f : sim.takeFrames())
    {
      hash.add(f.capture_time_s);
      hash.add(f.delivery_time_s);
      hash.add(f.image_rgb.data, f.image_rgb.total() * f.image_rgb.elemSize());
    }
  }
  return hash.h;
}

TEST(Simulator, SameSeedIsBitForBitRepeatable)
{
  const uint64_t a = runHash(11);
  const uint64_t b = runHash(11);
  const uint64_t c = runHash(12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// Section 4.1.1 over 40 hovers of 35 s: the 2-D velocity error |v_reported - v_true| has mean
// 0.0422 m/s and variance 0.0012 m^2/s^2 (each within 20%). Also printed: the norm of the
// reported velocity (the true motion wanders a little), the true position wander, and the
// position obtained by integrating the reported velocity as the paper did (0.0707 m).
TEST(Simulator, HoverStatisticsMatchSection411)
{
  double sum_e = 0.0;
  double sum_e2 = 0.0;
  double sum_v = 0.0;
  double sum_v2 = 0.0;
  double sum_dr = 0.0;
  double sum_dr2 = 0.0;
  double sum_true = 0.0;
  int64_t n = 0;
  for (int run = 0; run < 40; ++run)
  {
    SimParams p;
    p.seed = 1000 + run;
    p.bottom_camera.fps = 1.0;
    Simulator sim(p, checkerWorld());
    takeoffAndSettle(&sim);
    const Eigen::Vector3d p0 = sim.truth().position_m;
    Eigen::Vector2d dead_reckoned = Eigen::Vector2d::Zero();
    for (int i = 0; i < 7000; ++i)
    {
      sim.step();
      const double e = sim.velocityError().norm();
      const Eigen::Vector2d v = sim.sensors().velocity_mps.head<2>();
      const double yaw = sim.truth().yaw_rad;
      dead_reckoned += 0.005 * Eigen::Vector2d(std::cos(yaw) * v.x() - std::sin(yaw) * v.y(),
                                               std::sin(yaw) * v.x() + std::cos(yaw) * v.y());
      sum_e += e;
      sum_e2 += e * e;
      sum_v += v.norm();
      sum_v2 += v.squaredNorm();
      sum_dr += dead_reckoned.norm();
      sum_dr2 += dead_reckoned.squaredNorm();
      sum_true += (sim.truth().position_m - p0).head<2>().norm();
      ++n;
    }
  }
  const double mean_e = sum_e / n;
  const double var_e = sum_e2 / n - mean_e * mean_e;
  const double mean_v = sum_v / n;
  const double var_v = sum_v2 / n - mean_v * mean_v;
  const double mean_dr = sum_dr / n;
  const double var_dr = sum_dr2 / n - mean_dr * mean_dr;
  std::printf("hover: velocity error mean %.4f m/s var %.5f m^2/s^2 (paper 0.0422, 0.0012)\n", mean_e, var_e);
  std::printf(
      "hover: reported |v| mean %.4f var %.5f; integrated position mean %.4f m var %.5f m^2 (paper 0.0707, "
      "0.0012); true wander mean %.4f m\n",
      mean_v, var_v, mean_dr, var_dr, sum_true / n);
  EXPECT_NEAR(mean_e, 0.0422, 0.2 * 0.0422);
  EXPECT_NEAR(var_e, 0.0012, 0.2 * 0.0012);
  // The reported velocity includes the (small) true wander: still within 20% of the paper.
  EXPECT_NEAR(mean_v, 0.0422, 0.2 * 0.0422);
  EXPECT_NEAR(var_v, 0.0012, 0.2 * 0.0012);
  // Integrated like the paper's position figure: within 30% (a random walk: wider spread).
  EXPECT_NEAR(mean_dr, 0.0707, 0.3 * 0.0707);
  // The truth wanders, a little.
  EXPECT_GT(sum_true / n, 0.01);
  EXPECT_LT(sum_true / n, 0.0707);
}

TEST(Simulator, NoiseOffHoversPerfectly)
{
  Simulator sim(quietParams(), checkerWorld());
  takeoffAndSettle(&sim);
  const Eigen::Vector3d p0 = sim.truth().position_m;
  stepFor(&sim, 10.0);
  EXPECT_EQ((sim.truth().position_m - p0).norm(), 0.0);
  EXPECT_EQ(sim.sensors().velocity_mps.norm(), 0.0);
  EXPECT_EQ(sim.velocityError().norm(), 0.0);
}

TEST(Simulator, CamerasFollowTheirRateAndChannel)
{
  SimParams p = quietParams();
  Simulator sim(p, checkerWorld());
  EXPECT_EQ(sim.videoChannelCount(), 2);
  EXPECT_TRUE(sim.cameraActive(CameraId::kBottom));
  EXPECT_FALSE(sim.cameraActive(CameraId::kFront));
  stepFor(&sim, 2.0);
  std::vector<CameraFrame> frames = sim.takeFrames();
  EXPECT_NEAR(static_cast<double>(frames.size()), 60.0, 1.0);
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    EXPECT_EQ(frames[i].camera, CameraId::kBottom);
    EXPECT_EQ(frames[i].image_rgb.cols, 320);
    EXPECT_EQ(frames[i].image_rgb.rows, 240);
    EXPECT_DOUBLE_EQ(frames[i].delivery_time_s, frames[i].capture_time_s) << "no latency with noise off";
    if (i > 0)
    {
      EXPECT_NEAR(frames[i].capture_time_s - frames[i - 1].capture_time_s, 1.0 / 30.0, 0.0051);
      EXPECT_EQ(frames[i].frame_number, frames[i - 1].frame_number + 1);
    }
  }
  sim.toggleCamera();
  EXPECT_EQ(sim.videoChannel(), 0);
  stepFor(&sim, 1.0);
  frames = sim.takeFrames();
  ASSERT_FALSE(frames.empty());
  for (const CameraFrame& f : frames)
  {
    EXPECT_EQ(f.camera, CameraId::kFront);
    EXPECT_EQ(f.image_rgb.cols, 640);
  }
  sim.setVideoChannel(5);
  EXPECT_EQ(sim.videoChannel(), 1);
  sim.setVideoChannel(-1);
  EXPECT_EQ(sim.videoChannel(), 1);

  SimParams one = quietParams();
  one.sensors.drone_model = 1;
  one.video_channel = 2;
  Simulator ar1(one, checkerWorld());
  EXPECT_EQ(ar1.videoChannelCount(), 4);
  stepFor(&ar1, 1.0);
  int front = 0;
  int bottom = 0;
  for (const CameraFrame& f : ar1.takeFrames())
  {
    (f.camera == CameraId::kFront ? front : bottom)++;
    if (f.camera == CameraId::kBottom)
    {
      EXPECT_EQ(f.image_rgb.cols, 176);
    }
  }
  EXPECT_GT(front, 25);
  EXPECT_GT(bottom, 25) << "picture-in-picture channels stream both cameras";
}

TEST(Simulator, VideoLatencyAndDrops)
{
  SimParams p = quietParams();
  p.noise.enabled = true;
  p.noise.velocity.enabled = false;
  p.noise.wander.enabled = false;
  p.noise.image.enabled = false;
  p.noise.white_balance.enabled = false;
  p.noise.motion_blur.enabled = false;
  p.noise.video_latency.latency_s = 0.1;
  p.noise.video_latency.jitter_s = 0.01;
  p.noise.frame_drops.probability = 0.3;
  p.bottom_camera.fps = 60.0;
  Simulator sim(p, checkerWorld());
  stepFor(&sim, 10.0);
  const std::vector<CameraFrame> frames = sim.takeFrames();
  EXPECT_NEAR(static_cast<double>(frames.size()), 0.7 * 600.0 - 0.7 * 6.0, 40.0) << "30% dropped, 0.1 s in flight";
  uint32_t last_number = 0;
  double last_delivery = 0.0;
  for (const CameraFrame& f : frames)
  {
    const double latency = f.delivery_time_s - f.capture_time_s;
    EXPECT_GE(latency, 0.09 - 1e-9);
    EXPECT_LE(latency, 0.11 + 0.0051);
    EXPECT_GE(f.delivery_time_s, last_delivery);
    EXPECT_GT(f.frame_number, last_number);
    last_number = f.frame_number;
    last_delivery = f.delivery_time_s;
  }
  EXPECT_GT(last_number, frames.size()) << "dropped frames still consume frame numbers";
}

TEST(Simulator, WhiteBalanceNoiseAndBlur)
{
  NoiseParams n;
  n.image.sigma = 3.0;
  n.white_balance.time_constant_s = 0.2;
  n.white_balance.strength = 1.0;
  const visual_map::PinholeCamera cam = visual_map::PinholeCamera::fromHorizontalFov(160, 120, 1.0);
  CameraSimulator camera(CameraId::kBottom, cam, Eigen::Isometry3d::Identity(), 30.0, n, 3);

  // Gray world: a yellowish flat field becomes neutral, the gains settle, the noise has sigma 3.
  cv::Mat image;
  for (int i = 0; i < 60; ++i)
  {
    image = cv::Mat(120, 160, CV_8UC3, cv::Scalar(180, 150, 90));
    camera.applyEffects(Eigen::Vector2d::Zero(), 1.0 / 30.0, &image);
  }
  const cv::Scalar mean = cv::mean(image);
  EXPECT_NEAR(mean[0], 140.0, 2.0);
  EXPECT_NEAR(mean[1], 140.0, 2.0);
  EXPECT_NEAR(mean[2], 140.0, 2.0);
  EXPECT_NEAR(camera.whiteBalanceGains()[2], 140.0 / 90.0, 0.01);
  // Half strength: the gain is the square root of the full correction.
  n.white_balance.strength = 0.5;
  CameraSimulator half(CameraId::kBottom, cam, Eigen::Isometry3d::Identity(), 30.0, n, 3);
  cv::Mat yellow(120, 160, CV_8UC3, cv::Scalar(180, 150, 90));
  half.applyEffects(Eigen::Vector2d::Zero(), 1.0 / 30.0, &yellow);
  EXPECT_NEAR(half.whiteBalanceGains()[2], std::sqrt(140.0 / 90.0), 1e-9);
  EXPECT_NEAR(half.whiteBalanceGains()[0], std::sqrt(140.0 / 180.0), 1e-9);
  cv::Scalar m;
  cv::Scalar sd;
  cv::meanStdDev(image, m, sd);
  EXPECT_NEAR(sd[0], 3.0, 0.3);

  // Blur along x by 6 px spreads a vertical edge over ~6 px; blur along y leaves it sharp.
  NoiseParams blur_only;
  blur_only.image.enabled = false;
  blur_only.white_balance.enabled = false;
  CameraSimulator blurrer(CameraId::kBottom, cam, Eigen::Isometry3d::Identity(), 30.0, blur_only, 3);
  auto edgeWidth = [](const cv::Mat& img)
  {
    int width = 0;
    for (int u = 0; u < img.cols; ++u)
    {
      const int v = img.at<cv::Vec3b>(60, u)[0];
      width += (v > 10 && v < 245) ? 1 : 0;
    }
    return width;
  };
  cv::Mat edge(120, 160, CV_8UC3, cv::Scalar::all(0));
  edge.colRange(80, 160).setTo(cv::Scalar::all(255));
  cv::Mat along_x = edge.clone();
  blurrer.applyEffects(Eigen::Vector2d(6.0, 0.0), 1.0 / 30.0, &along_x);
  cv::Mat along_y = edge.clone();
  blurrer.applyEffects(Eigen::Vector2d(0.0, 6.0), 1.0 / 30.0, &along_y);
  EXPECT_GE(edgeWidth(along_x), 5);
  EXPECT_LE(edgeWidth(along_x), 7);
  EXPECT_EQ(edgeWidth(along_y), 0);
}

// Flying over the test world's box: the sonar sees it, the fused altitude does not.
TEST(Simulator, SonarSeesTheBoxInFlight)
{
  SimParams p = quietParams();
  p.initial_pose.x_m = 0.3;
  Simulator sim(p, checkerWorld());
  takeoffAndSettle(&sim);
  PilotCommand c;
  c.hover = false;
  c.forward = 0.02;
  sim.setCommand(c);
  double min_sonar = 10.0;
  for (int i = 0; i < 1200; ++i)
  {
    sim.step();
    if (sim.sensors().sonar_updated)
    {
      min_sonar = std::min(min_sonar, sim.sensors().sonar_range_m);
    }
    EXPECT_NEAR(sim.sensors().altitude_m, sim.truth().position_m.z(), 1e-12);
  }
  EXPECT_GT(sim.truth().position_m.x(), 1.0) << "flew over the box (x 0.6 .. 1.0)";
  EXPECT_NEAR(min_sonar, sim.truth().position_m.z() - 0.03 - 0.3, 0.01);
}

TEST(Simulator, RefusesAnInitialPoseOffTheSurface)
{
  SimParams p = quietParams();
  p.initial_pose.x_m = 0.8;  // on the box (0.3 m high)
  p.initial_pose.z_m = 0.0;
  try
  {
    Simulator sim(p, checkerWorld());
    FAIL() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("initial_pose.z"), std::string::npos) << e.what();
  }
  p.initial_pose.z_m = 0.3;
  Simulator on_box(p, checkerWorld());
  EXPECT_NEAR(on_box.truth().position_m.z(), 0.3 + p.motion.landedHeight(), 1e-12);
  p.video_channel = 2;
  EXPECT_THROW(Simulator(p, checkerWorld()), std::invalid_argument);
}

}  // namespace
}  // namespace ardrone_sim
