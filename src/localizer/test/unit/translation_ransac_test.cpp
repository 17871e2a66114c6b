#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "localizer/translation_ransac.h"

namespace localizer
{
namespace
{
PointPair pairWithOffset(double fx, double fy, double dx, double dy)
{
  PointPair p;
  p.frame_m = Eigen::Vector2d(fx, fy);
  p.map_m = Eigen::Vector2d(fx + dx, fy + dy);
  return p;
}

// `inliers` pairs offset by t_true plus Gaussian noise, then `outliers` pairs with offsets drawn
// uniformly in a 4 m square (wrong descriptor matches).
PointPairs syntheticPairs(int inliers, int outliers, const Eigen::Vector2d& t_true, double noise_m, uint32_t seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::uniform_real_distribution<double> where(-0.5, 0.5);
  std::uniform_real_distribution<double> wrong(-2.0, 2.0);
  PointPairs pairs;
  for (int i = 0; i < inliers; ++i)
  {
    pairs.push_back(pairWithOffset(where(rng), where(rng), t_true.x() + noise(rng), t_true.y() + noise(rng)));
  }
  for (int i = 0; i < outliers; ++i)
  {
    pairs.push_back(pairWithOffset(where(rng), where(rng), wrong(rng), wrong(rng)));
  }
  return pairs;
}

TEST(TranslationFromPairs, Equations13To17ByHand)
{
  // Offsets (1.00, 2.00), (1.01, 2.00), (0.99, 2.03): T = (1.00, 2.01);
  // sigma_x = sqrt(0 + 1e-4 + 1e-4), sigma_y = sqrt(1e-4 + 1e-4 + 4e-4);
  // c = 1 - sigma_x / 0.2 - sigma_y / 0.2.
  const PointPairs pairs = {pairWithOffset(0.3, -0.1, 1.00, 2.00), pairWithOffset(-0.2, 0.4, 1.01, 2.00),
                            pairWithOffset(0.0, 0.0, 0.99, 2.03)};
  const TranslationHypothesis h = translationFromPairs(pairs, {0, 1, 2}, 0.2);
  EXPECT_NEAR(h.translation_m.x(), 1.00, 1e-12);
  EXPECT_NEAR(h.translation_m.y(), 2.01, 1e-12);
  EXPECT_NEAR(h.sigma_x_m, std::sqrt(2e-4), 1e-12);
  EXPECT_NEAR(h.sigma_y_m, std::sqrt(6e-4), 1e-12);
  EXPECT_NEAR(h.confidence, 1.0 - std::sqrt(2e-4) / 0.2 - std::sqrt(6e-4) / 0.2, 1e-12);
}

TEST(TranslationFromPairs, PaperUnitsGiveTheSameConfidence)
{
  // The paper works in mm with theta_d = 200; metres with 0.2 are the same confidence.
  const PointPairs m = {pairWithOffset(0, 0, 0.10, 0.02), pairWithOffset(1, 0, 0.12, 0.01),
                        pairWithOffset(0, 1, 0.09, 0.04)};
  PointPairs mm;
  for (const PointPair& p : m)
  {
    PointPair q;
    q.frame_m = p.frame_m * 1000.0;
    q.map_m = p.map_m * 1000.0;
    mm.push_back(q);
  }
  EXPECT_NEAR(translationFromPairs(m, {0, 1, 2}, 0.2).confidence, translationFromPairs(mm, {0, 1, 2}, 200.0).confidence,
              1e-12);
}

TEST(TranslationFromPairs, RefusesBadSelections)
{
  const PointPairs pairs = {pairWithOffset(0, 0, 1, 1)};
  EXPECT_THROW(translationFromPairs(pairs, {}, 0.2), std::invalid_argument);
  EXPECT_THROW(translationFromPairs(pairs, {1}, 0.2), std::invalid_argument);
  EXPECT_THROW(translationFromPairs(pairs, {0}, 0.0), std::invalid_argument);
}

TEST(TranslationRansacParams, ValidateNamesTheBadValue)
{
  TranslationRansacParams p;
  EXPECT_NO_THROW(p.validate());
  p.iterations = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = TranslationRansacParams();
  p.theta_d_m = -1.0;
  try
  {
    p.validate();
    FAIL() << "negative theta_d_m accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("theta_d_m"), std::string::npos);
  }
  p = TranslationRansacParams();
  p.inlier_threshold_m = std::nan("");
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = TranslationRansacParams();
  p.sample_size = 0;
  EXPECT_THROW(TranslationRansac{p}, std::invalid_argument);
}

TEST(TranslationRansac, FindsTheTranslationAmongSixtyPercentOutliers)
{
  const Eigen::Vector2d t_true(0.30, -0.20);
  const PointPairs pairs = syntheticPairs(40, 60, t_true, 0.005, 7);
  TranslationRansac ransac(TranslationRansacParams{});
  const TranslationResult r = ransac.estimate(pairs);
  ASSERT_TRUE(r.valid) << r.status;
  // Refined over ~40 inliers with 5 mm noise: the mean is good to ~1 mm.
  EXPECT_LT((r.translation_m - t_true).norm(), 0.003);
  EXPECT_GT(r.best.confidence, 0.9);
  EXPECT_EQ(r.iterations, 1000);
  int true_inliers = 0;
  for (std::size_t i : r.inliers)
  {
    true_inliers += i < 40 ? 1 : 0;
  }
  EXPECT_GE(true_inliers, 39);
  EXPECT_LE(static_cast<int>(r.inliers.size()) - true_inliers, 2);  // an outlier may fall within 5 cm by chance
  for (std::size_t i : r.sample)
  {
    EXPECT_LT(i, 40u) << "the best sample contains an outlier";
  }
}

TEST(TranslationRansac, ManyFrameFeaturesOnOneMapFeatureDoNotWin)
{
  // 15 frame features all matched to the same map feature (the paper's failure case for a
  // homography), 12 right matches.
  const Eigen::Vector2d t_true(-0.05, 0.12);
  PointPairs pairs = syntheticPairs(12, 0, t_true, 0.003, 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> where(-0.5, 0.5);
  for (int i = 0; i < 15; ++i)
  {
    PointPair p;
    p.frame_m = Eigen::Vector2d(where(rng), where(rng));
    p.map_m = Eigen::Vector2d(1.5, 1.5);
    pairs.push_back(p);
  }
  TranslationRansac ransac(TranslationRansacParams{});
  const TranslationResult r = ransac.estimate(pairs);
  ASSERT_TRUE(r.valid);
  EXPECT_LT((r.translation_m - t_true).norm(), 0.003);
  EXPECT_EQ(r.inliers.size(), 12u);
}

TEST(TranslationRansac, EnumeratesAllSubsetsWhenThereAreFew)
{
  const PointPairs pairs = syntheticPairs(5, 0, Eigen::Vector2d(0.1, 0.1), 0.001, 11);
  TranslationRansac ransac(TranslationRansacParams{});
  const TranslationResult r = ransac.estimate(pairs);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.iterations, 10);  // C(5, 3)
  EXPECT_EQ(r.inliers.size(), 5u);
}

TEST(TranslationRansac, SameSeedSameAnswer)
{
  const PointPairs pairs = syntheticPairs(30, 70, Eigen::Vector2d(0.4, 0.0), 0.01, 21);
  TranslationRansacParams p;
  p.iterations = 200;
  TranslationRansac a(p);
  TranslationRansac b(p);
  const TranslationResult ra = a.estimate(pairs);
  const TranslationResult rb = b.estimate(pairs);
  EXPECT_EQ(ra.sample, rb.sample);
  EXPECT_EQ(ra.translation_m, rb.translation_m);
  EXPECT_EQ(ra.best.confidence, rb.best.confidence);
}

TEST(TranslationRansac, RefusesTooFewAndNonFinitePairs)
{
  TranslationRansac ransac(TranslationRansacParams{});
  const TranslationResult few = ransac.estimate(syntheticPairs(2, 0, Eigen::Vector2d::Zero(), 0.0, 1));
  EXPECT_FALSE(few.valid);
  EXPECT_NE(few.status.find("need at least 3"), std::string::npos) << few.status;

  PointPairs pairs = syntheticPairs(10, 0, Eigen::Vector2d::Zero(), 0.0, 1);
  pairs[4].map_m.x() = std::nan("");
  const TranslationResult nan = ransac.estimate(pairs);
  EXPECT_FALSE(nan.valid);
  EXPECT_NE(nan.status.find("pair 4"), std::string::npos) << nan.status;
}

TEST(TranslationRansac, WithoutRefinementKeepsTheSamplesTranslation)
{
  const PointPairs pairs = syntheticPairs(20, 10, Eigen::Vector2d(0.2, 0.3), 0.004, 9);
  TranslationRansacParams p;
  p.refine_with_inliers = false;
  TranslationRansac ransac(p);
  const TranslationResult r = ransac.estimate(pairs);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.translation_m, r.best.translation_m);
  EXPECT_LT((r.translation_m - Eigen::Vector2d(0.2, 0.3)).norm(), 0.01);
}

}  // namespace
}  // namespace localizer
