#ifndef VISUAL_MAP_FEATURE_MAP_H
#define VISUAL_MAP_FEATURE_MAP_H

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "visual_map/camera_model.h"
#include "visual_map/feature_extractor.h"
#include "visual_map/floor_geometry.h"

namespace visual_map
{
// What a frame's feature does to an occupied cell.
enum class CellPolicy
{
  kKeepFirst,      // eq. 10: an occupied cell is left alone (the paper)
  kKeepStrongest,  // an occupied cell takes a stronger feature
};

const char* toString(CellPolicy policy);
// "keep_first", "keep_strongest" -> policy; throws std::invalid_argument otherwise.
CellPolicy cellPolicyFromString(const std::string& name);

// Parameters of the feature map (paper section 3.3.2). validate() throws std::invalid_argument.
struct FeatureMapParams
{
  double cell_size_m = 0.1;  // grid cell edge (eq. 9; the paper's 100 mm); > 0
  CellPolicy policy = CellPolicy::kKeepFirst;
  int index_block_cells = 8;  // edge, in cells, of a block of the spatial index; >= 1
  double floor_z_m = 0.0;     // height of the floor plane in map

  void validate() const;
};

// The layout every cell's descriptor follows: the extractor's name, CV_32F (float, L2) or CV_8U
// (binary, Hamming) and elements per descriptor.
struct DescriptorLayout
{
  std::string type;  // e.g. "SIFT"
  int cv_type = -1;  // CV_32F or CV_8U; -1 = not set yet
  int length = 0;

  bool set() const
  {
    return cv_type >= 0;
  }
  bool operator==(const DescriptorLayout& o) const
  {
    return type == o.type && cv_type == o.cv_type && length == o.length;
  }
  bool operator!=(const DescriptorLayout& o) const
  {
    return !(*this == o);
  }
};

// One feature on the floor, before binning: world position (x, y in map, m), detector response and
// descriptor (one row of the layout's type).
struct FloorFeature
{
  Eigen::Vector2d p_world_m = Eigen::Vector2d::Zero();
  float response = 0.0f;
  cv::Mat descriptor;
};

// A cell of the feature map: its grid index (eq. 9), the kept feature's world position (x, y in
// map, m), response and descriptor (one row, CV_32F or CV_8U, owned by the cell).
struct FeatureCell
{
  Eigen::Vector2i cell = Eigen::Vector2i::Zero();
  Eigen::Vector2d p_world_m = Eigen::Vector2d::Zero();
  float response = 0.0f;
  cv::Mat descriptor;
};

// The cells inside a window, as the localizer matches against them: positions (m, map) and one
// descriptor row per position, in the same order.
struct FeatureWindow
{
  std::vector<Eigen::Vector2d> positions_m;
  std::vector<float> responses;
  cv::Mat descriptors;
};

// Keypoints of a frame cast onto the floor (eq. 5-6 per keypoint centre) with their descriptors;
// keypoints whose ray misses the floor are dropped. The descriptor rows are shared with `frame`.
std::vector<FloorFeature> castToFloor(const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera,
                                      const FrameFeatureSet& frame, double floor_z_m = 0.0);

// The feature map (paper section 3.3.2): a sparse grid of cells of cell_size_m, each keeping one
// feature (eq. 9-10), plus a spatial index of square blocks of cells, so that a window query visits
// only the blocks the window overlaps: its time follows the window, not the map.
class FeatureMap
{
public:
  // Throws std::invalid_argument when params.validate() does.
  explicit FeatureMap(const FeatureMapParams& params = FeatureMapParams());

  const FeatureMapParams& params() const
  {
    return params_;
  }
  const DescriptorLayout& layout() const
  {
    return layout_;
  }

  // One frame's features (eq. 9-10): per cell the strongest of the frame's features fills an empty
  // cell; an occupied cell is left alone (kKeepFirst) or takes a stronger feature (kKeepStrongest).
  // The first update fixes the descriptor layout; later ones must match it (std::invalid_argument,
  // map unchanged). Non-finite positions or responses are ignored. Returns the indices (into
  // cell()) of the cells created or changed.
  std::vector<std::size_t> update(const std::vector<FloorFeature>& features, const DescriptorLayout& layout);

  std::size_t size() const
  {
    return cells_.size();
  }
  const FeatureCell& cell(std::size_t i) const
  {
    return cells_[i];
  }
  const std::vector<FeatureCell>& cells() const
  {
    return cells_;
  }
  // The cell with grid index c, or nullptr.
  const FeatureCell* find(const Eigen::Vector2i& c) const;

  // Indices of the cells whose feature position lies in the closed window [min_m, max_m].
  std::vector<std::size_t> queryWindow(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m) const;
  // The same cells as positions and a descriptor matrix.
  FeatureWindow window(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m) const;

  // Bytes held by cells, descriptors and the index (approximate: containers' own overhead included).
  std::size_t memoryBytes() const;
  void clear();

  // Replaces the map with these cells (as read from a file). Throws std::invalid_argument (map
  // unchanged) on a descriptor of the wrong layout, a non-finite value, a position outside its
  // cell or a duplicate cell.
  void assign(const DescriptorLayout& layout, std::vector<FeatureCell> cells);

private:
  static std::int64_t key(int x, int y)
  {
    return (static_cast<std::int64_t>(x) << 32) ^ static_cast<std::uint32_t>(y);
  }
  Eigen::Vector2i blockOf(const Eigen::Vector2i& cell) const;
  void index(std::size_t i);

  FeatureMapParams params_;
  Grid grid_;
  DescriptorLayout layout_;
  std::vector<FeatureCell> cells_;
  std::unordered_map<std::int64_t, std::size_t> by_cell_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> blocks_;
};

}  // namespace visual_map

#endif  // VISUAL_MAP_FEATURE_MAP_H
