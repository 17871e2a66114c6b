#include "visual_map/texture_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

namespace visual_map
{
namespace
{
constexpr int kMaxWarpPx = 8192;  // a footprint wider than this many canvas pixels is refused

bool finitePose(const Eigen::Isometry3d& T)
{
  return T.matrix().allFinite();
}

cv::Mat toRgb(const cv::Mat& image)
{
  if (image.channels() == 3)
    return image;
  cv::Mat rgb;
  cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB);
  return rgb;
}

PinholeCamera undistortedCamera(const PinholeCamera& camera)
{
  CameraIntrinsics in = camera.intrinsics();
  in.distortion = {{0.0, 0.0, 0.0, 0.0, 0.0}};
  return PinholeCamera(in);
}

bool sameIntrinsics(const CameraIntrinsics& a, const CameraIntrinsics& b)
{
  return a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy && a.distortion == b.distortion &&
         a.width_px == b.width_px && a.height_px == b.height_px;
}

}  // namespace

const char* toString(OverlapPolicy policy)
{
  switch (policy)
  {
    case OverlapPolicy::kOverwrite:
      return "overwrite";
    case OverlapPolicy::kFirst:
      return "first";
    case OverlapPolicy::kFeather:
      return "feather";
  }
  return "unknown";
}

OverlapPolicy overlapPolicyFromString(const std::string& name)
{
  if (name == "overwrite")
    return OverlapPolicy::kOverwrite;
  if (name == "first")
    return OverlapPolicy::kFirst;
  if (name == "feather")
    return OverlapPolicy::kFeather;
  throw std::invalid_argument("overlap policy '" + name + "' is not one of overwrite, first, feather");
}

const char* toString(FrameSkip skip)
{
  switch (skip)
  {
    case FrameSkip::kNone:
      return "used";
    case FrameSkip::kBadImage:
      return "bad_image";
    case FrameSkip::kInvalidPose:
      return "invalid_pose";
    case FrameSkip::kTilt:
      return "tilt";
    case FrameSkip::kAltitude:
      return "altitude";
    case FrameSkip::kBlank:
      return "blank";
    case FrameSkip::kBlur:
      return "blur";
    case FrameSkip::kOffFloor:
      return "off_floor";
    case FrameSkip::kCount:
      break;
  }
  return "unknown";
}

void TextureMapParams::validate() const
{
  if (!(resolution_m_per_px > 0.0) || !std::isfinite(resolution_m_per_px))
    throw std::invalid_argument("texture resolution_m_per_px must be finite and > 0");
  if (tile_size_px < 16 || tile_size_px > 4096)
    throw std::invalid_argument("texture tile_size_px must be in 16..4096, got " + std::to_string(tile_size_px));
  if (!(max_tilt_rad > 0.0) || max_tilt_rad >= M_PI / 2)
    throw std::invalid_argument("texture max_tilt_rad must be in (0, pi/2)");
  if (!(min_altitude_m >= 0.0) || !(max_altitude_m > min_altitude_m) || !std::isfinite(max_altitude_m))
    throw std::invalid_argument("texture altitude limits need 0 <= min_altitude_m < max_altitude_m (finite)");
  if (!(min_contrast >= 0.0))
    throw std::invalid_argument("texture min_contrast must be >= 0");
  if (!(min_sharpness >= 0.0))
    throw std::invalid_argument("texture min_sharpness must be >= 0");
  if (!std::isfinite(floor_z_m))
    throw std::invalid_argument("texture floor_z_m must be finite");
}

TextureMap::TextureMap(const TextureMapParams& params) : params_(params)
{
  params_.validate();
}

std::size_t TextureMap::memoryBytes() const
{
  std::size_t bytes = 0;
  for (const auto& kv : tiles_)
    bytes +=
        kv.second.rgba.total() * kv.second.rgba.elemSize() + kv.second.weight.total() * kv.second.weight.elemSize();
  return bytes;
}

void TextureMap::clear()
{
  tiles_.clear();
}

