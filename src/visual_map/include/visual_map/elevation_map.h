#ifndef VISUAL_MAP_ELEVATION_MAP_H
#define VISUAL_MAP_ELEVATION_MAP_H

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <unordered_map>
#include <vector>

#include <octomap/OcTree.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace visual_map
{
// Parameters of the elevation layer. validate() throws std::invalid_argument naming the bad key.
struct ElevationParams
{
  double resolution_m = 0.05;  // OcTree voxel edge; > 0
  double prob_hit = 0.7;       // occupancy probability of a voxel at the echo (octomap_server's default)
  double prob_miss = 0.4;      // of a voxel the cone passes through
  double clamp_min = 0.12;     // probability clamping (octomap_server's defaults)
  double clamp_max = 0.97;
  int cone_rings = 2;     // rings of rays around the beam axis sampling the cone; >= 0
  int rays_per_ring = 8;  // rays per ring; >= 3 when cone_rings > 0

  void validate() const;
};

// Why a sonar echo was not inserted (kNone: it was).
enum class RangeSkip
{
  kNone,
  kInvalidPose,  // non-finite pose
  kNoEcho,       // range is +inf / NaN (sensor_msgs/Range: nothing detected)
  kOutOfRange,   // outside [min_range, max_range]
  kBadFov,       // field of view non-finite, negative or >= pi
  kCount
};

const char* toString(RangeSkip skip);

// One occupied voxel: centre (m, map) and edge length (m; pruned voxels are larger).
struct Voxel
{
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double size_m = 0.0;
};

// The elevation layer: an OctoMap OcTree built from sonar echoes. An echo at range r with full
// field of view fov, from the sonar pose T_world_sonar (sensor_msgs/Range convention: the beam
// along +x), is sampled as rays on the cone (the axis plus cone_rings rings up to fov / 2); each
// ray marks the air in front of it free and its end at r occupied, the occupied end winning when
// rays share a voxel (OcTree::insertPointCloud). The surface the cone hits thus appears at its
// height, widened by at most the cone's radius r * tan(fov / 2).
class ElevationMap
{
public:
  // Throws std::invalid_argument when params.validate() does.
  explicit ElevationMap(const ElevationParams& params = ElevationParams());

  const ElevationParams& params() const
  {
    return params_;
  }

  RangeSkip insertRange(const Eigen::Isometry3d& T_world_sonar, double range_m, double fov_rad, double min_range_m,
                        double max_range_m);

  const octomap::OcTree& tree() const
  {
    return *tree_;
  }
  std::size_t leafCount() const
  {
    return tree_->getNumLeafNodes();
  }
  std::size_t memoryBytes() const
  {
    return tree_->memoryUsage();
  }
  void clear();

  // Occupied voxels (leaves whose occupancy is above the tree's threshold).
  std::vector<Voxel> occupiedVoxels() const;

  // Centre height of the highest occupied voxel in the column of p_world_m (m); false if none.
  // Served from a 2-D grid rebuilt from the tree after changes.
  bool surfaceHeight(const Eigen::Vector2d& p_world_m, double* z_m) const;

  // Occupancy at a point: 1 occupied, 0 free, -1 unknown.
  int occupancyAt(const Eigen::Vector3d& p_world_m) const;

  // OctoMap binary format (.bt, max-likelihood, opens in octovis). write() does not change the map.
  bool write(std::ostream& out) const;
  // Replaces the map with the tree in `in`, taking its resolution. Throws std::runtime_error (map
  // unchanged) when the stream is not a readable OcTree.
  void read(std::istream& in);

private:
  static std::int64_t key(int x, int y)
  {
    return (static_cast<std::int64_t>(x) << 32) ^ static_cast<std::uint32_t>(y);
  }
  void configure(octomap::OcTree* tree) const;
  void rebuildHeights() const;

  ElevationParams params_;
  std::unique_ptr<octomap::OcTree> tree_;
  mutable bool heights_dirty_ = true;
  mutable std::unordered_map<std::int64_t, float> heights_;
};

}  // namespace visual_map

#endif  // VISUAL_MAP_ELEVATION_MAP_H
