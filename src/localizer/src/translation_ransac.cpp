#include "localizer/translation_ransac.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace localizer
{
namespace
{
// Number of k-subsets of n elements, saturating at `cap` (enough to decide whether to enumerate).
uint64_t binomialCapped(uint64_t n, uint64_t k, uint64_t cap)
{
  if (k > n)
  {
    return 0;
  }
  uint64_t c = 1;
  for (uint64_t i = 1; i <= k; ++i)
  {
    c = c * (n - k + i) / i;
    if (c > cap)
    {
      return cap + 1;
    }
  }
  return c;
}

// Advances `idx` (strictly increasing, values < n) to the next k-subset in lexicographic order.
bool nextCombination(std::vector<std::size_t>* idx, std::size_t n)
{
  const std::size_t k = idx->size();
  for (std::size_t i = k; i-- > 0;)
  {
    if ((*idx)[i] < n - k + i)
    {
      ++(*idx)[i];
      for (std::size_t j = i + 1; j < k; ++j)
      {
        (*idx)[j] = (*idx)[j - 1] + 1;
      }
      return true;
    }
  }
  return false;
}

std::vector<std::size_t> inliersOf(const PointPairs& pairs, const Eigen::Vector2d& t, double threshold_m)
{
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < pairs.size(); ++i)
  {
    if ((pairs[i].offset() - t).norm() < threshold_m)
    {
      out.push_back(i);
    }
  }
  return out;
}
}  // namespace

void TranslationRansacParams::validate() const
{
  std::ostringstream err;
  if (iterations < 1)
  {
    err << "iterations must be >= 1 (got " << iterations << ")";
  }
  else if (sample_size < 1)
  {
    err << "sample_size must be >= 1 (got " << sample_size << ")";
  }
  else if (!(theta_d_m > 0.0) || !std::isfinite(theta_d_m))
  {
    err << "theta_d_m must be a positive distance in m (got " << theta_d_m << ")";
  }
  else if (!(inlier_threshold_m > 0.0) || !std::isfinite(inlier_threshold_m))
  {
    err << "inlier_threshold_m must be a positive distance in m (got " << inlier_threshold_m << ")";
  }
  if (!err.str().empty())
  {
    throw std::invalid_argument("TranslationRansacParams: " + err.str());
  }
}

TranslationHypothesis translationFromPairs(const PointPairs& pairs, const std::vector<std::size_t>& indices,
                                           double theta_d_m)
{
  if (indices.empty())
  {
    throw std::invalid_argument("translationFromPairs: no pairs selected");
  }
  if (!(theta_d_m > 0.0))
  {
    throw std::invalid_argument("translationFromPairs: theta_d_m must be positive");
  }
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (std::size_t i : indices)
  {
    if (i >= pairs.size())
    {
      throw std::invalid_argument("translationFromPairs: index " + std::to_string(i) + " out of range (" +
                                  std::to_string(pairs.size()) + " pairs)");
    }
    sum += pairs[i].offset();
  }
  TranslationHypothesis h;
  h.translation_m = sum / static_cast<double>(indices.size());  // eq. 13-14
  Eigen::Vector2d sq = Eigen::Vector2d::Zero();
  for (std::size_t i : indices)
  {
    sq += (pairs[i].offset() - h.translation_m).cwiseAbs2();
  }
  h.sigma_x_m = std::sqrt(sq.x());  // eq. 15 (a root sum of squares, as the paper writes it)
  h.sigma_y_m = std::sqrt(sq.y());  // eq. 16
  h.confidence = 1.0 - h.sigma_x_m / theta_d_m - h.sigma_y_m / theta_d_m;  // eq. 17
  return h;
}

TranslationRansac::TranslationRansac(const TranslationRansacParams& params) : params_(params), rng_(params.seed)
{
  params_.validate();
}

TranslationResult TranslationRansac::estimate(const PointPairs& pairs)
{
  TranslationResult result;
  const std::size_t n = pairs.size();
  const std::size_t k = static_cast<std::size_t>(params_.sample_size);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!pairs[i].frame_m.allFinite() || !pairs[i].map_m.allFinite())
    {
      result.status = "pair " + std::to_string(i) + " has a non-finite point";
      return result;
    }
  }
  if (n < k)
  {
    result.status = "need at least " + std::to_string(k) + " pairs, got " + std::to_string(n);
    return result;
  }

  auto consider = [&](const std::vector<std::size_t>& sample)
  {
    const TranslationHypothesis h = translationFromPairs(pairs, sample, params_.theta_d_m);
    ++result.iterations;
    if (result.sample.empty() || h.confidence > result.best.confidence)
    {
      result.best = h;
      result.sample = sample;
    }
  };

  const uint64_t iterations = static_cast<uint64_t>(params_.iterations);
  std::vector<std::size_t> sample(k);
  if (binomialCapped(n, k, iterations) <= iterations)
  {
    // Few enough subsets: try every one of them instead of drawing at random.
    for (std::size_t i = 0; i < k; ++i)
    {
      sample[i] = i;
    }
    do
    {
      consider(sample);
    } while (nextCombination(&sample, n));
  }
  else
  {
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    for (uint64_t it = 0; it < iterations; ++it)
    {
      for (std::size_t i = 0; i < k; ++i)
      {
        std::size_t candidate;
        do
        {
          candidate = pick(rng_);
        } while (std::find(sample.begin(), sample.begin() + i, candidate) != sample.begin() + i);
        sample[i] = candidate;
      }
      consider(sample);
    }
  }

  result.translation_m = result.best.translation_m;
  result.inliers = inliersOf(pairs, result.translation_m, params_.inlier_threshold_m);
  if (params_.refine_with_inliers && !result.inliers.empty())
  {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (std::size_t i : result.inliers)
    {
      sum += pairs[i].offset();
    }
    result.translation_m = sum / static_cast<double>(result.inliers.size());
    result.inliers = inliersOf(pairs, result.translation_m, params_.inlier_threshold_m);
  }
  result.valid = true;
  result.status = "ok";
  return result;
}

}  // namespace localizer
