// Benchmark of the maps' per-frame work on one core (thread CPU time, and wall time, which on a
// shared machine includes waiting for the CPU): feature extraction (SIFT), texture warp,
// feature-map update (cast to the floor + eq. 9-10) and elevation insert (one sonar cone), median
// and p99 at 176x144, 320x240 and 640x360; the memory of a 20 x 20 m map; and the window query
// on maps of 100 m^2 and 10,000 m^2 (same density, same 2 x 2 m window). Frames are rendered from
// a synthetic floor with exact poses. Prints a table and writes DIR/visual_map.json.
#include <time.h>
#include <algorithm>

#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "../test/unit/synthetic_floor.h"
#include "ardrone_common/bench_report.h"
#include "visual_map/elevation_map.h"
#include "visual_map/feature_extractor.h"
#include "visual_map/feature_map.h"
#include "visual_map/texture_map.h"

namespace
{
using Clock = std::chrono::steady_clock;
using visual_map::test::bottomCameraAt;

double msSince(Clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// CPU time of this thread, ms: the cost of the work itself, whatever else the machine runs.
double threadCpuMs()
{
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// Times one call: CPU ms into cpu, wall ms into wall.
template <typename F>
void timed(F f, std::vector<double>* cpu, std::vector<double>* wall)
{
  const double c0 = threadCpuMs();
  const auto t0 = Clock::now();
  f();
  wall->push_back(msSince(t0));
  cpu->push_back(threadCpuMs() - c0);
}

double percentile(std::vector<double> v, double p)
{
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::round(p * (v.size() - 1))))];
}

Eigen::Isometry3d sonarAt(const Eigen::Isometry3d& T_world_camera)
{
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
  S.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  S.translation() = T_world_camera.translation();
  return S;
}

}  // namespace

