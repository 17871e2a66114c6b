#ifndef LOCALIZER_POINT_PAIR_H
#define LOCALIZER_POINT_PAIR_H

#include <vector>

#include <Eigen/Core>

namespace localizer
{
// One descriptor match (eq. 11), both ends already on the floor in map coordinates (m): the
// frame feature cast through the EKF's pose (eq. 5-6) and the feature-map cell it matched.
struct PointPair
{
  Eigen::Vector2d frame_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d map_m = Eigen::Vector2d::Zero();

  // map - frame: the translation this pair alone votes for.
  Eigen::Vector2d offset() const
  {
    return map_m - frame_m;
  }
};

using PointPairs = std::vector<PointPair>;

}  // namespace localizer

#endif  // LOCALIZER_POINT_PAIR_H
