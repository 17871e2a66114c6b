#include "visual_map/feature_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace visual_map
{
const char* toString(CellPolicy policy)
{
  switch (policy)
  {
    case CellPolicy::kKeepFirst:
      return "keep_first";
    case CellPolicy::kKeepStrongest:
      return "keep_strongest";
  }
  return "unknown";
}

CellPolicy cellPolicyFromString(const std::string& name)
{
  if (name == "keep_first")
    return CellPolicy::kKeepFirst;
  if (name == "keep_strongest")
    return CellPolicy::kKeepStrongest;
  throw std::invalid_argument("cell policy '" + name + "' is not one of keep_first, keep_strongest");
}

void FeatureMapParams::validate() const
{
  if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m))
    throw std::invalid_argument("feature cell_size_m must be finite and > 0");
  if (index_block_cells < 1)
    throw std::invalid_argument("feature index_block_cells must be >= 1");
  if (!std::isfinite(floor_z_m))
    throw std::invalid_argument("feature floor_z_m must be finite");
}

std::vector<FloorFeature> castToFloor(const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera,
                                      const FrameFeatureSet& frame, double floor_z_m)
{
  std::vector<FloorFeature> out;
  out.reserve(frame.keypoints.size());
  for (std::size_t i = 0; i < frame.keypoints.size(); ++i)
  {
    const cv::KeyPoint& kp = frame.keypoints[i];
    const FloorHit hit = pixelToFloor(camera, T_world_camera, Eigen::Vector2d(kp.pt.x, kp.pt.y), floor_z_m);
    if (!hit.ok() || static_cast<int>(i) >= frame.descriptors.rows)
      continue;
    FloorFeature f;
    f.p_world_m = hit.p_world_m;
    f.response = kp.response;
    f.descriptor = frame.descriptors.row(static_cast<int>(i));
    out.push_back(f);
  }
  return out;
}

FeatureMap::FeatureMap(const FeatureMapParams& params) : params_(params)
{
  params_.validate();
  grid_.cell_size_m = params_.cell_size_m;
}

Eigen::Vector2i FeatureMap::blockOf(const Eigen::Vector2i& cell) const
{
  const int b = params_.index_block_cells;
  auto div = [b](int v) { return v >= 0 ? v / b : -((-v + b - 1) / b); };
  return Eigen::Vector2i(div(cell.x()), div(cell.y()));
}

void FeatureMap::index(std::size_t i)
{
  const Eigen::Vector2i& c = cells_[i].cell;
  by_cell_[key(c.x(), c.y())] = i;
  const Eigen::Vector2i b = blockOf(c);
  blocks_[key(b.x(), b.y())].push_back(i);
}

const FeatureCell* FeatureMap::find(const Eigen::Vector2i& c) const
{
  const auto it = by_cell_.find(key(c.x(), c.y()));
  return it == by_cell_.end() ? nullptr : &cells_[it->second];
}

std::vector<std::size_t> FeatureMap::update(const std::vector<FloorFeature>& features, const DescriptorLayout& layout)
{
  if (layout.cv_type != CV_32F && layout.cv_type != CV_8U)
    throw std::invalid_argument("feature descriptors must be CV_32F or CV_8U");
  if (layout.length <= 0)
    throw std::invalid_argument("feature descriptor length must be > 0");
  if (layout_.set() && layout != layout_)
    throw std::invalid_argument("frame descriptors (" + layout.type + ", " + std::to_string(layout.length) +
                                ") differ from the map's (" + layout_.type + ", " + std::to_string(layout_.length) +
                                ")");
  for (const FloorFeature& f : features)
    if (f.descriptor.rows != 1 || f.descriptor.cols != layout.length || f.descriptor.type() != layout.cv_type)
      throw std::invalid_argument("a feature descriptor is not one row of the stated layout");

  // Eq. 9, then the strongest of this frame per cell.
  std::unordered_map<std::int64_t, std::size_t> best;
  std::vector<Eigen::Vector2i> cell_of(features.size());
  for (std::size_t i = 0; i < features.size(); ++i)
  {
    const FloorFeature& f = features[i];
    if (!std::isfinite(f.response) || !grid_.tryWorldToCell(f.p_world_m, &cell_of[i]))
      continue;
    const std::int64_t k = key(cell_of[i].x(), cell_of[i].y());
    const auto it = best.find(k);
    if (it == best.end())
      best.emplace(k, i);
    else if (f.response > features[it->second].response)
      it->second = i;
  }
  layout_ = layout;

  // Eq. 10.
  std::vector<std::size_t> changed;
  for (const auto& kv : best)
  {
    const FloorFeature& f = features[kv.second];
    const auto existing = by_cell_.find(kv.first);
    if (existing == by_cell_.end())
    {
      FeatureCell c;
      c.cell = cell_of[kv.second];
      c.p_world_m = f.p_world_m;
      c.response = f.response;
      c.descriptor = f.descriptor.clone();
      cells_.push_back(std::move(c));
      index(cells_.size() - 1);
      changed.push_back(cells_.size() - 1);
    }
    else if (params_.policy == CellPolicy::kKeepStrongest && f.response > cells_[existing->second].response)
    {
      FeatureCell& c = cells_[existing->second];
      c.p_world_m = f.p_world_m;
      c.response = f.response;
      c.descriptor = f.descriptor.clone();
      changed.push_back(existing->second);
    }
  }
  std::sort(changed.begin(), changed.end());
  return changed;
}

