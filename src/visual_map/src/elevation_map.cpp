#include "visual_map/elevation_map.h"

#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>

namespace visual_map
{
const char* toString(RangeSkip skip)
{
  switch (skip)
  {
    case RangeSkip::kNone:
      return "used";
    case RangeSkip::kInvalidPose:
      return "invalid_pose";
    case RangeSkip::kNoEcho:
      return "no_echo";
    case RangeSkip::kOutOfRange:
      return "out_of_range";
    case RangeSkip::kBadFov:
      return "bad_fov";
    case RangeSkip::kCount:
      break;
  }
  return "unknown";
}

void ElevationParams::validate() const
{
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m))
    throw std::invalid_argument("elevation resolution_m must be finite and > 0");
  if (!(prob_hit > 0.5 && prob_hit < 1.0))
    throw std::invalid_argument("elevation prob_hit must be in (0.5, 1)");
  if (!(prob_miss > 0.0 && prob_miss < 0.5))
    throw std::invalid_argument("elevation prob_miss must be in (0, 0.5)");
  if (!(clamp_min > 0.0 && clamp_min < 0.5 && clamp_max > 0.5 && clamp_max < 1.0))
    throw std::invalid_argument("elevation clamp_min must be in (0, 0.5) and clamp_max in (0.5, 1)");
  if (cone_rings < 0)
    throw std::invalid_argument("elevation cone_rings must be >= 0");
  if (cone_rings > 0 && rays_per_ring < 3)
    throw std::invalid_argument("elevation rays_per_ring must be >= 3 when cone_rings > 0");
}

ElevationMap::ElevationMap(const ElevationParams& params) : params_(params)
{
  params_.validate();
  tree_ = std::make_unique<octomap::OcTree>(params_.resolution_m);
  configure(tree_.get());
}

void ElevationMap::configure(octomap::OcTree* tree) const
{
  tree->setProbHit(params_.prob_hit);
  tree->setProbMiss(params_.prob_miss);
  tree->setClampingThresMin(params_.clamp_min);
  tree->setClampingThresMax(params_.clamp_max);
}

void ElevationMap::clear()
{
  tree_->clear();
  heights_dirty_ = true;
}

RangeSkip ElevationMap::insertRange(const Eigen::Isometry3d& T_world_sonar, double range_m, double fov_rad,
                                    double min_range_m, double max_range_m)
{
  if (!T_world_sonar.matrix().allFinite())
    return RangeSkip::kInvalidPose;
  if (!std::isfinite(range_m))
    return RangeSkip::kNoEcho;
  if (range_m < min_range_m || range_m > max_range_m || range_m <= 0.0)
    return RangeSkip::kOutOfRange;
  if (!std::isfinite(fov_rad) || fov_rad < 0.0 || fov_rad >= M_PI)
    return RangeSkip::kBadFov;

  const Eigen::Vector3d origin = T_world_sonar.translation();
  const Eigen::Matrix3d R = T_world_sonar.linear();
  octomap::Pointcloud ends;
  auto add = [&](const Eigen::Vector3d& d_sonar)
  {
    const Eigen::Vector3d e = origin + R * (d_sonar * range_m);
    ends.push_back(static_cast<float>(e.x()), static_cast<float>(e.y()), static_cast<float>(e.z()));
  };
  add(Eigen::Vector3d::UnitX());
  const double half = 0.5 * fov_rad;
  for (int ring = 1; ring <= params_.cone_rings && half > 0.0; ++ring)
  {
    const double theta = half * ring / params_.cone_rings;
    for (int k = 0; k < params_.rays_per_ring; ++k)
    {
      const double phi = 2.0 * M_PI * k / params_.rays_per_ring;
      add(Eigen::Vector3d(std::cos(theta), std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi)));
    }
  }
  tree_->insertPointCloud(ends, octomap::point3d(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                                                 static_cast<float>(origin.z())));
  heights_dirty_ = true;
  return RangeSkip::kNone;
}

std::vector<Voxel> ElevationMap::occupiedVoxels() const
{
  std::vector<Voxel> out;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it)
  {
    if (!tree_->isNodeOccupied(*it))
      continue;
    Voxel v;
    v.centre_m = Eigen::Vector3d(it.getX(), it.getY(), it.getZ());
    v.size_m = it.getSize();
    out.push_back(v);
  }
  return out;
}

void ElevationMap::rebuildHeights() const
{
  heights_.clear();
  const double r = params_.resolution_m;
  for (const Voxel& v : occupiedVoxels())
  {
    // A pruned voxel covers several columns.
    const int n = std::max(1, static_cast<int>(std::lround(v.size_m / r)));
    const double x0 = v.centre_m.x() - 0.5 * v.size_m + 0.5 * r, y0 = v.centre_m.y() - 0.5 * v.size_m + 0.5 * r;
    const float top = static_cast<float>(v.centre_m.z() + 0.5 * v.size_m - 0.5 * r);
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const int cx = static_cast<int>(std::floor((x0 + i * r) / r));
        const int cy = static_cast<int>(std::floor((y0 + j * r) / r));
        auto ins = heights_.emplace(key(cx, cy), top);
        if (!ins.second && ins.first->second < top)
          ins.first->second = top;
      }
    }
  }
  heights_dirty_ = false;
}

bool ElevationMap::surfaceHeight(const Eigen::Vector2d& p_world_m, double* z_m) const
{
  if (!p_world_m.allFinite())
    return false;
  if (heights_dirty_)
    rebuildHeights();
  const double r = params_.resolution_m;
  const double fx = std::floor(p_world_m.x() / r), fy = std::floor(p_world_m.y() / r);
  if (std::abs(fx) > 1e9 || std::abs(fy) > 1e9)
    return false;
  const auto it = heights_.find(key(static_cast<int>(fx), static_cast<int>(fy)));
  if (it == heights_.end())
    return false;
  *z_m = it->second;
  return true;
}

int ElevationMap::occupancyAt(const Eigen::Vector3d& p_world_m) const
{
  const octomap::OcTreeNode* n =
      tree_->search(static_cast<double>(p_world_m.x()), static_cast<double>(p_world_m.y()), p_world_m.z());
  if (n == nullptr)
    return -1;
  return tree_->isNodeOccupied(n) ? 1 : 0;
}

bool ElevationMap::write(std::ostream& out) const
{
  return tree_->writeBinaryConst(out);
}

void ElevationMap::read(std::istream& in)
{
  auto tree = std::make_unique<octomap::OcTree>(params_.resolution_m);
  if (!in.good() || !tree->readBinary(in))
    throw std::runtime_error("not a readable OctoMap binary tree");
  if (!(tree->getResolution() > 0.0) || !std::isfinite(tree->getResolution()))
    throw std::runtime_error("OcTree resolution is not a positive number");
  params_.resolution_m = tree->getResolution();
  configure(tree.get());
  tree_ = std::move(tree);
  heights_dirty_ = true;
}

}  // namespace visual_map
