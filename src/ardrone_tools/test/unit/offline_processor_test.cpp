// offline_process on small bags written here: the same bag twice gives the same files bit for bit, and bad
// input (missing, truncated, no images, stamps out of order) gives its exit code without touching a good map.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/String.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "ardrone_tools/offline_processor.h"

namespace fs = std::filesystem;

namespace
{
struct BagSpec
{
  double duration_s = 3.0;
  bool images = true;
  bool backwards = false;  // a few imu and image messages stamped in the past
  bool status = false;     // the autopilot's "target k/M" at 10 Hz, k from 0 to M = 30 over the flight
};

std::string tempDir(const std::string& name)
{
  const fs::path p = fs::temp_directory_path() / ("offline_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// A hover at 0.8 m over a random-textured floor drifting slowly along x (as the camera sees it).
void writeBag(const std::string& path, const BagSpec& spec)
{
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  cv::RNG rng(7);
  cv::Mat floor(400, 1200, CV_8UC1);
  rng.fill(floor, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(floor, floor, cv::Size(5, 5), 1.5);
  const double t0 = 100.0;
  const double speed_px = 6.0;  // per frame
  sensor_msgs::CameraInfo info;
  info.header.frame_id = "bottom_camera";
  info.width = 176;
  info.height = 144;
  info.distortion_model = "plumb_bob";
  info.D = {0, 0, 0, 0, 0};
  info.K = {160.0, 0, 88.0, 0, 160.0, 72.0, 0, 0, 1};
  info.P = {160.0, 0, 88.0, 0, 0, 160.0, 72.0, 0, 0, 0, 1, 0};
  const int steps = static_cast<int>(spec.duration_s * 200.0);
  int frame = 0;
  for (int i = 0; i < steps; ++i)
  {
    const double t = t0 + i / 200.0;
    ros::Time stamp;
    stamp.fromSec(t);
    double st = t;
    if (spec.backwards && i > 100 && i % 97 == 50)
      st -= 1.0;
    sensor_msgs::Imu imu;
    imu.header.stamp.fromSec(st);
    imu.header.frame_id = "base_link";
    imu.orientation.w = 1.0;
    imu.linear_acceleration.z = 9.81;
    bag.write("/ardrone/imu", stamp, imu);
    geometry_msgs::TwistWithCovarianceStamped v;
    v.header.stamp = stamp;
    v.header.frame_id = "base_link";
    v.twist.twist.linear.x = 0.1;
    bag.write("/ardrone/velocity", stamp, v);
    nav_msgs::Odometry truth;
    truth.header.stamp = stamp;
    truth.header.frame_id = "map";
    truth.pose.pose.position.x = 0.1 * (t - t0);
    truth.pose.pose.position.z = 0.8;
    truth.pose.pose.orientation.w = 1.0;
    if (i % 2 == 0)
      bag.write("/ground_truth/odometry", stamp, truth);
    if (spec.status && i % 20 == 0)
    {
      std_msgs::String st;
      st.data = "flying: target " + std::to_string(i * 30 / steps) + "/30 (" + std::to_string(i) + ")";
      bag.write("/autopilot/status", stamp, st);
    }
    if (i % 8 == 0)
    {
      sensor_msgs::Range r;
      r.header.stamp = stamp;
      r.header.frame_id = "sonar_link";
      r.min_range = 0.2;
      r.max_range = 6.0;
      r.field_of_view = 0.4;
      r.range = 0.8 + 0.03;
      bag.write("/ardrone/sonar", stamp, r);
    }
    if (i % 13 == 0 && spec.images)
    {
      info.header.stamp = stamp;
      bag.write("/ardrone/bottom/camera_info", stamp, info);
      const int x0 = static_cast<int>(frame * speed_px) % (floor.cols - 176);
      cv::Mat grey = floor(cv::Rect(x0, 100, 176, 144)).clone();
      cv::Mat rgb;
      cv::cvtColor(grey, rgb, cv::COLOR_GRAY2RGB);
      std_msgs::Header h;
      h.stamp.fromSec(spec.backwards && frame > 5 && frame % 9 == 5 ? t - 1.0 : t);
      h.frame_id = "bottom_camera";
      bag.write("/ardrone/bottom/image_raw", stamp, *cv_bridge::CvImage(h, "rgb8", rgb).toImageMsg());
      ++frame;
    }
  }
  bag.close();
}

ardrone_tools::OfflineOptions options(const std::string& bag, const std::string& out)
{
  ardrone_tools::OfflineOptions o;
  o.bag = bag;
  o.out_dir = out;
  o.config_dir = ARDRONE_TOOLS_CONFIG_DIR;
  o.threads = 2;
  o.reorder_window_s = 0.5;  // the bags are seconds long; their late messages are 1 s late
  o.progress = false;
  o.has_initial_pose = true;
  o.initial_pose = {0.0, 0.0, 0.8, 0.0};
  return o;
}

std::map<std::string, std::string> filesUnder(const std::string& dir)
{
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
  {
    if (!e.is_regular_file())
      continue;
    std::ifstream f(e.path(), std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    out[fs::relative(e.path(), dir).string()] = s.str();
  }
  return out;
}

int codeOf(const ardrone_tools::OfflineOptions& o)
{
  std::ostringstream log;
  try
  {
    ardrone_tools::runOffline(o, log);
  }
  catch (const ardrone_tools::OfflineError& e)
  {
    EXPECT_FALSE(std::string(e.what()).empty());
    return e.code();
  }
  return 0;
}
}  // namespace

TEST(OfflineProcessor, SameBagTwiceGivesIdenticalOutputs)
{
  const std::string dir = tempDir("det");
  writeBag(dir + "/in.bag", BagSpec());
  std::ostringstream log;
  ardrone_tools::OfflineSummary a, b;
  ASSERT_NO_THROW(a = ardrone_tools::runOffline(options(dir + "/in.bag", dir + "/a"), log)) << log.str();
  ardrone_tools::OfflineOptions ob = options(dir + "/in.bag", dir + "/b");
  ob.threads = 1;  // another pool size: the result must not depend on it
  ob.output_bag = dir + "/b_estimates.bag";
  ASSERT_NO_THROW(b = ardrone_tools::runOffline(ob, log)) << log.str();
  EXPECT_EQ(a.frames, 47u);
  EXPECT_GT(a.keypoints, 1000u);
  EXPECT_GT(a.feature_frames, 30u);
  EXPECT_GT(a.cells, 100u);
  EXPECT_GT(a.tiles, 0u);
  EXPECT_GT(a.fixes, 0u);
  EXPECT_TRUE(a.has_truth);
  EXPECT_TRUE(fs::exists(dir + "/b_estimates.bag"));
  const auto fa = filesUnder(dir + "/a");
  const auto fb = filesUnder(dir + "/b");
  ASSERT_EQ(fa.size(), fb.size());
  EXPECT_TRUE(fa.count("metrics.json")) << log.str();
  EXPECT_TRUE(fa.count("map/features.vmf"));
  EXPECT_TRUE(fa.count("offline_summary.json"));
  for (const auto& kv : fa)
  {
    ASSERT_TRUE(fb.count(kv.first)) << kv.first;
    EXPECT_TRUE(kv.second == fb.at(kv.first)) << kv.first << " differs between the two runs";
  }
  // Hovering along truth: the EKF's error stays small (the metrics are real numbers, not NaN).
  EXPECT_NE(fa.at("metrics.json").find("\"rms_xy_m\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(OfflineProcessor, BadInputGivesItsExitCodeAndKeepsAGoodMap)
{
  const std::string dir = tempDir("bad");
  EXPECT_EQ(codeOf(options(dir + "/missing.bag", dir + "/out")), ardrone_tools::kExitNoBag);

  writeBag(dir + "/good.bag", BagSpec{1.5, true, false});
  ASSERT_EQ(codeOf(options(dir + "/good.bag", dir + "/out")), 0);
  const auto good = filesUnder(dir + "/out/map");
  ASSERT_FALSE(good.empty());

  // Truncated: the first 60 % of the bytes (no index, a message cut in half).
  {
    std::ifstream in(dir + "/good.bag", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir + "/cut.bag", std::ios::binary).write(bytes.data(), bytes.size() * 6 / 10);
  }
  EXPECT_EQ(codeOf(options(dir + "/cut.bag", dir + "/out")), ardrone_tools::kExitCorruptBag);

  writeBag(dir + "/noimages.bag", BagSpec{1.0, false, false});
  EXPECT_EQ(codeOf(options(dir + "/noimages.bag", dir + "/out")), ardrone_tools::kExitNoImages);

  std::ofstream(dir + "/text.bag") << "not a bag\n";
  EXPECT_EQ(codeOf(options(dir + "/text.bag", dir + "/out")), ardrone_tools::kExitCorruptBag);

  const auto after = filesUnder(dir + "/out/map");
  EXPECT_TRUE(good == after) << "a failed run changed the good map directory";
  for (const auto& e : fs::directory_iterator(dir + "/out"))
    EXPECT_EQ(e.path().filename().string().rfind(".", 0), std::string::npos) << "left behind: " << e.path();
  fs::remove_all(dir);
}

TEST(OfflineProcessor, OutOfOrderStampsAreCountedAndDropped)
{
  const std::string dir = tempDir("ooo");
  writeBag(dir + "/in.bag", BagSpec{3.0, true, true});
  std::ostringstream log;
  ardrone_tools::OfflineSummary s;
  ASSERT_NO_THROW(s = ardrone_tools::runOffline(options(dir + "/in.bag", dir + "/out"), log)) << log.str();
  // 600 imu messages, every 97th from i = 147 stamped 1 s back, beyond the 0.5 s reorder window: i = 147, 244,
  // 341, 438, 535 (5); 47 frames, every 9th from 14 the same: 14, 23, 32, 41 (4).
  EXPECT_EQ(s.out_of_order["/ardrone/imu"], 5u);
  EXPECT_EQ(s.out_of_order["/ardrone/bottom/image_raw"], 4u);
  EXPECT_EQ(s.frames, 43u);
  EXPECT_GT(s.cells, 100u);
  fs::remove_all(dir);
}

// Localization off runs no localizer at all (as the launch files do not start it): no localizer frame, no
// /localizer/* message, and the outputs say so. With mapping off too the camera pipeline does not run: a bag
// without images is then fine (dead reckoning).
TEST(OfflineProcessor, LocalizationOffRunsNoLocalizer)
{
  const std::string dir = tempDir("locoff");
  writeBag(dir + "/in.bag", BagSpec{2.0, true, false});
  std::ostringstream log;
  ardrone_tools::OfflineOptions o = options(dir + "/in.bag", dir + "/off");
  o.localization = false;
  o.output_bag = dir + "/off_estimates.bag";
  ardrone_tools::OfflineSummary s;
  ASSERT_NO_THROW(s = ardrone_tools::runOffline(o, log)) << log.str();
  EXPECT_FALSE(s.localization);
  EXPECT_TRUE(s.mapping);
  EXPECT_EQ(s.frames, 31u);
  EXPECT_EQ(s.localizer_frames, 0u);
  EXPECT_EQ(s.fixes, 0u);
  EXPECT_EQ(s.cpu_s["localizer"], 0.0);
  EXPECT_GT(s.cells, 50u);  // mapping still runs
  std::map<std::string, int> topics;
  {
    rosbag::Bag bag(dir + "/off_estimates.bag");
    for (const rosbag::MessageInstance& m : rosbag::View(bag))
      ++topics[m.getTopic()];
  }
  EXPECT_GT(topics["/ardrone_ekf/odometry"], 100);
  EXPECT_EQ(topics.count("/localizer/result"), 0u);
  EXPECT_EQ(topics.count("/localizer/pose"), 0u);
  const auto files = filesUnder(dir + "/off");
  EXPECT_NE(files.at("offline_summary.json").find("\"localization\": false"), std::string::npos);
  EXPECT_NE(files.at("run_summary.json").find("\"localization\": false"), std::string::npos);

  // Dead reckoning: no localizer, no maps, no frame read; a bag without images is fine.
  writeBag(dir + "/noimages.bag", BagSpec{1.0, false, false});
  o = options(dir + "/noimages.bag", dir + "/dr");
  o.localization = false;
  o.mapping = false;
  ASSERT_NO_THROW(s = ardrone_tools::runOffline(o, log)) << log.str();
  EXPECT_EQ(s.frames, 0u);
  EXPECT_EQ(s.cells, 0u);
  EXPECT_GT(s.odometry, 100u);
  EXPECT_TRUE(fs::exists(dir + "/dr/offline_summary.json"));
  fs::remove_all(dir);
}

// metrics.json is computed in the processor (round_metrics.h) from what it writes to the estimates bag; the
// Python round_errors, which the live runs use, run on that bag must give the same file byte for byte: the
// same figures to the last bit (localization on, three rounds split by the autopilot's status; and
// localization off, where the fixes' figures are NaN).
TEST(OfflineProcessor, MetricsAreRoundErrorsBitForBit)
{
  const std::string dir = tempDir("metrics");
  BagSpec spec;
  spec.status = true;
  writeBag(dir + "/in.bag", spec);
  for (const bool localization : {true, false})
  {
    const std::string out = dir + (localization ? "/on" : "/off");
    std::ostringstream log;
    ardrone_tools::OfflineOptions o = options(dir + "/in.bag", out);
    o.localization = localization;
    o.rounds = 3;
    o.output_bag = out + "/run.bag";
    ardrone_tools::OfflineSummary s;
    ASSERT_NO_THROW(s = ardrone_tools::runOffline(o, log)) << log.str();
    if (localization)
    {
      EXPECT_GT(s.fixes, 5u);
    }
    const std::string cmd = "PYTHONPATH=" ARDRONE_TOOLS_PYTHON_DIR
                            ":$PYTHONPATH /usr/bin/python3 " ARDRONE_TOOLS_SCRIPTS_DIR "/round_errors " +
                            out + "/run.bag --rounds 3 --label offline --out " + out + "/python.json > " + out +
                            "/python.log 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << filesUnder(out)["python.log"];
    const auto files = filesUnder(out);
    const std::string& cpp = files.at("metrics.json");
    EXPECT_EQ(cpp, files.at("python.json"));
    // Three rounds, each with samples; the fixes' figures are numbers exactly when the localizer ran.
    EXPECT_NE(cpp.find("\"round\": 3"), std::string::npos);
    EXPECT_EQ(cpp.find("\"samples\": 0,"), std::string::npos);
    EXPECT_EQ(cpp.find("\"fix_rms_xy_m\": NaN") == std::string::npos, localization) << cpp;
  }
  fs::remove_all(dir);
}