std::vector<std::size_t> FeatureMap::queryWindow(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m) const
{
  std::vector<std::size_t> out;
  if (!min_m.allFinite() || !max_m.allFinite() || (max_m.array() < min_m.array()).any() || cells_.empty())
    return out;
  Eigen::Vector2i c0, c1;
  if (!grid_.tryWorldToCell(min_m, &c0) || !grid_.tryWorldToCell(max_m, &c1))
    return out;
  const Eigen::Vector2i b0 = blockOf(c0), b1 = blockOf(c1);
  for (int by = b0.y(); by <= b1.y(); ++by)
  {
    for (int bx = b0.x(); bx <= b1.x(); ++bx)
    {
      const auto it = blocks_.find(key(bx, by));
      if (it == blocks_.end())
        continue;
      for (std::size_t i : it->second)
      {
        const Eigen::Vector2d& p = cells_[i].p_world_m;
        if (p.x() >= min_m.x() && p.x() <= max_m.x() && p.y() >= min_m.y() && p.y() <= max_m.y())
          out.push_back(i);
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

FeatureWindow FeatureMap::window(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m) const
{
  FeatureWindow w;
  const std::vector<std::size_t> idx = queryWindow(min_m, max_m);
  w.positions_m.reserve(idx.size());
  w.responses.reserve(idx.size());
  w.descriptors =
      cv::Mat(static_cast<int>(idx.size()), std::max(layout_.length, 0), layout_.set() ? layout_.cv_type : CV_32F);
  for (std::size_t r = 0; r < idx.size(); ++r)
  {
    const FeatureCell& c = cells_[idx[r]];
    w.positions_m.push_back(c.p_world_m);
    w.responses.push_back(c.response);
    c.descriptor.copyTo(w.descriptors.row(static_cast<int>(r)));
  }
  return w;
}

std::size_t FeatureMap::memoryBytes() const
{
  std::size_t bytes = cells_.capacity() * sizeof(FeatureCell);
  for (const FeatureCell& c : cells_)
    bytes += c.descriptor.total() * c.descriptor.elemSize();
  bytes += by_cell_.size() * (sizeof(std::int64_t) + sizeof(std::size_t) + 2 * sizeof(void*)) +
           by_cell_.bucket_count() * sizeof(void*);
  for (const auto& kv : blocks_)
    bytes += sizeof(kv) + 2 * sizeof(void*) + kv.second.capacity() * sizeof(std::size_t);
  return bytes;
}

void FeatureMap::clear()
{
  cells_.clear();
  by_cell_.clear();
  blocks_.clear();
  layout_ = DescriptorLayout();
}

void FeatureMap::assign(const DescriptorLayout& layout, std::vector<FeatureCell> cells)
{
  if (layout.cv_type != CV_32F && layout.cv_type != CV_8U)
    throw std::invalid_argument("feature descriptors must be CV_32F or CV_8U");
  if (layout.length <= 0)
    throw std::invalid_argument("feature descriptor length must be > 0");
  FeatureMap next(params_);
  next.layout_ = layout;
  for (std::size_t i = 0; i < cells.size(); ++i)
  {
    const FeatureCell& c = cells[i];
    const std::string where = "cell " + std::to_string(i);
    if (c.descriptor.rows != 1 || c.descriptor.cols != layout.length || c.descriptor.type() != layout.cv_type)
      throw std::invalid_argument(where + ": descriptor is not one row of the stated layout");
    if (!c.p_world_m.allFinite() || !std::isfinite(c.response))
      throw std::invalid_argument(where + ": non-finite position or response");
    Eigen::Vector2i expect;
    if (!grid_.tryWorldToCell(c.p_world_m, &expect) || expect != c.cell)
      throw std::invalid_argument(where + ": position is not inside its cell");
    if (next.find(c.cell) != nullptr)
      throw std::invalid_argument(where + ": duplicate cell");
    next.cells_.push_back(c);
    next.index(next.cells_.size() - 1);
  }
  *this = std::move(next);
}

}  // namespace visual_map
