// Per-frame latency of the whole camera pipeline, one thread (cv::setNumThreads(1)), on frames the
// simulator renders over its shipped worlds (gym and concrete): extraction (the shipped SIFT
// extractor), the mapper's work (texture warp, feature-map update, sonar cone), and the localizer
// core: casting to the floor (eq. 5-6), window query, matching (eq. 11-12), translation RANSAC
// (eq. 13-17) and Kabsch / rigid refit, at 176x144, 320x240 and 640x360, in both modes; window
// query + matching against map size and relocalization over a 20 m x 20 m map (a drawn synthetic
// floor: the shipped worlds are 18 m x 8 m). Checks issue 11's goals and prints them met / not met.
// Prints tables and writes DIR/localizer.json.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <time.h>

#include <opencv2/core.hpp>

#include "ardrone_common/bench_report.h"
#include "ardrone_sim/camera.h"
#include "ardrone_sim/renderer.h"
#include "ardrone_sim/world.h"
#include "localizer/localizer.h"
#include "synthetic_floor.h"
#include "visual_map/elevation_map.h"
#include "visual_map/feature_extractor.h"
#include "visual_map/feature_map.h"
#include "visual_map/texture_map.h"

namespace
{
using localizer::FeatureMap;
using localizer::LocalizationOutcome;
using localizer::Localizer;
using localizer::LocalizerParams;
using localizer::Mode;
namespace synthetic = localizer::synthetic;
using Clock = std::chrono::steady_clock;

struct Stat
{
  std::vector<double> v;
  void add(double x)
  {
    v.push_back(x);
  }
  double quantile(double q) const
  {
    if (v.empty())
    {
      return 0.0;
    }
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    const std::size_t i = std::min(s.size() - 1, static_cast<std::size_t>(std::ceil(q * s.size())) - (q > 0 ? 1 : 0));
    return s[i];
  }
};

// name -> stat in ms
using Stats = std::map<std::string, Stat>;

ardrone_common::BenchReport bench_report(
    "localizer",
    "camera pipeline per frame on frames the simulator renders over its shipped worlds, one OpenCV thread: "
    "shipped SIFT extractor, mapper (texture, feature map, sonar), localizer core stages (median, p99 wall ms; frame "
    "totals also as thread CPU), fixes and error against the rendering pose; map-size scaling and relocalization "
    "over a 20 m x 20 m drawn floor; issue 11's goals (goal.*: 1 met, 0 not met)");

void jsonFigure(const std::string& key, double value)
{
  const bool ms = key.size() > 3 && key.compare(key.size() - 3, 3, "_ms") == 0;
  const bool mm = key.size() > 3 && key.compare(key.size() - 3, 3, "_mm") == 0;
  bench_report.add(key, value, ms ? "ms" : (mm ? "mm" : ""));
}

void report(const std::string& prefix, const Stats& stats, const std::vector<std::string>& order)
{
  std::printf("%-34s %10s %10s\n", prefix.c_str(), "median ms", "p99 ms");
  for (const std::string& k : order)
  {
    const auto it = stats.find(k);
    if (it == stats.end())
    {
      continue;
    }
    const double med = it->second.quantile(0.5);
    const double p99 = it->second.quantile(0.99);
    std::printf("  %-32s %10.3f %10.3f\n", k.c_str(), med, p99);
    jsonFigure(prefix + "." + k + ".median_ms", med);
    jsonFigure(prefix + "." + k + ".p99_ms", p99);
  }
}

std::unique_ptr<Localizer> makeLocalizer(const LocalizerParams& p, int w, int h)
{
  auto l = std::make_unique<Localizer>(p);
  std::string why;
  l->setCamera(synthetic::intrinsics(w, h), visual_map::defaultBottomCameraMount(), &why);
  return l;
}

// CPU time of this thread, ms: the cost of the work itself on one core, whatever else the machine runs.
double threadCpuMs()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// The shipped extractor's features (config/visual_map.yaml's defaults) as the localizer's frame.
synthetic::Features toFeatures(const visual_map::FrameFeatureSet& f)
{
  synthetic::Features out;
  for (const cv::KeyPoint& k : f.keypoints)
  {
    out.px.emplace_back(k.pt.x, k.pt.y);
    out.response.push_back(k.response);
  }
  out.descriptors = f.descriptors;
  out.format = f.binary() ? localizer::DescriptorFormat::kBinary : localizer::DescriptorFormat::kFloat32;
  return out;
}

// The mapper's feature map (eq. 9-10) as the localizer's copy, as the node fills it from feature_cells.
void copyMap(const visual_map::FeatureMap& from, FeatureMap* to)
{
  std::vector<Eigen::Vector2i> cells;
  std::vector<Eigen::Vector2d> positions;
  std::vector<float> responses;
  cv::Mat descriptors;
  for (const visual_map::FeatureCell& c : from.cells())
  {
    cells.push_back(c.cell);
    positions.push_back(c.p_world_m);
    responses.push_back(c.response);
    descriptors.push_back(c.descriptor);
  }
  std::string why;
  to->upsert(localizer::DescriptorFormat::kFloat32, from.params().cell_size_m, cells, positions, responses, descriptors,
             &why);
}

Eigen::Isometry3d sonarAt(const Eigen::Isometry3d& T_world_camera)
{
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
  S.linear() = Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  S.translation() = T_world_camera.translation();
  return S;
}

// The whole per-frame work at one resolution over a shipped world, on frames the simulator renders
// (its floor renderer and camera effects: white balance and sensor noise), at random poses 0.8 m over
// a 4 m x 4 m square of the 8-shape's floor: the shipped feature extractor (SIFT, config/visual_map.yaml's
// defaults), the mapper's work (texture warp, feature-map update, one sonar cone), and the localizer core
// in both modes on the same features against a map built from frames at known poses. Stage times are wall
// time on one OpenCV thread (run under taskset -c N to pin it to one core); the frame totals are also
// given as this thread's CPU time, which waiting for a core does not inflate.
void perFrameLatency(const std::shared_ptr<const ardrone_sim::World>& world, const std::string& world_name, int w,
                     int h, int frames)
{
  const double altitude = 0.8;
  const visual_map::PinholeCamera camera = visual_map::PinholeCamera::fromHorizontalFov(w, h, 64.0 * EIGEN_PI / 180.0);
  const Eigen::Isometry3d mount = visual_map::defaultBottomCameraMount();
  ardrone_sim::FloorRenderer renderer(world, ardrone_sim::RenderParams());
  ardrone_sim::CameraSimulator effects(ardrone_sim::CameraId::kBottom, camera, mount, 60.0, ardrone_sim::NoiseParams(),
                                       11);
  auto render = [&](const synthetic::DronePose& pose)
  {
    cv::Mat rgb;
    renderer.render(camera, visual_map::cameraPoseInWorld(pose.roll_rad, pose.pitch_rad, pose.yaw_rad, pose.p_m, mount),
                    &rgb);
    effects.applyEffects(Eigen::Vector2d::Zero(), 1.0 / 60.0, &rgb);
    return rgb;
  };
  const visual_map::FeatureExtractor sift{visual_map::ExtractorParams()};
  visual_map::ExtractorParams unscaled_params;
  unscaled_params.sift_contrast_reference_pixels = 0;
  const visual_map::FeatureExtractor unscaled(unscaled_params);
  visual_map::ExtractorParams orb_params;
  orb_params.type = visual_map::DetectorType::kOrb;
  const visual_map::FeatureExtractor orb(orb_params);
  visual_map::DescriptorLayout layout;
  layout.type = "SIFT";
  layout.cv_type = CV_32F;
  layout.length = 128;

  // The map: frames at known poses on a grid over the square (the mapping round).
  const Eigen::Vector2d centre(0.0, 0.0);
  visual_map::FeatureMap mapped;
  const double footprint_h = 2.0 * altitude * std::tan(32.0 * EIGEN_PI / 180.0) * h / w;
  int k = 0;
  for (double x = centre.x() - 2.0; x <= centre.x() + 2.0 + 1e-9; x += 0.7 * footprint_h)
  {
    for (double y = centre.y() - 2.0; y <= centre.y() + 2.0 + 1e-9; y += 0.7 * footprint_h, ++k)
    {
      synthetic::DronePose pose;
      pose.p_m = Eigen::Vector3d(x, y, altitude);
      pose.yaw_rad = 0.1 * ((k % 3) - 1);
      visual_map::FrameFeatureSet f;
      sift.extract(render(pose), &f);
      mapped.update(
          visual_map::castToFloor(camera, visual_map::cameraPoseInWorld(0.0, 0.0, pose.yaw_rad, pose.p_m, mount), f),
          layout);
    }
  }
  FeatureMap map;
  copyMap(mapped, &map);
  const std::string res = std::to_string(w) + "x" + std::to_string(h);
  const std::string key = world_name + "." + res;
  std::printf("\n== %s, %s: map of %zu cells over 4 m x 4 m (mapped from %.1f m), sift threshold %.4f\n",
              world_name.c_str(), res.c_str(), map.size(), altitude, sift.siftContrastThreshold(cv::Size(w, h)));
  jsonFigure(key + ".map_cells", static_cast<double>(map.size()));

  std::vector<std::unique_ptr<Localizer>> localizers;
  for (Mode mode : {Mode::kPaper, Mode::kRefined})
  {
    LocalizerParams p;
    p.mode = mode;
    localizers.push_back(makeLocalizer(p, w, h));
  }
  struct PerMode
  {
    Stats stats;
    int fixes = 0;
    double sq_err = 0.0;
    double nees = 0.0;
    int within_3_sigma = 0;
    double matches = 0.0;
    double inliers = 0.0;
  };
  PerMode per_mode[2];
  Stats shared;  // extraction and mapping: the same for both modes
  // The mapper's maps this run inserts into (a mapping round while localizing).
  visual_map::TextureMap texture;
  visual_map::FeatureMap scratch;
  visual_map::ElevationMap elevation;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> where(-1.4, 1.4);
  std::uniform_real_distribution<double> heading(-EIGEN_PI, EIGEN_PI);
  std::normal_distribution<double> off(0.0, 0.05);
  std::normal_distribution<double> off_yaw(0.0, 0.01);
  double keypoints = 0.0;
  double unscaled_keypoints = 0.0;
  for (int i = 0; i < frames; ++i)
  {
    synthetic::DronePose t;
    t.p_m = Eigen::Vector3d(centre.x() + where(rng), centre.y() + where(rng), altitude + 0.1 * off(rng));
    t.yaw_rad = heading(rng);
    t.roll_rad = off_yaw(rng);
    t.pitch_rad = off_yaw(rng);
    const cv::Mat image = render(t);
    const Eigen::Isometry3d T_world_camera =
        visual_map::cameraPoseInWorld(t.roll_rad, t.pitch_rad, t.yaw_rad, t.p_m, mount);

    double c0 = threadCpuMs();
    auto w0 = Clock::now();
    visual_map::FrameFeatureSet f;
    sift.extract(image, &f);
    const double extract_ms = 1e3 * std::chrono::duration<double>(Clock::now() - w0).count();
    const double extract_cpu_ms = threadCpuMs() - c0;
    keypoints += static_cast<double>(f.keypoints.size());

    c0 = threadCpuMs();
    w0 = Clock::now();
    texture.insert(image, camera, T_world_camera);
    const auto w1 = Clock::now();
    scratch.update(visual_map::castToFloor(camera, T_world_camera, f), layout);
    const auto w2 = Clock::now();
    elevation.insertRange(sonarAt(T_world_camera), T_world_camera.translation().z(), 0.52, 0.0, 6.0);
    const auto w3 = Clock::now();
    const double mapping_cpu_ms = threadCpuMs() - c0;
    const double mapping_ms = 1e3 * std::chrono::duration<double>(w3 - w0).count();
    shared["extraction (SIFT)"].add(extract_ms);
    shared["extraction (SIFT), thread CPU"].add(extract_cpu_ms);
    shared["mapping total, thread CPU"].add(mapping_cpu_ms);
    shared["mapping: texture warp"].add(1e3 * std::chrono::duration<double>(w1 - w0).count());
    shared["mapping: feature map update"].add(1e3 * std::chrono::duration<double>(w2 - w1).count());
    shared["mapping: elevation (one sonar cone)"].add(1e3 * std::chrono::duration<double>(w3 - w2).count());
    shared["mapping total"].add(mapping_ms);

    if (sift.siftContrastThreshold(cv::Size(w, h)) != sift.params().sift_contrast_threshold)
    {
      // What the threshold's scaling with the frame size costs: the same frame at the threshold as given.
      visual_map::FrameFeatureSet u;
      const double u0 = threadCpuMs();
      unscaled.extract(image, &u);
      shared["extraction (SIFT, threshold not scaled), thread CPU"].add(threadCpuMs() - u0);
      unscaled_keypoints += static_cast<double>(u.keypoints.size());
    }

    const auto o0 = Clock::now();
    visual_map::FrameFeatureSet orb_features;
    orb.extract(image, &orb_features);
    shared["extraction (ORB, for comparison)"].add(1e3 * std::chrono::duration<double>(Clock::now() - o0).count());

    synthetic::DronePose e = t;
    e.p_m.x() += off(rng);
    e.p_m.y() += off(rng);
    e.yaw_rad += off_yaw(rng);
    const localizer::Frame frame = synthetic::toFrame(toFeatures(f), 1.0 + i);
    for (int m = 0; m < 2; ++m)
    {
      PerMode& pm = per_mode[m];
      c0 = threadCpuMs();
      const auto t1 = Clock::now();
      const LocalizationOutcome r = localizers[m]->process(frame, synthetic::estimateFrom(e, 0.1, 0.02), map);
      const double core_ms = 1e3 * std::chrono::duration<double>(Clock::now() - t1).count();
      const double core_cpu_ms = threadCpuMs() - c0;
      pm.stats["casting"].add(1e3 * r.times.cast_s);
      pm.stats["window query"].add(1e3 * r.times.window_s);
      pm.stats["matching"].add(1e3 * r.times.match_s);
      pm.stats["ransac"].add(1e3 * r.times.ransac_s);
      pm.stats["kabsch / refit"].add(1e3 * r.times.kabsch_s);
      pm.stats["matching + ransac"].add(1e3 * (r.times.match_s + r.times.ransac_s));
      pm.stats["core total"].add(core_ms);
      pm.stats["core total, thread CPU"].add(core_cpu_ms);
      pm.stats["frame total (extraction + mapping + core)"].add(extract_ms + mapping_ms + core_ms);
      pm.stats["frame total, thread CPU"].add(extract_cpu_ms + mapping_cpu_ms + core_cpu_ms);
      pm.stats["frame total without mapping"].add(extract_ms + core_ms);
      pm.matches += static_cast<double>(r.matches);
      pm.inliers += static_cast<double>(r.inliers);
      if (r.fix())
      {
        ++pm.fixes;
        const Eigen::Vector2d err(r.corrected.x_m - t.p_m.x(), r.corrected.y_m - t.p_m.y());
        pm.sq_err += err.squaredNorm();
        // Consistency of the published covariance: err' C^-1 err (2 degrees of freedom).
        const double q = err.dot(r.covariance.topLeftCorner<2, 2>().inverse() * err);
        pm.nees += q;
        pm.within_3_sigma += q < 11.83 ? 1 : 0;  // chi-square(2) 99.73 %
      }
    }
  }
  report(key, shared,
         {"extraction (SIFT)", "extraction (SIFT), thread CPU", "extraction (SIFT, threshold not scaled), thread CPU",
          "extraction (ORB, for comparison)", "mapping: texture warp", "mapping: feature map update",
          "mapping: elevation (one sonar cone)", "mapping total", "mapping total, thread CPU"});
  std::printf("  SIFT keypoints per frame %.0f (budget %d)\n", keypoints / frames, sift.params().max_keypoints);
  jsonFigure(key + ".sift_keypoints_mean", keypoints / frames);
  if (unscaled_keypoints > 0.0)
  {
    std::printf("  threshold not scaled (%.3f): %.0f keypoints per frame\n", sift.params().sift_contrast_threshold,
                unscaled_keypoints / frames);
    jsonFigure(key + ".sift_keypoints_mean_threshold_not_scaled", unscaled_keypoints / frames);
  }
  for (int m = 0; m < 2; ++m)
  {
    const PerMode& pm = per_mode[m];
    const std::string prefix = key + "." + localizer::toString(m == 0 ? Mode::kPaper : Mode::kRefined);
    report(prefix, pm.stats,
           {"casting", "window query", "matching", "ransac", "kabsch / refit", "matching + ransac", "core total",
            "core total, thread CPU", "frame total (extraction + mapping + core)", "frame total, thread CPU",
            "frame total without mapping"});
    const double rms_mm = pm.fixes > 0 ? 1e3 * std::sqrt(pm.sq_err / pm.fixes) : 0.0;
    std::printf("  matches %.0f, inliers %.0f per frame; fixes %d / %d, horizontal RMS error %.2f mm\n",
                pm.matches / frames, pm.inliers / frames, pm.fixes, frames, rms_mm);
    const double mean_nees = pm.fixes > 0 ? pm.nees / pm.fixes : 0.0;
    std::printf("  covariance: mean NEES %.2f (2 = consistent, below = conservative), %d / %d within 3 sigma\n",
                mean_nees, pm.within_3_sigma, pm.fixes);
    jsonFigure(prefix + ".mean_nees_xy", mean_nees);
    jsonFigure(prefix + ".within_3_sigma_fraction",
               pm.fixes > 0 ? static_cast<double>(pm.within_3_sigma) / pm.fixes : 0.0);
    jsonFigure(prefix + ".fix_fraction", static_cast<double>(pm.fixes) / frames);
    jsonFigure(prefix + ".rms_error_mm", rms_mm);
  }
}

// Window query + matching for the same frame against maps of growing size, with the window
// fixed by the covariance: the cost follows the window, not the map.
void againstMapSize(const synthetic::Floor& floor, const FeatureMap& big_map)
{
  std::printf("\n== window query + matching against map size (176x144 frame at (0.3, 0.2), sigma 0.1 m)\n");
  std::printf("  %-14s %10s %12s %14s %12s\n", "map", "cells", "window cells", "window ms", "matching ms");
  synthetic::Renderer renderer(floor, synthetic::intrinsics(176, 144));
  synthetic::DronePose t;
  t.p_m = Eigen::Vector3d(0.3, 0.2, 1.0);
  const synthetic::Features f = synthetic::extract(renderer.render(t), synthetic::Detector::kSift, 500);
  for (double half : {1.0, 2.5, 5.0, 10.0})
  {
    // A sub-map of the big one: the cells within `half` of the origin.
    const localizer::FloorFeatures sub = big_map.window(Eigen::Vector2d::Zero(), half);
    FeatureMap map;
    std::vector<Eigen::Vector2i> cells;
    for (const Eigen::Vector2d& p : sub.p_map_m)
    {
      cells.emplace_back(static_cast<int>(std::floor(p.x() / 0.1 + 0.5)),
                         static_cast<int>(std::floor(p.y() / 0.1 + 0.5)));
    }
    std::string why;
    map.upsert(big_map.format(), 0.1, cells, sub.p_map_m, std::vector<float>(cells.size(), 1.0F), sub.descriptors,
               &why);
    auto loc = makeLocalizer(LocalizerParams(), 176, 144);
    Stat window;
    Stat matching;
    std::size_t in_window = 0;
    for (int i = 0; i < 50; ++i)
    {
      const LocalizationOutcome r =
          loc->process(synthetic::toFrame(f, 1.0 + i), synthetic::estimateFrom(t, 0.1, 0.02), map);
      window.add(1e3 * r.times.window_s);
      matching.add(1e3 * r.times.match_s);
      in_window = r.map_features;
    }
    const std::string name =
        std::to_string(static_cast<int>(2 * half)) + "x" + std::to_string(static_cast<int>(2 * half)) + " m";
    std::printf("  %-14s %10zu %12zu %14.3f %12.3f\n", name.c_str(), map.size(), in_window, window.quantile(0.5),
                matching.quantile(0.5));
    const std::string key = "map_size." + std::to_string(static_cast<int>(2 * half)) + "m";
    jsonFigure(key + ".cells", static_cast<double>(map.size()));
    jsonFigure(key + ".window_median_ms", window.quantile(0.5));
    jsonFigure(key + ".matching_median_ms", matching.quantile(0.5));
  }
}

void relocalization(const synthetic::Floor& floor, const FeatureMap& map, int frames)
{
  std::printf(
      "\n== relocalization over 20 m x 20 m (%zu cells), 176x144 frames anywhere, estimate 3 m and 0.5 rad off\n",
      map.size());
  synthetic::Renderer renderer(floor, synthetic::intrinsics(176, 144));
  for (Mode mode : {Mode::kPaper, Mode::kRefined})
  {
    LocalizerParams p;
    p.mode = mode;
    p.reloc_index_min_age_s = 1e9;  // the map does not change: build once
    auto loc = makeLocalizer(p, 176, 144);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> where(-9.0, 9.0);
    std::uniform_real_distribution<double> heading(-EIGEN_PI, EIGEN_PI);
    Stat search;
    double build_ms = 0.0;
    int found = 0;
    int correct = 0;
    for (int i = 0; i < frames; ++i)
    {
      synthetic::DronePose t;
      t.p_m = Eigen::Vector3d(where(rng), where(rng), 1.0);
      t.yaw_rad = heading(rng);
      synthetic::DronePose e = t;
      const double dir = heading(rng);
      e.p_m.x() += 3.0 * std::cos(dir);
      e.p_m.y() += 3.0 * std::sin(dir);
      e.yaw_rad += 0.5;
      const synthetic::Features f = synthetic::extract(renderer.render(t), synthetic::Detector::kSift, 500);
      const LocalizationOutcome r =
          loc->process(synthetic::toFrame(f, 1.0 + i), synthetic::estimateFrom(e, 2.0, 0.5), map);
      if (r.times.index_build_s > 0.0)
      {
        build_ms = 1e3 * r.times.index_build_s;
      }
      else
      {
        search.add(1e3 * r.times.relocalization_s);
      }
      if (r.fix())
      {
        ++found;
        if (std::hypot(r.corrected.x_m - t.p_m.x(), r.corrected.y_m - t.p_m.y()) < 0.05)
        {
          ++correct;
        }
      }
    }
    const std::string prefix = std::string("relocalization.") + localizer::toString(mode);
    std::printf("  %-8s index build %.1f ms; search median %.2f ms, p99 %.2f ms; found %d / %d, within 5 cm %d\n",
                localizer::toString(mode), build_ms, search.quantile(0.5), search.quantile(0.99), found, frames,
                correct);
    jsonFigure(prefix + ".index_build_ms", build_ms);
    jsonFigure(prefix + ".search_median_ms", search.quantile(0.5));
    jsonFigure(prefix + ".search_p99_ms", search.quantile(0.99));
    jsonFigure(prefix + ".found_fraction", static_cast<double>(found) / frames);
    jsonFigure(prefix + ".correct_fraction", static_cast<double>(correct) / frames);
  }
}

// Issue 11's goals on one core, from the figures already reported: 1 met, 0 not.
void goals()
{
  struct Goal
  {
    std::string name;
    std::string figure;
    double limit_ms;
  };
  std::vector<Goal> list;
  for (const char* world : {"gym", "concrete"})
  {
    for (const char* res : {"176x144", "320x240", "640x360"})
    {
      const std::string k = std::string(world) + "." + res + ".refined.";
      list.push_back({std::string("matching + ransac < 2 ms median, ") + world + " " + res,
                      k + "matching + ransac.median_ms", 2.0});
    }
    for (const char* clock : {"frame total (extraction + mapping + core)", "frame total, thread CPU"})
    {
      const bool cpu = std::string(clock).find("CPU") != std::string::npos;
      list.push_back({std::string("frame < 16.7 ms median, ") + (cpu ? "CPU, " : "wall, ") + world + " 176x144",
                      std::string(world) + ".176x144.refined." + clock + ".median_ms", 16.7});
      list.push_back({std::string("frame < 33 ms median, ") + (cpu ? "CPU, " : "wall, ") + world + " 320x240",
                      std::string(world) + ".320x240.refined." + clock + ".median_ms", 33.0});
    }
  }
  list.push_back({"relocalization over 20 m x 20 m < 50 ms median", "relocalization.refined.search_median_ms", 50.0});
  std::printf("\n== goals (issue 11, one core)\n");
  for (const Goal& g : list)
  {
    double v = 0.0;
    try
    {
      v = bench_report.value(g.figure);
    }
    catch (const std::out_of_range&)
    {
      continue;
    }
    const bool met = v < g.limit_ms;
    std::printf("  %-62s %8.2f ms  %s\n", g.name.c_str(), v, met ? "met" : "NOT MET");
    bench_report.add("goal." + g.figure, met ? 1.0 : 0.0, "1 met, 0 not met");
  }
}
}  // namespace

