// Benchmark of the localizer's core on synthetic matches (a frame's worth: 150 pairs, 60 %
// wrong): translation RANSAC (eq. 13-17) at the paper's sample size of 3, and Kabsch on its
// inliers. Prints a table and writes DIR/localizer_ransac.json (ardrone_common's bench report).
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "ardrone_common/bench_report.h"
#include "localizer/kabsch.h"
#include "localizer/translation_ransac.h"

namespace
{
using Clock = std::chrono::steady_clock;

localizer::PointPairs framePairs(std::mt19937* rng)
{
  std::uniform_real_distribution<double> where(-0.5, 0.5);
  std::uniform_real_distribution<double> wrong(-2.0, 2.0);
  std::normal_distribution<double> noise(0.0, 0.005);
  localizer::PointPairs pairs(150);
  for (std::size_t i = 0; i < pairs.size(); ++i)
  {
    pairs[i].frame_m = Eigen::Vector2d(where(*rng), where(*rng));
    const Eigen::Vector2d offset =
        i < 60 ? Eigen::Vector2d(0.2 + noise(*rng), -0.1 + noise(*rng)) : Eigen::Vector2d(wrong(*rng), wrong(*rng));
    pairs[i].map_m = pairs[i].frame_m + offset;
  }
  return pairs;
}
}  // namespace

int main(int argc, char** argv)
{
  ardrone_common::BenchArgs args("localizer core on synthetic matches: translation RANSAC and Kabsch.");
  if (!args.parse(argc, argv))
  {
    return 2;
  }

  std::mt19937 rng(1);
  const int frames = 400;
  std::vector<localizer::PointPairs> data;
  for (int i = 0; i < frames; ++i)
  {
    data.push_back(framePairs(&rng));
  }

  localizer::TranslationRansacParams params;
  params.iterations = 1000;
  localizer::TranslationRansac ransac(params);
  double ransac_s = 0.0;
  double kabsch_s = 0.0;
  int found = 0;
  for (const localizer::PointPairs& pairs : data)
  {
    const auto t0 = Clock::now();
    const localizer::TranslationResult r = ransac.estimate(pairs);
    const auto t1 = Clock::now();
    const localizer::RigidTransform2d k = localizer::kabsch2d(pairs, r.inliers);
    const auto t2 = Clock::now();
    ransac_s += std::chrono::duration<double>(t1 - t0).count();
    kabsch_s += std::chrono::duration<double>(t2 - t1).count();
    found += (r.valid && k.valid && (r.translation_m - Eigen::Vector2d(0.2, -0.1)).norm() < 0.005) ? 1 : 0;
  }

  ardrone_common::BenchReport report(
      "localizer_ransac",
      "localizer core on 150 synthetic matches per frame (60 % wrong): translation RANSAC with 1000 hypotheses of 3 "
      "pairs (eq. 13-17), then Kabsch on the inliers; one thread");
  report.add("ransac_ms_per_frame", 1e3 * ransac_s / frames, "ms");
  report.add("ransac_hypotheses_per_s", params.iterations * frames / ransac_s, "1/s");
  report.add("kabsch_us_per_frame", 1e6 * kabsch_s / frames, "us");
  report.add("correct_fraction", static_cast<double>(found) / frames, "fraction of frames with T within 5 mm");
  return ardrone_common::finishBench(report, args);
}
