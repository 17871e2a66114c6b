// The EKF's covariance over ten rounds of dead reckoning of the 8-shape (config/flights/eight.yaml) on
// both worlds: the simulator core flown by the waypoint follower on ground truth, the EKF core on the
// simulated sensors, in-process, over Monte-Carlo seeds (the shipped config/sim.yaml and config/ekf.yaml).
#include <algorithm>
#include <atomic>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "ardrone_tools/dead_reckoning.h"

namespace ardrone_tools
{
namespace
{
constexpr int kRounds = 10;
// Runs per world. One run's share of samples within 1 sigma in a round is nearly one draw (its error
// is a slow drift), so the 1-sigma share and the NEES are pooled over the runs of both worlds (dead
// reckoning never looks at the floor texture: the worlds differ in seeds only here).
constexpr int kRuns = 6;
// 2-D NEES averaged over a round and the runs: 2 for a consistent covariance; outside [1, 3.5] the
// filter's variance is off by more than a factor of about 1.75 (or 2 too large).
constexpr double kNeesLow = 1.0;
constexpr double kNeesHigh = 3.5;
// At most this share within 1 sigma (a consistent 2-D covariance: 63-68 %), the bound, over
// all rounds of the 12 runs. The shipped model (velocity-error states, accelerometer fused, the
// heading's error entering through the prediction) gives 63-80 % per round over 24 runs per world
// (README "Consistency over ten rounds"); a covariance inflated twice over gives about 86 % early and
// more later. Per round the 12 runs' share has a sampling spread of about +-13 points (round 1 of these
// seeds: 87 %, against 72-73 % over 24 runs per world), so a round alone is held to 92 %.
constexpr double kWithin1SigmaMax = 0.80;
constexpr double kWithin1SigmaRoundMax = 0.92;
// The 2-D NEES over all rounds of the 12 runs: 1.64 measured; 2 if consistent, 1.33 for a covariance
// 1.5 times too large.
constexpr double kPooledNeesLow = 1.35;
constexpr double kPooledNeesHigh = 2.7;

std::vector<std::vector<ErrorSample>> monteCarlo(const std::string& world, uint64_t first_seed)
{
  const DeadReckoningSetup base = loadSuiteSetup(ARDRONE_TOOLS_CONFIG_DIR, world, "eight", kRounds);
  std::vector<std::vector<ErrorSample>> runs(kRuns);
  std::vector<std::string> failures(kRuns);
  std::atomic<int> next{0};
  const auto worker = [&]()
  {
    for (int i = next++; i < kRuns; i = next++)
    {
      DeadReckoningSetup setup = base;
      setup.sim.seed = first_seed + static_cast<uint64_t>(i);
      const FlightResult r = flyDeadReckoning(setup);
      runs[i] = r.errors;
      failures[i] = r.succeeded ? "" : r.failure.empty() ? "failed" : r.failure;
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  for (int i = 0; i < kRuns; ++i)
  {
    EXPECT_EQ(failures[i], "") << world << " seed " << first_seed + i;
  }
  return runs;
}

void print(const std::string& what, const std::vector<RoundStats>& stats)
{
  std::cout << what << ", " << kRounds << " rounds of dead reckoning:\n" << formatRoundTable(stats);
}
}  // namespace

TEST(EkfConsistency, TenRoundsOfDeadReckoningOnBothWorlds)
{
  const auto gym = monteCarlo("gym", 1000);
  const auto concrete = monteCarlo("concrete", 2000);
  std::vector<std::vector<ErrorSample>> both = gym;
  both.insert(both.end(), concrete.begin(), concrete.end());
  const std::vector<RoundStats> pooled = roundStats(both, kRounds);
  print("gym, " + std::to_string(kRuns) + " runs", roundStats(gym, kRounds));
  print("concrete, " + std::to_string(kRuns) + " runs", roundStats(concrete, kRounds));
  print("both worlds, " + std::to_string(2 * kRuns) + " runs", pooled);
  for (const auto& [world, runs] : {std::make_pair("gym", &gym), std::make_pair("concrete", &concrete)})
  {
    for (const RoundStats& r : roundStats(*runs, kRounds))
    {
      ASSERT_GT(r.samples, 300u) << world << " round " << r.round + 1;
      EXPECT_GE(r.within_3sigma, 0.95) << world << " round " << r.round + 1;
    }
  }
  double in1 = 0.0, nees = 0.0, samples = 0.0;
  for (const RoundStats& r : pooled)
  {
    EXPECT_LE(r.within_1sigma, kWithin1SigmaRoundMax) << "round " << r.round + 1;
    EXPECT_GT(r.mean_nees, kNeesLow) << "round " << r.round + 1;
    EXPECT_LT(r.mean_nees, kNeesHigh) << "round " << r.round + 1;
    in1 += r.within_1sigma * static_cast<double>(r.samples);
    nees += r.mean_nees * static_cast<double>(r.samples);
    samples += static_cast<double>(r.samples);
  }
  std::cout << "all rounds, both worlds: " << 100.0 * in1 / samples << " % within 1 sigma, 2-D NEES " << nees / samples
            << "\n";
  EXPECT_LE(in1 / samples, kWithin1SigmaMax);
  EXPECT_GT(nees / samples, kPooledNeesLow);
  EXPECT_LT(nees / samples, kPooledNeesHigh);
}
}  // namespace ardrone_tools
