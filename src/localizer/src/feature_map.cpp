#include "localizer/feature_map.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace localizer
{
const char* toString(DescriptorFormat format)
{
  return format == DescriptorFormat::kFloat32 ? "float32" : "binary";
}

FeatureMap::FeatureMap(double bucket_size_m) : bucket_size_m_(bucket_size_m)
{
  if (!(bucket_size_m > 0.0) || !std::isfinite(bucket_size_m))
  {
    throw std::invalid_argument("FeatureMap: bucket_size_m must be a positive distance in m");
  }
}

Eigen::Vector2i FeatureMap::bucketOf(const Eigen::Vector2d& p_m) const
{
  return Eigen::Vector2i(static_cast<int>(std::floor(p_m.x() / bucket_size_m_)),
                         static_cast<int>(std::floor(p_m.y() / bucket_size_m_)));
}

bool FeatureMap::upsert(DescriptorFormat format, double cell_size_m, const std::vector<Eigen::Vector2i>& cells,
                        const std::vector<Eigen::Vector2d>& p_map_m, const std::vector<float>& responses,
                        const cv::Mat& descriptors, std::string* why, double stamp_s)
{
  std::ostringstream err;
  const int expected_type = format == DescriptorFormat::kFloat32 ? CV_32F : CV_8U;
  const std::size_t n = cells.size();
  if (p_map_m.size() != n || responses.size() != n || static_cast<std::size_t>(descriptors.rows) != n)
  {
    err << "counts disagree: " << n << " cells, " << p_map_m.size() << " positions, " << responses.size()
        << " responses, " << descriptors.rows << " descriptor rows";
  }
  else if (n > 0 && descriptors.type() != expected_type)
  {
    err << "descriptors of type " << descriptors.type() << " do not match the format " << toString(format);
  }
  else if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m))
  {
    err << "cell size " << cell_size_m << " m is not a positive distance";
  }
  else if (configured_ && (format != format_ || (n > 0 && descriptors.cols != descriptor_length_) ||
                           std::abs(cell_size_m - cell_size_m_) > 1e-9))
  {
    err << "cells (" << toString(format) << " x " << descriptors.cols << ", " << cell_size_m
        << " m) disagree with the map (" << toString(format_) << " x " << descriptor_length_ << ", " << cell_size_m_
        << " m); clear the map first";
  }
  else
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!p_map_m[i].allFinite() || std::abs(p_map_m[i].x()) > 1e6 || std::abs(p_map_m[i].y()) > 1e6)
      {
        err << "cell " << i << " has a non-finite or absurd position";
        break;
      }
    }
    if (n > 0 && err.str().empty() && cv::checkRange(descriptors, true) == false)
    {
      err << "descriptors contain NaN or inf";
    }
  }
  if (!err.str().empty())
  {
    if (why != nullptr)
    {
      *why = err.str();
    }
    return false;
  }
  if (n == 0)
  {
    return true;
  }
  if (!configured_)
  {
    configured_ = true;
    format_ = format;
    descriptor_length_ = descriptors.cols;
    cell_size_m_ = cell_size_m;
    descriptors_.create(0, descriptor_length_, expected_type);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::int64_t k = key(cells[i].x(), cells[i].y());
    const Eigen::Vector2i bucket = bucketOf(p_map_m[i]);
    const auto found = row_of_cell_.find(k);
    if (found == row_of_cell_.end())
    {
      const int row = static_cast<int>(positions_.size());
      row_of_cell_.emplace(k, row);
      positions_.push_back(p_map_m[i]);
      mapped_positions_.push_back(p_map_m[i]);
      buckets_of_row_.push_back(bucket);
      responses_.push_back(responses[i]);
      stamps_.push_back(stamp_s);
      descriptors_.push_back(descriptors.row(static_cast<int>(i)));
      rows_of_bucket_[key(bucket.x(), bucket.y())].push_back(row);
      continue;
    }
    const int row = found->second;
    if (mapped_positions_[row] != p_map_m[i])
    {
      // A changed cell: the mapper's new feature, at its mapped position (any earlier move undone).
      stamps_[row] = stamp_s;
      mapped_positions_[row] = p_map_m[i];
      rebucket(row, p_map_m[i]);
    }
    responses_[row] = responses[i];
    descriptors.row(static_cast<int>(i)).copyTo(descriptors_.row(row));
  }
  ++version_;
  return true;
}

