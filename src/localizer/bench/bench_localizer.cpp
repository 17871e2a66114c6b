// Per-frame latency of the localizer core on rendered frames with real SIFT features, one thread
// (cv::setNumThreads(1)): extraction (SIFT, for scale: the feature extractor's job, not the
// core's), casting to the floor (eq. 5-6), window query, matching (eq. 11-12), translation RANSAC
// (eq. 13-17) and Kabsch / rigid refit, at 176x144, 320x240 and 640x360, in both modes; window
// query + matching against map size; relocalization over a 20 m x 20 m map. Prints tables and
// writes DIR/localizer.json.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "ardrone_common/bench_report.h"
#include "localizer/localizer.h"
#include "synthetic_floor.h"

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

ardrone_common::BenchReport bench_report("localizer",
                                         "localizer core per frame on rendered frames with real SIFT (500 max), "
                                         "one OpenCV thread: stage latencies (median, p99), fixes and error against "
                                         "the rendering pose, map-size scaling, relocalization over 20 m x 20 m");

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

// Frames at random poses over the mapped square, estimate off by a few cm and a degree.
void perFrameLatency(const synthetic::Floor& floor, int w, int h, int frames)
{
  const double altitude = 1.0;
  synthetic::Renderer renderer(floor, synthetic::intrinsics(w, h));
  auto caster = makeLocalizer(LocalizerParams(), w, h);
  FeatureMap map;
  const double footprint_h = 2.0 * altitude * std::tan(32.0 * EIGEN_PI / 180.0) * h / w;
  synthetic::buildMap(&map, renderer, *caster, Eigen::Vector2d(-2.0, -2.0), Eigen::Vector2d(2.0, 2.0),
                      0.8 * footprint_h, altitude, synthetic::Detector::kSift);
  const std::string res = std::to_string(w) + "x" + std::to_string(h);
  std::printf("\n== %s: map of %zu cells over 4 m x 4 m (mapped from %.1f m)\n", res.c_str(), map.size(), altitude);
  jsonFigure(res + ".map_cells", static_cast<double>(map.size()));

  for (Mode mode : {Mode::kPaper, Mode::kRefined})
  {
    LocalizerParams p;
    p.mode = mode;
    auto loc = makeLocalizer(p, w, h);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> where(-1.3, 1.3);
    std::uniform_real_distribution<double> heading(-EIGEN_PI, EIGEN_PI);
    std::normal_distribution<double> off(0.0, 0.05);
    std::normal_distribution<double> off_yaw(0.0, 0.01);
    Stats stats;
    int fixes = 0;
    double sq_err = 0.0;
    double nees = 0.0;
    int within_3_sigma = 0;
    double features = 0.0;
    double matches = 0.0;
    for (int i = 0; i < frames; ++i)
    {
      synthetic::DronePose t;
      t.p_m = Eigen::Vector3d(where(rng), where(rng), altitude + 0.1 * off(rng));
      t.yaw_rad = heading(rng);
      t.roll_rad = off_yaw(rng);
      t.pitch_rad = off_yaw(rng);
      const cv::Mat image = renderer.render(t);
      const auto t0 = Clock::now();
      const synthetic::Features f = synthetic::extract(image, synthetic::Detector::kSift, 500);
      const double extract_ms = 1e3 * std::chrono::duration<double>(Clock::now() - t0).count();
      const auto t_orb = Clock::now();
      synthetic::extract(image, synthetic::Detector::kOrb, 500);
      stats["extraction (ORB, for comparison)"].add(1e3 * std::chrono::duration<double>(Clock::now() - t_orb).count());
      synthetic::DronePose e = t;
      e.p_m.x() += off(rng);
      e.p_m.y() += off(rng);
      e.yaw_rad += off_yaw(rng);
      const auto t1 = Clock::now();
      const LocalizationOutcome r =
          loc->process(synthetic::toFrame(f, 1.0 + i), synthetic::estimateFrom(e, 0.1, 0.02), map);
      const double core_ms = 1e3 * std::chrono::duration<double>(Clock::now() - t1).count();
      stats["extraction (SIFT)"].add(extract_ms);
      stats["casting"].add(1e3 * r.times.cast_s);
      stats["window query"].add(1e3 * r.times.window_s);
      stats["matching"].add(1e3 * r.times.match_s);
      stats["ransac"].add(1e3 * r.times.ransac_s);
      stats["kabsch / refit"].add(1e3 * r.times.kabsch_s);
      stats["matching + ransac"].add(1e3 * (r.times.match_s + r.times.ransac_s));
      stats["core total"].add(core_ms);
      stats["frame total (with extraction)"].add(core_ms + extract_ms);
      features += static_cast<double>(r.cast_features);
      matches += static_cast<double>(r.matches);
      if (r.fix())
      {
        ++fixes;
        const Eigen::Vector2d err(r.corrected.x_m - t.p_m.x(), r.corrected.y_m - t.p_m.y());
        sq_err += err.squaredNorm();
        // Consistency of the published covariance: err' C^-1 err (2 degrees of freedom).
        const double q = err.dot(r.covariance.topLeftCorner<2, 2>().inverse() * err);
        nees += q;
        within_3_sigma += q < 11.83 ? 1 : 0;  // chi-square(2) 99.73 %
      }
    }
    const std::string prefix = res + "." + localizer::toString(mode);
    report(prefix, stats,
           {"extraction (SIFT)", "extraction (ORB, for comparison)", "casting", "window query", "matching", "ransac",
            "kabsch / refit", "matching + ransac", "core total", "frame total (with extraction)"});
    const double rms_mm = fixes > 0 ? 1e3 * std::sqrt(sq_err / fixes) : 0.0;
    std::printf("  features %.0f, matches %.0f per frame; fixes %d / %d, horizontal RMS error %.2f mm\n",
                features / frames, matches / frames, fixes, frames, rms_mm);
    const double mean_nees = fixes > 0 ? nees / fixes : 0.0;
    std::printf("  covariance: mean NEES %.2f (2 = consistent, below = conservative), %d / %d within 3 sigma\n",
                mean_nees, within_3_sigma, fixes);
    jsonFigure(prefix + ".mean_nees_xy", mean_nees);
    jsonFigure(prefix + ".within_3_sigma_fraction", fixes > 0 ? static_cast<double>(within_3_sigma) / fixes : 0.0);
    jsonFigure(prefix + ".fix_fraction", static_cast<double>(fixes) / frames);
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
}  // namespace

int main(int argc, char** argv)
{
  ardrone_common::BenchArgs args("localizer core latency per stage, resolution and mode; relocalization");
  args.option("frames", "100", "frames per resolution and mode");
  if (!args.parse(argc, argv))
  {
    return 2;
  }
  const int frames = std::max(1, static_cast<int>(args.getDouble("frames")));
  cv::setNumThreads(1);

  const synthetic::Floor small =
      synthetic::Floor::generate(Eigen::Vector2d(-3.0, -3.0), Eigen::Vector2d(3.0, 3.0), 0.0025, 3);
  perFrameLatency(small, 176, 144, frames);
  perFrameLatency(small, 320, 240, frames);
  perFrameLatency(small, 640, 360, frames);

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

  bench_report.note("threads", "cv::setNumThreads(1)");
  bench_report.note("frames", std::to_string(frames));
  std::printf("\n");
  return ardrone_common::finishBench(bench_report, args);
}
