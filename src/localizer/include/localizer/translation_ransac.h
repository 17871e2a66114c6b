#ifndef LOCALIZER_TRANSLATION_RANSAC_H
#define LOCALIZER_TRANSLATION_RANSAC_H

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "localizer/point_pair.h"

namespace localizer
{
// Parameters of the two-degree-of-freedom RANSAC of section 3.4.
struct TranslationRansacParams
{
  int iterations = 1000;             // hypotheses drawn
  int sample_size = 3;               // N of eq. 13-16 (the paper: 3)
  double theta_d_m = 0.2;            // theta_d of eq. 17 (the paper: 200 mm)
  double inlier_threshold_m = 0.05;  // a pair is an inlier when |offset - T| is below this
  // After RANSAC, re-estimate T as the mean offset of the inliers of T_best (the paper keeps the
  // sample's T; with many inliers the mean is far less noisy). sigma and confidence stay the
  // sample's, as eq. 15-17 define them.
  bool refine_with_inliers = true;
  uint64_t seed = 1;  // the random sampler's seed: the same pairs give the same answer

  void validate() const;
};

// One hypothesis: eq. 13-17 over a set of pairs.
struct TranslationHypothesis
{
  Eigen::Vector2d translation_m = Eigen::Vector2d::Zero();  // T (eq. 13-14)
  double sigma_x_m = 0.0;                                   // eq. 15
  double sigma_y_m = 0.0;                                   // eq. 16
  double confidence = 0.0;                                  // c_T (eq. 17); may be negative
};

// T, sigma and c_T of the pairs at `indices` (eq. 13-17). Throws std::invalid_argument for an
// empty index list, an index out of range, or theta_d_m <= 0.
TranslationHypothesis translationFromPairs(const PointPairs& pairs, const std::vector<std::size_t>& indices,
                                           double theta_d_m);

struct TranslationResult
{
  bool valid = false;  // false: too few pairs or non-finite input (status says which)
  std::string status;
  TranslationHypothesis best;                               // the sample with the highest c_T
  Eigen::Vector2d translation_m = Eigen::Vector2d::Zero();  // T_best, refined over the inliers if asked
  std::vector<std::size_t> sample;                          // the pairs that produced `best`
  std::vector<std::size_t> inliers;                         // pairs within inlier_threshold_m of translation_m
  int iterations = 0;                                       // hypotheses evaluated
};

// The translation-only RANSAC: random subsets of sample_size pairs, the one with the highest
// confidence c_T wins. Multiple frame features matched to one map feature are allowed (the
// paper's point: a translation cannot collapse them the way a homography can).
class TranslationRansac
{
public:
  explicit TranslationRansac(const TranslationRansacParams& params);

  TranslationResult estimate(const PointPairs& pairs);

  const TranslationRansacParams& params() const
  {
    return params_;
  }

private:
  TranslationRansacParams params_;
  std::mt19937_64 rng_;
};

}  // namespace localizer

#endif  // LOCALIZER_TRANSLATION_RANSAC_H