void FeatureMap::clear()
{
  configured_ = false;
  positions_.clear();
  mapped_positions_.clear();
  buckets_of_row_.clear();
  responses_.clear();
  stamps_.clear();
  descriptors_.release();
  row_of_cell_.clear();
  rows_of_bucket_.clear();
  ++version_;
}

void FeatureMap::rebucket(int row, const Eigen::Vector2d& p_m)
{
  const Eigen::Vector2i bucket = bucketOf(p_m);
  const Eigen::Vector2i old_bucket = buckets_of_row_[row];
  if (old_bucket != bucket)
  {
    std::vector<int>& rows = rows_of_bucket_[key(old_bucket.x(), old_bucket.y())];
    rows.erase(std::remove(rows.begin(), rows.end(), row), rows.end());
    rows_of_bucket_[key(bucket.x(), bucket.y())].push_back(row);
    buckets_of_row_[row] = bucket;
  }
  positions_[row] = p_m;
}

std::size_t FeatureMap::move(const std::vector<int>& rows, const std::vector<Eigen::Vector2d>& p_map_m)
{
  std::size_t moved = 0;
  for (std::size_t i = 0; i < rows.size() && i < p_map_m.size(); ++i)
  {
    const int row = rows[i];
    if (row < 0 || static_cast<std::size_t>(row) >= positions_.size() || !p_map_m[i].allFinite() ||
        std::abs(p_map_m[i].x()) > 1e6 || std::abs(p_map_m[i].y()) > 1e6)
    {
      continue;
    }
    rebucket(row, p_map_m[i]);
    ++moved;
  }
  if (moved > 0)
  {
    ++version_;
  }
  return moved;
}

FloorFeatures FeatureMap::window(const Eigen::Vector2d& centre_m, double half_extent_m, double mapped_before_s) const
{
  FloorFeatures out;
  if (positions_.empty() || !centre_m.allFinite() || !(half_extent_m > 0.0) || !std::isfinite(half_extent_m))
  {
    out.descriptors.create(0, descriptor_length_, format_ == DescriptorFormat::kFloat32 ? CV_32F : CV_8U);
    return out;
  }
  const Eigen::Vector2d lo = centre_m.array() - half_extent_m;
  const Eigen::Vector2d hi = centre_m.array() + half_extent_m;
  const Eigen::Vector2i b_lo = bucketOf(lo);
  const Eigen::Vector2i b_hi = bucketOf(hi);
  for (int bx = b_lo.x(); bx <= b_hi.x(); ++bx)
  {
    for (int by = b_lo.y(); by <= b_hi.y(); ++by)
    {
      const auto found = rows_of_bucket_.find(key(bx, by));
      if (found == rows_of_bucket_.end())
      {
        continue;
      }
      for (int row : found->second)
      {
        const Eigen::Vector2d& p = positions_[row];
        if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y() &&
            !(stamps_[row] >= mapped_before_s))
        {
          out.cell_ids.push_back(row);
        }
      }
    }
  }
  std::sort(out.cell_ids.begin(), out.cell_ids.end());
  out.descriptors.create(static_cast<int>(out.cell_ids.size()), descriptor_length_, descriptors_.type());
  out.p_map_m.reserve(out.cell_ids.size());
  for (std::size_t i = 0; i < out.cell_ids.size(); ++i)
  {
    out.p_map_m.push_back(positions_[out.cell_ids[i]]);
    descriptors_.row(out.cell_ids[i]).copyTo(out.descriptors.row(static_cast<int>(i)));
  }
  return out;
}

}  // namespace localizer
