#include "localizer/rigid_fit.h"

#include <cmath>

namespace localizer
{
std::vector<std::size_t> rigidInliers(const PointPairs& pairs, const RigidTransform2d& T, double threshold_m)
{
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < pairs.size(); ++i)
  {
    if ((T.apply(pairs[i].frame_m) - pairs[i].map_m).norm() < threshold_m)
    {
      out.push_back(i);
    }
  }
  return out;
}

RigidTransform2d refineRigid(const PointPairs& pairs, std::vector<std::size_t>* inliers, double threshold_m,
                             int iterations)
{
  RigidTransform2d best = kabsch2d(pairs, *inliers);
  if (!best.valid)
  {
    return best;
  }
  for (int it = 0; it < iterations; ++it)
  {
    std::vector<std::size_t> next = rigidInliers(pairs, best, threshold_m);
    if (next == *inliers)
    {
      break;
    }
    const RigidTransform2d fit = kabsch2d(pairs, next);
    if (!fit.valid)
    {
      break;
    }
    *inliers = std::move(next);
    best = fit;
  }
  return best;
}

RigidRansacResult rigidRansac(const PointPairs& pairs, const RigidRansacParams& params, std::mt19937_64* rng)
{
  RigidRansacResult result;
  const std::size_t n = pairs.size();
  if (n < 2)
  {
    result.status = "need at least 2 pairs, got " + std::to_string(n);
    return result;
  }
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::size_t best_count = 0;
  RigidTransform2d best;
  for (int it = 0; it < params.iterations; ++it)
  {
    const std::size_t i = pick(*rng);
    const std::size_t j = pick(*rng);
    ++result.iterations;
    if (i == j)
    {
      continue;
    }
    const Eigen::Vector2d df = pairs[j].frame_m - pairs[i].frame_m;
    const Eigen::Vector2d dm = pairs[j].map_m - pairs[i].map_m;
    const double lf = df.norm();
    if (lf < params.min_pair_distance_m || std::abs(lf - dm.norm()) > 2.0 * params.inlier_threshold_m)
    {
      continue;
    }
    RigidTransform2d T;
    T.valid = true;
    T.yaw_rad = std::atan2(dm.y(), dm.x()) - std::atan2(df.y(), df.x());
    T.centre_from_m = pairs[i].frame_m;
    T.centre_to_m = pairs[i].map_m;
    std::size_t count = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      if ((T.apply(pairs[k].frame_m) - pairs[k].map_m).squaredNorm() <
          params.inlier_threshold_m * params.inlier_threshold_m)
      {
        ++count;
      }
    }
    if (count > best_count)
    {
      best_count = count;
      best = T;
    }
  }
  if (best_count < 2)
  {
    result.status = "no two pairs agree on a rigid motion";
    return result;
  }
  result.inliers = rigidInliers(pairs, best, params.inlier_threshold_m);
  result.transform = refineRigid(pairs, &result.inliers, params.inlier_threshold_m, 3);
  if (!result.transform.valid)
  {
    result.status = result.transform.status;
    return result;
  }
  result.valid = true;
  result.status = "ok";
  return result;
}

Eigen::Matrix3d rigidFitCovariance(const PointPairs& pairs, const std::vector<std::size_t>& inliers,
                                   const RigidTransform2d& T, const Eigen::Vector2d& p_m)
{
  const double n = static_cast<double>(inliers.size());
  double sum_sq = 0.0;
  double spread_sq = 0.0;
  for (std::size_t i : inliers)
  {
    sum_sq += (T.apply(pairs[i].frame_m) - pairs[i].map_m).squaredNorm();
    spread_sq += (pairs[i].frame_m - T.centre_from_m).squaredNorm();
  }
  const double dof = std::max(1.0, 2.0 * n - 3.0);
  const double s2 = sum_sq / dof;
  const double var_yaw = spread_sq > 0.0 ? s2 / spread_sq : 1.0;
  const double lever_sq = (p_m - T.centre_from_m).squaredNorm();
  const double var_xy = s2 / std::max(1.0, n) + lever_sq * var_yaw;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov(0, 0) = var_xy;
  cov(1, 1) = var_xy;
  cov(2, 2) = var_yaw;
  return cov;
}

}  // namespace localizer
