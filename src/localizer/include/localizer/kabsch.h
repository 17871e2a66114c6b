#ifndef LOCALIZER_KABSCH_H
#define LOCALIZER_KABSCH_H

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "localizer/point_pair.h"

namespace localizer
{
// A planar rigid motion p -> R(yaw) * (p - centre_from) + centre_to, as Kabsch returns it.
struct RigidTransform2d
{
  bool valid = false;
  std::string status;
  double yaw_rad = 0.0;                                     // rotation, counter-clockwise positive
  Eigen::Vector2d centre_from_m = Eigen::Vector2d::Zero();  // centroid of the frame points
  Eigen::Vector2d centre_to_m = Eigen::Vector2d::Zero();    // centroid of the map points
  double rmsd_m = 0.0;                                      // residual after the motion

  Eigen::Vector2d apply(const Eigen::Vector2d& p_m) const;
};

// Kabsch's optimal rotation (W. Kabsch 1976) between the frame and map points of the pairs at
// `indices` (all pairs when empty), minimising the RMSD. Refused (valid = false) with fewer than
// two pairs, non-finite points, or points too close together to define a direction
// (spread below min_spread_m).
RigidTransform2d kabsch2d(const PointPairs& pairs, const std::vector<std::size_t>& indices = {},
                          double min_spread_m = 1e-3);

}  // namespace localizer

#endif  // LOCALIZER_KABSCH_H
