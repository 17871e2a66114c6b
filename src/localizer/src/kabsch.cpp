#include "localizer/kabsch.h"

#include <cmath>

namespace localizer
{
Eigen::Vector2d RigidTransform2d::apply(const Eigen::Vector2d& p_m) const
{
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  const Eigen::Vector2d d = p_m - centre_from_m;
  return Eigen::Vector2d(c * d.x() - s * d.y(), s * d.x() + c * d.y()) + centre_to_m;
}

RigidTransform2d kabsch2d(const PointPairs& pairs, const std::vector<std::size_t>& indices, double min_spread_m)
{
  RigidTransform2d out;
  std::vector<std::size_t> use = indices;
  if (use.empty())
  {
    for (std::size_t i = 0; i < pairs.size(); ++i)
    {
      use.push_back(i);
    }
  }
  if (use.size() < 2)
  {
    out.status = "need at least 2 pairs, got " + std::to_string(use.size());
    return out;
  }
  for (std::size_t i : use)
  {
    if (i >= pairs.size())
    {
      out.status = "index " + std::to_string(i) + " out of range (" + std::to_string(pairs.size()) + " pairs)";
      return out;
    }
    if (!pairs[i].frame_m.allFinite() || !pairs[i].map_m.allFinite())
    {
      out.status = "pair " + std::to_string(i) + " has a non-finite point";
      return out;
    }
  }

  const double count = static_cast<double>(use.size());
  for (std::size_t i : use)
  {
    out.centre_from_m += pairs[i].frame_m / count;
    out.centre_to_m += pairs[i].map_m / count;
  }
  // Cross-covariance H = sum (f - cf)(t - ct)^T; the rotation maximising sum t . R f is
  // atan2(H01 - H10, H00 + H11), the 2-D closed form of Kabsch's SVD solution.
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  double spread_sq = 0.0;
  for (std::size_t i : use)
  {
    const Eigen::Vector2d f = pairs[i].frame_m - out.centre_from_m;
    const Eigen::Vector2d t = pairs[i].map_m - out.centre_to_m;
    H += f * t.transpose();
    spread_sq += f.squaredNorm() / count;
  }
  if (std::sqrt(spread_sq) < min_spread_m)
  {
    out.status = "frame points span less than " + std::to_string(min_spread_m) + " m: no direction to rotate";
    return out;
  }
  out.yaw_rad = std::atan2(H(0, 1) - H(1, 0), H(0, 0) + H(1, 1));

  double residual_sq = 0.0;
  for (std::size_t i : use)
  {
    residual_sq += (out.apply(pairs[i].frame_m) - pairs[i].map_m).squaredNorm() / count;
  }
  out.rmsd_m = std::sqrt(residual_sq);
  out.valid = true;
  out.status = "ok";
  return out;
}

}  // namespace localizer
