#ifndef LOCALIZER_RIGID_FIT_H
#define LOCALIZER_RIGID_FIT_H

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "localizer/kabsch.h"
#include "localizer/point_pair.h"

namespace localizer
{
// Pairs whose residual |T(frame) - map| is below threshold_m under the rigid motion T.
std::vector<std::size_t> rigidInliers(const PointPairs& pairs, const RigidTransform2d& T, double threshold_m);

// Least-squares rigid refit: Kabsch on `inliers`, then re-select the inliers under the fitted
// motion with threshold_m, `iterations` times (stops early when the set no longer changes).
// Returns the last valid fit (valid = false if Kabsch refuses the first set); *inliers is updated.
RigidTransform2d refineRigid(const PointPairs& pairs, std::vector<std::size_t>* inliers, double threshold_m,
                             int iterations);

struct RigidRansacParams
{
  int iterations = 1000;
  double inlier_threshold_m = 0.04;
  double min_pair_distance_m = 0.05;  // the two sampled frame points must be at least this far apart
  std::uint64_t seed = 1;
};

struct RigidRansacResult
{
  bool valid = false;
  std::string status;
  RigidTransform2d transform;
  std::vector<std::size_t> inliers;
  int iterations = 0;
};

// Three-degree-of-freedom RANSAC (x, y, yaw) from two-pair samples, for relocalization where the
// estimated yaw may be arbitrarily wrong (the translation-only model of eq. 13-14 needs the yaw
// close). A sample is skipped when its two pairs disagree on their distance by more than twice
// the threshold. The winner is refit by least squares on its inliers (refineRigid).
RigidRansacResult rigidRansac(const PointPairs& pairs, const RigidRansacParams& params, std::mt19937_64* rng);

// Covariance (x, y, yaw) of the pose p_m moved by a rigid fit, from the inlier residuals: per-axis
// residual variance s^2 = sum |r|^2 / (2n - 3); translation s^2 / n at the inlier centroid, yaw
// s^2 / sum |f - centroid|^2, and the yaw's lever arm |p - centroid| added to the position.
Eigen::Matrix3d rigidFitCovariance(const PointPairs& pairs, const std::vector<std::size_t>& inliers,
                                   const RigidTransform2d& T, const Eigen::Vector2d& p_m);

}  // namespace localizer

#endif  // LOCALIZER_RIGID_FIT_H