Eigen::Vector2d TextureMap::pixelToWorld(double u, double v) const
{
  const double r = params_.resolution_m_per_px;
  return Eigen::Vector2d((u + 0.5) * r, -(v + 0.5) * r);
}

Eigen::Vector2d TextureMap::worldToPixel(const Eigen::Vector2d& p_world_m) const
{
  const double r = params_.resolution_m_per_px;
  return Eigen::Vector2d(p_world_m.x() / r - 0.5, -p_world_m.y() / r - 0.5);
}

Canvas TextureMap::tileCanvas(int tx, int ty) const
{
  const int n = params_.tile_size_px;
  Canvas c;
  c.resolution_m_per_px = params_.resolution_m_per_px;
  c.width_px = n;
  c.height_px = n;
  c.origin_m = Eigen::Vector2d(static_cast<double>(tx) * n * c.resolution_m_per_px,
                               -static_cast<double>(ty + 1) * n * c.resolution_m_per_px);
  return c;
}

TextureMap::Tile& TextureMap::tileAt(int tx, int ty)
{
  Tile& t = tiles_[key(tx, ty)];
  if (t.rgba.empty())
    t.rgba = cv::Mat(params_.tile_size_px, params_.tile_size_px, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  if (params_.overlap == OverlapPolicy::kFeather && t.weight.empty())
    t.weight = cv::Mat(params_.tile_size_px, params_.tile_size_px, CV_32FC1, cv::Scalar(0));
  return t;
}

const TextureMap::Undistorter& TextureMap::undistorterFor(const PinholeCamera& camera)
{
  for (const Undistorter& u : undistorters_)
    if (sameIntrinsics(u.intrinsics, camera.intrinsics()))
      return u;
  Undistorter u;
  u.intrinsics = camera.intrinsics();
  cv::Mat K;
  cv::eigen2cv(camera.K(), K);
  const auto& d = camera.intrinsics().distortion;
  const cv::Mat D = (cv::Mat_<double>(1, 5) << d[0], d[1], d[2], d[3], d[4]);
  cv::initUndistortRectifyMap(K, D, cv::Mat(), K, cv::Size(u.intrinsics.width_px, u.intrinsics.height_px), CV_16SC2,
                              u.map1, u.map2);
  if (undistorters_.size() > 4)
    undistorters_.erase(undistorters_.begin());
  undistorters_.push_back(u);
  return undistorters_.back();
}

FrameSkip TextureMap::check(const cv::Mat& image, const Eigen::Isometry3d& T_world_camera) const
{
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    return FrameSkip::kBadImage;
  if (!finitePose(T_world_camera))
    return FrameSkip::kInvalidPose;
  const Eigen::Vector3d axis = T_world_camera.linear().col(2);
  const double tilt = std::acos(std::clamp(-axis.z() / axis.norm(), -1.0, 1.0));
  if (tilt > params_.max_tilt_rad)
    return FrameSkip::kTilt;
  const double altitude = T_world_camera.translation().z() - params_.floor_z_m;
  if (altitude < params_.min_altitude_m || altitude > params_.max_altitude_m)
    return FrameSkip::kAltitude;
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_RGB2GRAY);
  else
    grey = image;
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  if (stddev[0] < params_.min_contrast)
    return FrameSkip::kBlank;
  if (params_.min_sharpness > 0.0)
  {
    cv::Mat lap;
    cv::Laplacian(grey, lap, CV_32F);
    cv::meanStdDev(lap, mean, stddev);
    if (stddev[0] * stddev[0] < params_.min_sharpness)
      return FrameSkip::kBlur;
  }
  return FrameSkip::kNone;
}