int main(int argc, char** argv)
{
  ardrone_common::BenchArgs args("visual_map per-frame work, map memory and window query (one core)");
  args.option("frames", "40", "frames timed per resolution");
  if (!args.parse(argc, argv))
    return 2;
  cv::setNumThreads(1);
  const int frames = std::max(5, static_cast<int>(args.getDouble("frames")));
  ardrone_common::BenchReport report("visual_map", "visual_map_core, Release, cv::setNumThreads(1), synthetic floor");
  report.note("frames_per_resolution", std::to_string(frames));

  const visual_map::test::SyntheticFloor floor = visual_map::test::makeFloor(6.0, 6.0, {}, 7, 0.004);
  const visual_map::FeatureExtractor extractor{visual_map::ExtractorParams()};
  visual_map::DescriptorLayout sift;
  sift.type = "SIFT";
  sift.cv_type = CV_32F;
  sift.length = 128;

  struct Size
  {
    int w, h;
  };
  for (const Size sz : {Size{176, 144}, Size{320, 240}, Size{640, 360}})
  {
    const visual_map::PinholeCamera cam = visual_map::PinholeCamera::fromHorizontalFov(sz.w, sz.h, 64.0 * M_PI / 180);
    std::vector<cv::Mat> images;
    std::vector<Eigen::Isometry3d> poses;
    for (int i = 0; i < frames; ++i)
    {
      const double t = static_cast<double>(i) / frames;
      poses.push_back(bottomCameraAt(-2.0 + 4.0 * t, 0.5 * std::sin(6 * t), 0.8, 0.3 * t, 0.03, -0.02));
      images.push_back(visual_map::test::renderFrame(floor, cam, poses.back()));
    }
    visual_map::TextureMap texture;
    visual_map::FeatureMap features;
    visual_map::ElevationMap elevation;
    std::vector<double> c_extract, c_warp, c_update, c_elev, w_extract, w_warp, w_update, w_elev, c_total, w_total;
    double keypoints = 0;
    for (int i = 0; i < frames; ++i)
    {
      visual_map::FrameFeatureSet f;
      timed([&] { extractor.extract(images[i], &f); }, &c_extract, &w_extract);
      keypoints += f.keypoints.size();
      timed([&] { texture.insert(images[i], cam, poses[i]); }, &c_warp, &w_warp);
      timed([&] { features.update(visual_map::castToFloor(cam, poses[i], f), sift); }, &c_update, &w_update);
      timed([&] { elevation.insertRange(sonarAt(poses[i]), poses[i].translation().z(), 0.52, 0.0, 6.0); }, &c_elev,
            &w_elev);
      c_total.push_back(c_extract.back() + c_warp.back() + c_update.back() + c_elev.back());
      w_total.push_back(w_extract.back() + w_warp.back() + w_update.back() + w_elev.back());
    }
    const std::string r = std::to_string(sz.w) + "x" + std::to_string(sz.h);
    auto add = [&](const std::string& what, const std::vector<double>& cpu, const std::vector<double>& wall)
    {
      report.add(what + "_median_cpu_ms_" + r, percentile(cpu, 0.5), "ms");
      report.add(what + "_p99_cpu_ms_" + r, percentile(cpu, 0.99), "ms");
      report.add(what + "_median_wall_ms_" + r, percentile(wall, 0.5), "ms");
      report.add(what + "_p99_wall_ms_" + r, percentile(wall, 0.99), "ms");
    };
    add("extraction_sift", c_extract, w_extract);
    add("texture_warp", c_warp, w_warp);
    add("feature_update", c_update, w_update);
    add("elevation_insert", c_elev, w_elev);
    add("total", c_total, w_total);
    report.add("sift_keypoints_mean_" + r, keypoints / frames, "");
    // The binary alternatives, extraction only.
    for (const visual_map::DetectorType type : {visual_map::DetectorType::kOrb, visual_map::DetectorType::kAkaze})
    {
      visual_map::ExtractorParams p;
      p.type = type;
      const visual_map::FeatureExtractor other(p);
      std::vector<double> cpu, wall;
      for (int i = 0; i < frames; ++i)
      {
        visual_map::FrameFeatureSet f;
        timed([&] { other.extract(images[i], &f); }, &cpu, &wall);
      }
      std::string name = visual_map::toString(type);
      std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
      report.add("extraction_" + name + "_median_cpu_ms_" + r, percentile(cpu, 0.5), "ms");
      report.add("extraction_" + name + "_p99_cpu_ms_" + r, percentile(cpu, 0.99), "ms");
    }
  }

  // A 20 x 20 m map: texture from a lawnmower of 176x144 frames, every cell of the feature map
  // holding a SIFT descriptor, the elevation layer from a sonar echo every 0.1 m.
  {
    const visual_map::PinholeCamera cam = visual_map::PinholeCamera::fromHorizontalFov(176, 144, 64.0 * M_PI / 180);
    const cv::Mat image = visual_map::test::renderFrame(floor, cam, bottomCameraAt(0, 0, 0.8, 0));
    visual_map::TextureMap texture;
    for (double y = -10.0; y <= 10.0; y += 0.6)
      for (double x = -10.0; x <= 10.0; x += 0.8)
        texture.insert(image, cam, bottomCameraAt(x, y, 0.8, 0));
    visual_map::FeatureMap features;
    std::vector<visual_map::FloorFeature> all;
    cv::Mat d(1, 128, CV_32F, cv::Scalar(0.5f));
    for (double y = -9.95; y < 10.0; y += 0.1)
      for (double x = -9.95; x < 10.0; x += 0.1)
      {
        visual_map::FloorFeature f;
        f.p_world_m = Eigen::Vector2d(x, y);
        f.response = 1.0f;
        f.descriptor = d;
        all.push_back(f);
      }
    features.update(all, sift);
    visual_map::ElevationMap elevation;
    for (double y = -10.0; y <= 10.0; y += 0.1)
      for (double x = -10.0; x <= 10.0; x += 0.1)
        elevation.insertRange(sonarAt(bottomCameraAt(x, y, 0.8, 0)), 0.83, 0.52, 0.0, 6.0);
    report.add("memory_20x20m_texture_mb", texture.memoryBytes() / 1e6, "MB");
    report.add("memory_20x20m_features_mb", features.memoryBytes() / 1e6, "MB");
    report.add("memory_20x20m_elevation_mb", elevation.memoryBytes() / 1e6, "MB");
    report.add("memory_20x20m_total_mb",
               (texture.memoryBytes() + features.memoryBytes() + elevation.memoryBytes()) / 1e6, "MB");
    report.add("memory_20x20m_cells", static_cast<double>(features.size()), "");
    report.add("memory_20x20m_tiles", static_cast<double>(texture.tileCount()), "");
  }

  // Window query: the same 2 x 2 m window on maps of 100 m^2 and 10,000 m^2, 25 cells per m^2.
  for (const double side : {10.0, 100.0})
  {
    visual_map::FeatureMap map;
    visual_map::DescriptorLayout tiny;
    tiny.type = "TEST";
    tiny.cv_type = CV_8U;
    tiny.length = 1;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> jitter(-0.04, 0.04);
    std::vector<visual_map::FloorFeature> fs;
    const cv::Mat d(1, 1, CV_8U, cv::Scalar(1));
    for (double y = -side / 2 + 0.1; y < side / 2; y += 0.2)
      for (double x = -side / 2 + 0.1; x < side / 2; x += 0.2)
      {
        visual_map::FloorFeature f;
        f.p_world_m = Eigen::Vector2d(x + jitter(rng), y + jitter(rng));
        f.response = 1.0f;
        f.descriptor = d;
        fs.push_back(f);
      }
    map.update(fs, tiny);
    std::vector<double> t;
    std::size_t found = 0;
    std::uniform_real_distribution<double> centre(-3.0, 3.0);
    for (int i = 0; i < 2000; ++i)
    {
      const Eigen::Vector2d c(centre(rng), centre(rng));
      const double c0 = threadCpuMs();
      found += map.queryWindow(c - Eigen::Vector2d(1, 1), c + Eigen::Vector2d(1, 1)).size();
      t.push_back((threadCpuMs() - c0) * 1000.0);
    }
    const std::string m2 = side < 50 ? "100m2" : "10000m2";
    report.add("window_query_2x2m_median_cpu_us_" + m2, percentile(t, 0.5), "us");
    report.add("window_query_2x2m_p99_cpu_us_" + m2, percentile(t, 0.99), "us");
    report.add("window_query_cells_found_mean_" + m2, static_cast<double>(found) / t.size(), "");
    report.add("window_query_map_cells_" + m2, static_cast<double>(map.size()), "");
  }
  report.add(
      "window_query_ratio_10000_over_100",
      report.value("window_query_2x2m_median_cpu_us_10000m2") / report.value("window_query_2x2m_median_cpu_us_100m2"),
      "");
  return ardrone_common::finishBench(report, args);
}
