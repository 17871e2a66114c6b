#ifndef LOCALIZER_FEATURE_MAP_H
#define LOCALIZER_FEATURE_MAP_H

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace localizer
{
// How descriptors are compared: L2 for float rows (SIFT, SURF; eq. 12), Hamming for byte rows
// (ORB, BRISK, AKAZE).
enum class DescriptorFormat
{
  kFloat32,
  kBinary
};

const char* toString(DescriptorFormat format);

// A set of floor features as plain data: positions on the floor in map metres and one descriptor
// row each (CV_32F for kFloat32, CV_8U for kBinary). The frame side (keypoints cast to the floor)
// and the map side (a window of the feature map) both take this shape, so any feature map can
// feed the localizer through a few lines of adapter.
struct FloorFeatures
{
  std::vector<Eigen::Vector2d> p_map_m;
  std::vector<int> cell_ids;  // map side: the FeatureMap row of each feature; frame side: keypoint index
  cv::Mat descriptors;

  std::size_t size() const
  {
    return p_map_m.size();
  }
};

// The localizer's copy of the feature map (paper section 3.3.2): one feature per grid cell of
// cell_size_m (eq. 9), each with its floor position, detector response and descriptor. Cells
// arrive incrementally (new or changed cells replace the old ones) or as a snapshot. Windows
// are square and axis-aligned in the map frame; a coarse bucket grid keeps their cost
// proportional to the window, not to the map.
class FeatureMap
{
public:
  // bucket_size_m: edge of the spatial buckets used by window(); a few times the window's size
  // is wasteful, a few cells is fine. Throws std::invalid_argument when not positive.
  explicit FeatureMap(double bucket_size_m = 1.0);

  // Adds or replaces cells (keyed by cell index). The first call fixes the descriptor format,
  // length and cell size; a later call that disagrees, rows that do not match the counts, or
  // non-finite positions are refused: returns false and says why in *why, the map unchanged.
  // stamp_s: when the cells were mapped (s, the mapper's message stamp); a cell keeps the stamp of
  // its first insertion while its position stays the same (a snapshot re-sending it does not make
  // it new). NaN (the default) = unknown, which counts as old.
  bool upsert(DescriptorFormat format, double cell_size_m, const std::vector<Eigen::Vector2i>& cells,
              const std::vector<Eigen::Vector2d>& p_map_m, const std::vector<float>& responses,
              const cv::Mat& descriptors, std::string* why, double stamp_s = std::numeric_limits<double>::quiet_NaN());

  void clear();

  std::size_t size() const
  {
    return positions_.size();
  }
  bool empty() const
  {
    return positions_.empty();
  }
  // Incremented by every accepted upsert() and clear(): lets an index over the map know it is stale.
  std::uint64_t version() const
  {
    return version_;
  }
  DescriptorFormat format() const
  {
    return format_;
  }
  int descriptorLength() const
  {
    return descriptor_length_;
  }
  double cellSize() const
  {
    return cell_size_m_;
  }

  // Features whose position lies in the square [centre - half, centre + half] on both axes and,
  // when mapped_before_s is finite, that were mapped before that time (or at an unknown time).
  FloorFeatures window(const Eigen::Vector2d& centre_m, double half_extent_m,
                       double mapped_before_s = std::numeric_limits<double>::infinity()) const;

  // Every feature (row i of descriptors() is at positions()[i]).
  const std::vector<Eigen::Vector2d>& positions() const
  {
    return positions_;
  }
  const cv::Mat& descriptors() const
  {
    return descriptors_;
  }
  // When row i was mapped (s; NaN: unknown) and where the mapper put it (before any move()).
  double stamp(std::size_t row) const
  {
    return stamps_[row];
  }
  const Eigen::Vector2d& mappedPosition(std::size_t row) const
  {
    return mapped_positions_[row];
  }

  // Moves rows (map correction after a loop closure): positions()[rows[i]] = p_map_m[i]; the bucket
  // index follows. The position as mapped is kept: a later upsert() of the same cell with the same
  // mapped position (a snapshot re-sending it) keeps the moved one; a changed cell replaces it.
  // Rows out of range or non-finite positions are skipped. Returns the rows moved.
  std::size_t move(const std::vector<int>& rows, const std::vector<Eigen::Vector2d>& p_map_m);

private:
  static std::int64_t key(int x, int y)
  {
    return (static_cast<std::int64_t>(x) << 32) ^ static_cast<std::uint32_t>(y);
  }
  Eigen::Vector2i bucketOf(const Eigen::Vector2d& p_m) const;

  double bucket_size_m_;
  bool configured_ = false;
  DescriptorFormat format_ = DescriptorFormat::kFloat32;
  int descriptor_length_ = 0;
  double cell_size_m_ = 0.0;
  std::uint64_t version_ = 0;

  void rebucket(int row, const Eigen::Vector2d& p_m);

  std::vector<Eigen::Vector2d> positions_;
  std::vector<Eigen::Vector2d> mapped_positions_;  // as upserted; positions_ differ once moved
  std::vector<Eigen::Vector2i> buckets_of_row_;
  std::vector<float> responses_;
  std::vector<double> stamps_;  // when each row was mapped (NaN: unknown)
  cv::Mat descriptors_;
  std::unordered_map<std::int64_t, int> row_of_cell_;
  std::unordered_map<std::int64_t, std::vector<int>> rows_of_bucket_;
};

}  // namespace localizer

#endif  // LOCALIZER_FEATURE_MAP_H