FrameSkip TextureMap::insert(const cv::Mat& image, const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera)
{
  const FrameSkip skip = check(image, T_world_camera);
  if (skip != FrameSkip::kNone)
    return skip;
  if (image.cols != camera.intrinsics().width_px || image.rows != camera.intrinsics().height_px)
    return FrameSkip::kBadImage;

  // Undistort with the same K, so that the pinhole homography of eq. 8 is exact.
  cv::Mat rgb = toRgb(image);
  const PinholeCamera pinhole = camera.hasDistortion() ? undistortedCamera(camera) : camera;
  cv::Mat valid(image.size(), CV_8UC1, cv::Scalar(255));
  if (camera.hasDistortion())
  {
    const Undistorter& u = undistorterFor(camera);
    cv::Mat undist, valid_undist;
    cv::remap(rgb, undist, u.map1, u.map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::remap(valid, valid_undist, u.map1, u.map2, cv::INTER_NEAREST, cv::BORDER_CONSTANT);
    rgb = undist;
    valid = valid_undist;
  }
  // RGB and the valid mask as one 4-channel image: one warp per tile gives both (the same coordinates and
  // bilinear weights for every channel, so the same values as two warps).
  cv::Mat rgbv(image.size(), CV_8UC4);
  {
    const cv::Mat parts[] = {rgb, valid};
    const int from_to[] = {0, 0, 1, 1, 2, 2, 3, 3};
    cv::mixChannels(parts, 2, &rgbv, 1, from_to, 4);
  }

  const Footprint fp = frameFootprint(pinhole, T_world_camera, params_.floor_z_m);
  if (!fp.ok())
    return FrameSkip::kOffFloor;
  double umin = std::numeric_limits<double>::infinity(), vmin = umin, umax = -umin, vmax = -umin;
  for (const Eigen::Vector2d& c : fp.corners_world_m)
  {
    const Eigen::Vector2d px = worldToPixel(c);
    umin = std::min(umin, px.x());
    umax = std::max(umax, px.x());
    vmin = std::min(vmin, px.y());
    vmax = std::max(vmax, px.y());
  }
  if (umax - umin > kMaxWarpPx || vmax - vmin > kMaxWarpPx)
    return FrameSkip::kOffFloor;

  // Per-pixel weight for feathering: distance to the frame's valid border.
  cv::Mat weight;
  if (params_.overlap == OverlapPolicy::kFeather)
  {
    cv::Mat inner;
    cv::copyMakeBorder(valid, inner, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::distanceTransform(inner, weight, cv::DIST_L2, 3);
    weight = weight(cv::Rect(1, 1, valid.cols, valid.rows)).clone();
  }

  const int n = params_.tile_size_px;
  const int u0 = static_cast<int>(std::floor(umin)), u1 = static_cast<int>(std::ceil(umax));
  const int v0 = static_cast<int>(std::floor(vmin)), v1 = static_cast<int>(std::ceil(vmax));
  const int tx0 = static_cast<int>(std::floor(static_cast<double>(u0) / n));
  const int tx1 = static_cast<int>(std::floor(static_cast<double>(u1) / n));
  const int ty0 = static_cast<int>(std::floor(static_cast<double>(v0) / n));
  const int ty1 = static_cast<int>(std::floor(static_cast<double>(v1) / n));
  for (int ty = ty0; ty <= ty1; ++ty)
  {
    for (int tx = tx0; tx <= tx1; ++tx)
    {
      // The footprint's bounding box within this tile, in tile pixels.
      const int x0 = std::max(0, u0 - tx * n), x1 = std::min(n - 1, u1 - tx * n);
      const int y0 = std::max(0, v0 - ty * n), y1 = std::min(n - 1, v1 - ty * n);
      if (x1 < x0 || y1 < y0)
        continue;
      Eigen::Matrix3d H;
      if (!frameToCanvasHomography(pinhole, T_world_camera, tileCanvas(tx, ty), &H, params_.floor_z_m))
        return FrameSkip::kOffFloor;
      Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
      shift(0, 2) = -x0;
      shift(1, 2) = -y0;
      cv::Mat Hcv;
      cv::eigen2cv(Eigen::Matrix3d(shift * H), Hcv);
      const cv::Size size(x1 - x0 + 1, y1 - y0 + 1);
      cv::Mat patch, mask, wpatch;
      cv::warpPerspective(rgbv, patch, Hcv, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
      cv::extractChannel(patch, mask, 3);
      if (cv::countNonZero(mask == 255) == 0)
        continue;
      if (!weight.empty())
        cv::warpPerspective(weight, wpatch, Hcv, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
      Tile& tile = tileAt(tx, ty);
      for (int y = 0; y < size.height; ++y)
      {
        const uchar* m = mask.ptr<uchar>(y);
        const cv::Vec4b* src = patch.ptr<cv::Vec4b>(y);
        cv::Vec4b* dst = tile.rgba.ptr<cv::Vec4b>(y0 + y) + x0;
        for (int x = 0; x < size.width; ++x)
        {
          if (m[x] != 255)
            continue;
          switch (params_.overlap)
          {
            case OverlapPolicy::kOverwrite:
              dst[x] = cv::Vec4b(src[x][0], src[x][1], src[x][2], 255);
              break;
            case OverlapPolicy::kFirst:
              if (dst[x][3] == 0)
                dst[x] = cv::Vec4b(src[x][0], src[x][1], src[x][2], 255);
              break;
            case OverlapPolicy::kFeather:
            {
              float& W = tile.weight.at<float>(y0 + y, x0 + x);
              const float w = std::max(wpatch.at<float>(y, x), 1e-3f);
              const float a = dst[x][3] == 0 ? 0.0f : W / (W + w);
              for (int c = 0; c < 3; ++c)
                dst[x][c] = cv::saturate_cast<uchar>(a * dst[x][c] + (1.0f - a) * src[x][c]);
              dst[x][3] = 255;
              W += w;
              break;
            }
          }
        }
      }
    }
  }
  return FrameSkip::kNone;
}

bool TextureMap::sample(const Eigen::Vector2d& p_world_m, cv::Vec4b* rgba) const
{
  if (!p_world_m.allFinite())
    return false;
  const Eigen::Vector2d px = worldToPixel(p_world_m);
  const double u = std::round(px.x()), v = std::round(px.y());
  if (std::abs(u) > 1e9 || std::abs(v) > 1e9)
    return false;
  const int n = params_.tile_size_px;
  const std::int64_t ui = static_cast<std::int64_t>(u), vi = static_cast<std::int64_t>(v);
  const int tx = static_cast<int>(std::floor(static_cast<double>(ui) / n));
  const int ty = static_cast<int>(std::floor(static_cast<double>(vi) / n));
  const auto it = tiles_.find(key(tx, ty));
  if (it == tiles_.end())
    return false;
  const cv::Vec4b& c = it->second.rgba.at<cv::Vec4b>(static_cast<int>(vi - static_cast<std::int64_t>(ty) * n),
                                                     static_cast<int>(ui - static_cast<std::int64_t>(tx) * n));
  if (c[3] == 0)
    return false;
  *rgba = c;
  return true;
}

cv::Mat TextureMap::mosaic(Eigen::Vector2d* origin_m) const
{
  if (tiles_.empty())
  {
    *origin_m = Eigen::Vector2d::Zero();
    return cv::Mat();
  }
  int tx0 = std::numeric_limits<int>::max(), ty0 = tx0, tx1 = std::numeric_limits<int>::min(), ty1 = tx1;
  for (const auto& kv : tiles_)
  {
    const int tx = static_cast<int>(kv.first >> 32);
    const int ty = static_cast<int>(static_cast<std::int32_t>(kv.first & 0xffffffff));
    tx0 = std::min(tx0, tx);
    tx1 = std::max(tx1, tx);
    ty0 = std::min(ty0, ty);
    ty1 = std::max(ty1, ty);
  }
  const int n = params_.tile_size_px;
  cv::Mat out((ty1 - ty0 + 1) * n, (tx1 - tx0 + 1) * n, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  for (const auto& kv : tiles_)
  {
    const int tx = static_cast<int>(kv.first >> 32);
    const int ty = static_cast<int>(static_cast<std::int32_t>(kv.first & 0xffffffff));
    kv.second.rgba.copyTo(out(cv::Rect((tx - tx0) * n, (ty - ty0) * n, n, n)));
  }
  const double r = params_.resolution_m_per_px;
  *origin_m = Eigen::Vector2d(static_cast<double>(tx0) * n * r, -static_cast<double>(ty1 + 1) * n * r);
  return out;
}

void TextureMap::setMosaic(const cv::Mat& rgba, const Eigen::Vector2d& origin_m)
{
  if (rgba.empty() || rgba.type() != CV_8UC4)
    throw std::invalid_argument("texture mosaic must be a non-empty RGBA (CV_8UC4) image");
  if (!origin_m.allFinite())
    throw std::invalid_argument("texture origin is not finite");
  const double r = params_.resolution_m_per_px;
  // Global pixel of the mosaic's column 0 and row 0 (see the class comment).
  const double gu = origin_m.x() / r;
  const double gv = -origin_m.y() / r - rgba.rows;
  if (std::abs(gu - std::round(gu)) > 1e-3 || std::abs(gv - std::round(gv)) > 1e-3 || std::abs(gu) > 1e9 ||
      std::abs(gv) > 1e9)
    throw std::invalid_argument("texture origin is not on the canvas grid of resolution " + std::to_string(r));
  const std::int64_t u0 = static_cast<std::int64_t>(std::llround(gu));
  const std::int64_t v0 = static_cast<std::int64_t>(std::llround(gv));
  const int n = params_.tile_size_px;
  std::unordered_map<std::int64_t, Tile> tiles;
  tiles.swap(tiles_);
  try
  {
    for (int y = 0; y < rgba.rows; ++y)
    {
      const cv::Vec4b* row = rgba.ptr<cv::Vec4b>(y);
      const std::int64_t v = v0 + y;
      const int ty = static_cast<int>(std::floor(static_cast<double>(v) / n));
      for (int x = 0; x < rgba.cols; ++x)
      {
        if (row[x][3] == 0)
          continue;
        const std::int64_t u = u0 + x;
        const int tx = static_cast<int>(std::floor(static_cast<double>(u) / n));
        Tile& t = tileAt(tx, ty);
        t.rgba.at<cv::Vec4b>(static_cast<int>(v - static_cast<std::int64_t>(ty) * n),
                             static_cast<int>(u - static_cast<std::int64_t>(tx) * n)) =
            cv::Vec4b(row[x][0], row[x][1], row[x][2], 255);
        if (!t.weight.empty())
          t.weight.at<float>(static_cast<int>(v - static_cast<std::int64_t>(ty) * n),
                             static_cast<int>(u - static_cast<std::int64_t>(tx) * n)) = 1.0f;
      }
    }
  }
  catch (...)
  {
    tiles_.swap(tiles);
    throw;
  }
}

void TextureMap::samplePoints(int step_px, std::vector<Eigen::Vector2d>* p_world_m, std::vector<cv::Vec3b>* rgb) const
{
  step_px = std::max(1, step_px);
  const int n = params_.tile_size_px;
  for (const auto& kv : tiles_)
  {
    const int tx = static_cast<int>(kv.first >> 32);
    const int ty = static_cast<int>(static_cast<std::int32_t>(kv.first & 0xffffffff));
    // Sample on the global grid so that neighbouring tiles line up.
    const std::int64_t gu0 = static_cast<std::int64_t>(tx) * n, gv0 = static_cast<std::int64_t>(ty) * n;
    const int x_first = static_cast<int>(((-gu0) % step_px + step_px) % step_px);
    const int y_first = static_cast<int>(((-gv0) % step_px + step_px) % step_px);
    for (int y = y_first; y < n; y += step_px)
    {
      const cv::Vec4b* row = kv.second.rgba.ptr<cv::Vec4b>(y);
      for (int x = x_first; x < n; x += step_px)
      {
        if (row[x][3] == 0)
          continue;
        p_world_m->push_back(pixelToWorld(static_cast<double>(gu0 + x), static_cast<double>(gv0 + y)));
        rgb->push_back(cv::Vec3b(row[x][0], row[x][1], row[x][2]));
      }
    }
  }
}

}  // namespace visual_map