int main(int argc, char** argv)
{
  ardrone_common::BenchArgs args("camera pipeline latency per stage, resolution, mode and world; relocalization");
  args.option("frames", "100", "frames per resolution and world");
  args.option("worlds", LOCALIZER_WORLDS_DIR, "directory of the shipped world YAMLs (gym.yaml, concrete.yaml)");
  if (!args.parse(argc, argv))
  {
    return 2;
  }
  const int frames = std::max(1, static_cast<int>(args.getDouble("frames")));
  cv::setNumThreads(1);

  for (const char* name : {"gym", "concrete"})
  {
    std::shared_ptr<const ardrone_sim::World> world;
    try
    {
      world = std::make_shared<ardrone_sim::World>(ardrone_sim::loadWorld(args.get("worlds") + "/" + name + ".yaml"));
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "bench_localizer: world %s: %s\n", name, e.what());
      return 1;
    }
    perFrameLatency(world, name, 176, 144, frames);
    perFrameLatency(world, name, 320, 240, frames);
    perFrameLatency(world, name, 640, 360, frames);
  }

  const synthetic::Floor large =
      synthetic::Floor::generate(Eigen::Vector2d(-10.5, -10.5), Eigen::Vector2d(10.5, 10.5), 0.006, 11);
  FeatureMap large_map;
  {
    synthetic::Renderer mapper(large, synthetic::intrinsics(320, 240));
    auto caster = makeLocalizer(LocalizerParams(), 320, 240);
    synthetic::buildMap(&large_map, mapper, *caster, Eigen::Vector2d(-10.0, -10.0), Eigen::Vector2d(10.0, 10.0), 1.7,
                        2.0, synthetic::Detector::kSift);
  }
  againstMapSize(large, large_map);
  relocalization(large, large_map, std::max(10, frames / 2));
  goals();

  bench_report.note("threads", "cv::setNumThreads(1)");
  bench_report.note("frames", std::to_string(frames));
  std::printf("\n");
  return ardrone_common::finishBench(bench_report, args);
}
