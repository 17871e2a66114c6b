#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "localizer/kabsch.h"

namespace localizer
{
namespace
{
Eigen::Vector2d rotate(double yaw, const Eigen::Vector2d& p)
{
  return Eigen::Vector2d(std::cos(yaw) * p.x() - std::sin(yaw) * p.y(), std::sin(yaw) * p.x() + std::cos(yaw) * p.y());
}

// Floor features seen from a drone at (p, yaw): body offsets b_i land at p + R(yaw) b_i.
PointPairs seenFrom(const Eigen::Vector2d& p_est, double yaw_est, const Eigen::Vector2d& p_true, double yaw_true, int n,
                    double noise_m, uint32_t seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> body(-0.4, 0.4);
  std::normal_distribution<double> noise(0.0, noise_m);
  PointPairs pairs;
  for (int i = 0; i < n; ++i)
  {
    const Eigen::Vector2d b(body(rng), body(rng));
    PointPair pair;
    pair.frame_m = p_est + rotate(yaw_est, b);
    pair.map_m = p_true + rotate(yaw_true, b) + Eigen::Vector2d(noise(rng), noise(rng));
    pairs.push_back(pair);
  }
  return pairs;
}

TEST(Kabsch, RecoversAnExactRotationAndTranslation)
{
  const PointPairs pairs = seenFrom(Eigen::Vector2d(1, 2), 0.0, Eigen::Vector2d(1.3, 1.8), 0.1, 12, 0.0, 1);
  const RigidTransform2d t = kabsch2d(pairs);
  ASSERT_TRUE(t.valid) << t.status;
  EXPECT_NEAR(t.yaw_rad, 0.1, 1e-12);
  EXPECT_LT(t.rmsd_m, 1e-12);
  for (const PointPair& p : pairs)
  {
    EXPECT_LT((t.apply(p.frame_m) - p.map_m).norm(), 1e-12);
  }
}

TEST(Kabsch, CorrectsTheDronePoseNotJustTheFeatures)
{
  // The EKF thinks the drone is at (2.00, -1.00) heading 0.50 rad; it really is at (2.10, -0.95)
  // heading 0.53 rad. The frame features were cast with the estimate; Kabsch on the matches gives
  // the yaw error, and applying the motion to the estimated position gives the true position.
  const Eigen::Vector2d p_est(2.0, -1.0);
  const Eigen::Vector2d p_true(2.10, -0.95);
  const PointPairs pairs = seenFrom(p_est, 0.50, p_true, 0.53, 20, 0.0, 2);
  const RigidTransform2d t = kabsch2d(pairs);
  ASSERT_TRUE(t.valid);
  EXPECT_NEAR(t.yaw_rad, 0.03, 1e-12);
  EXPECT_LT((t.apply(p_est) - p_true).norm(), 1e-12);
}

TEST(Kabsch, WrapsAcrossPi)
{
  const PointPairs pairs = seenFrom(Eigen::Vector2d(0, 0), 3.0, Eigen::Vector2d(0, 0), -3.0, 8, 0.0, 3);
  const RigidTransform2d t = kabsch2d(pairs);
  ASSERT_TRUE(t.valid);
  // -3 - 3 = -6 rad, i.e. 2*pi - 6 = 0.2832 rad.
  EXPECT_NEAR(t.yaw_rad, 2.0 * M_PI - 6.0, 1e-12);
}

TEST(Kabsch, NoisyMatchesGiveTheYawToAFractionOfAMilliradian)
{
  const PointPairs pairs = seenFrom(Eigen::Vector2d(0, 0), 0.0, Eigen::Vector2d(0.02, 0.01), -0.02, 60, 0.002, 4);
  const RigidTransform2d t = kabsch2d(pairs);
  ASSERT_TRUE(t.valid);
  // 2 mm noise over points spread ~0.33 m (rms): sigma_yaw ~ 0.002 / (0.33 * sqrt(60)) ~ 0.8 mrad.
  EXPECT_NEAR(t.yaw_rad, -0.02, 0.003);
  EXPECT_NEAR(t.rmsd_m, 0.002 * std::sqrt(2.0), 0.001);
}

TEST(Kabsch, UsesOnlyTheSelectedPairs)
{
  PointPairs pairs = seenFrom(Eigen::Vector2d(0, 0), 0.0, Eigen::Vector2d(0, 0), 0.2, 6, 0.0, 5);
  PointPair wrong;
  wrong.frame_m = Eigen::Vector2d(0.1, 0.1);
  wrong.map_m = Eigen::Vector2d(5.0, -5.0);
  pairs.push_back(wrong);
  const RigidTransform2d t = kabsch2d(pairs, {0, 1, 2, 3, 4, 5});
  ASSERT_TRUE(t.valid);
  EXPECT_NEAR(t.yaw_rad, 0.2, 1e-12);
  EXPECT_GT(std::abs(kabsch2d(pairs).yaw_rad - 0.2), 1e-3);
}

TEST(Kabsch, RefusesDegenerateInput)
{
  const PointPairs pairs = seenFrom(Eigen::Vector2d(0, 0), 0.0, Eigen::Vector2d(0, 0), 0.0, 4, 0.0, 6);
  EXPECT_FALSE(kabsch2d(pairs, {2}).valid);
  EXPECT_FALSE(kabsch2d(pairs, {0, 9}).valid);
  PointPairs same(3);
  for (PointPair& p : same)
  {
    p.frame_m = Eigen::Vector2d(1.0, 1.0);
    p.map_m = Eigen::Vector2d(2.0, 2.0);
  }
  const RigidTransform2d coincident = kabsch2d(same);
  EXPECT_FALSE(coincident.valid);
  EXPECT_NE(coincident.status.find("span"), std::string::npos) << coincident.status;
  PointPairs nan = pairs;
  nan[1].frame_m.y() = std::nan("");
  EXPECT_FALSE(kabsch2d(nan).valid);
}

}  // namespace
}  // namespace localizer
