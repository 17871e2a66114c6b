#include "ardrone_sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "validation.h"

namespace ardrone_sim
{
namespace
{
constexpr int kMaxPyramidLevels = 8;
constexpr double kNearPlaneM = 0.01;

bool sameIntrinsics(const visual_map::CameraIntrinsics& a, const visual_map::CameraIntrinsics& b)
{
  return a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy && a.distortion == b.distortion &&
         a.width_px == b.width_px && a.height_px == b.height_px;
}

// Clips a convex polygon to the half-plane a . p + b >= 0 (Sutherland-Hodgman, one edge).
template <typename Vec, typename Fn>
std::vector<Vec> clipPolygon(const std::vector<Vec>& poly, Fn side)
{
  std::vector<Vec> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec& a = poly[i];
    const Vec& b = poly[(i + 1) % n];
    const double sa = side(a);
    const double sb = side(b);
    if (sa >= 0.0)
    {
      out.push_back(a);
    }
    if ((sa >= 0.0) != (sb >= 0.0))
    {
      const double t = sa / (sa - sb);
      out.push_back(a + t * (b - a));
    }
  }
  return out;
}

cv::Scalar toScalar(const std::array<int, 3>& rgb, double shade = 1.0)
{
  return cv::Scalar(rgb[0] * shade, rgb[1] * shade, rgb[2] * shade);
}

void fillPolygon(cv::Mat* image, const std::vector<Eigen::Vector2d>& poly_px, const cv::Scalar& colour)
{
  if (poly_px.size() < 3)
  {
    return;
  }
  constexpr int kShift = 4;
  constexpr double kLimit = 1e6;
  std::vector<cv::Point> pts;
  pts.reserve(poly_px.size());
  for (const Eigen::Vector2d& p : poly_px)
  {
    const double x = std::clamp(p.x(), -kLimit, kLimit);
    const double y = std::clamp(p.y(), -kLimit, kLimit);
    pts.emplace_back(static_cast<int>(std::lround(x * (1 << kShift))),
                     static_cast<int>(std::lround(y * (1 << kShift))));
  }
  cv::fillConvexPoly(*image, pts, colour, cv::LINE_AA, kShift);
}
}  // namespace

void RenderParams::validate() const
{
  for (int i = 0; i < 3; ++i)
  {
    detail::requireRange("RenderParams", "sky_rgb[" + std::to_string(i) + "]", sky_rgb[i], 0, 255,
                         "must be in [0, 255]");
    detail::requireRange("RenderParams", "box_rgb[" + std::to_string(i) + "]", box_rgb[i], 0, 255,
                         "must be in [0, 255]");
  }
}

FloorRenderer::FloorRenderer(std::shared_ptr<const World> world, const RenderParams& params)
    : world_(std::move(world)), params_(params)
{
  params_.validate();
  if (!world_ || world_->floor.image_rgb.empty())
  {
    throw std::invalid_argument("FloorRenderer: the world has no floor image");
  }
  pyramid_.push_back(world_->floor.image_rgb);
  while (params_.mipmaps && static_cast<int>(pyramid_.size()) < kMaxPyramidLevels &&
         std::min(pyramid_.back().rows, pyramid_.back().cols) > 64)
  {
    cv::Mat next;
    cv::pyrDown(pyramid_.back(), next);
    pyramid_.push_back(next);
  }
  // The canvas convention of visual_map (eq. 7) as a matrix: three points fix the affine map.
  const visual_map::Canvas& canvas = world_->floor.canvas;
  const Eigen::Vector2d p0 = canvas.worldToPixel(Eigen::Vector2d(0.0, 0.0));
  const Eigen::Vector2d ex = canvas.worldToPixel(Eigen::Vector2d(1.0, 0.0)) - p0;
  const Eigen::Vector2d ey = canvas.worldToPixel(Eigen::Vector2d(0.0, 1.0)) - p0;
  world_to_texture_ << ex.x(), ey.x(), p0.x(), ex.y(), ey.y(), p0.y(), 0.0, 0.0, 1.0;
  outside_rgb_ = cv::mean(world_->floor.image_rgb);
}

Eigen::Vector2d FloorRenderer::texturePixel(const Eigen::Vector2d& p_world_m) const
{
  return (world_to_texture_ * p_world_m.homogeneous()).hnormalized();
}

FloorRenderer::RayCache& FloorRenderer::raysFor(const visual_map::PinholeCamera& camera)
{
  for (RayCache& c : ray_caches_)
  {
    if (sameIntrinsics(c.intrinsics, camera.intrinsics()))
    {
      return c;
    }
  }
  RayCache c;
  c.intrinsics = camera.intrinsics();
  const int w = c.intrinsics.width_px;
  const int h = c.intrinsics.height_px;
  c.rays.create(h, w, CV_32FC3);
  for (int v = 0; v < h; ++v)
  {
    cv::Vec3f* row = c.rays.ptr<cv::Vec3f>(v);
    for (int u = 0; u < w; ++u)
    {
      const Eigen::Vector3d d = camera.pixelToRay(Eigen::Vector2d(u, v));
      row[u] = cv::Vec3f(static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z()));
    }
  }
  c.map_x.create(h, w, CV_32F);
  c.map_y.create(h, w, CV_32F);
  c.sky_mask.create(h, w, CV_8U);
  ray_caches_.push_back(std::move(c));
  return ray_caches_.back();
}

int FloorRenderer::mipLevel(const visual_map::PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera) const
{
  if (pyramid_.size() < 2)
  {
    return 0;
  }
  const visual_map::CameraIntrinsics& in = camera.intrinsics();
  const double c_z = T_world_camera.translation().z();
  // Footprint of one pixel where the principal ray (or, looking ahead, the bottom row) meets the
  // floor, in texels; the obliquity stretches it by 1 / |cos(incidence)|.
  for (const Eigen::Vector2d& px : {Eigen::Vector2d(in.cx, in.cy), Eigen::Vector2d(in.cx, in.height_px - 1.0)})
  {
    const Eigen::Vector3d r = T_world_camera.linear() * camera.pixelToRay(px);
    if (r.z() < -0.05)
    {
      const double dist = c_z / -r.z();
      const double texels = dist / in.fx / world_->floor.canvas.resolution_m_per_px / std::sqrt(-r.z());
      if (texels <= 1.0)
      {
        return 0;
      }
      return std::min(static_cast<int>(pyramid_.size()) - 1, static_cast<int>(std::floor(std::log2(texels))));
    }
  }
  return 0;
}

void FloorRenderer::render(const visual_map::PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera,
                           cv::Mat* image_rgb)
{
  const visual_map::CameraIntrinsics& in = camera.intrinsics();
  const int w = in.width_px;
  const int h = in.height_px;
  image_rgb->create(h, w, CV_8UC3);
  const Eigen::Vector3d c = T_world_camera.translation();
  const Eigen::Matrix3d R = T_world_camera.linear();
  if (!c.allFinite() || !R.allFinite() || c.z() <= 1e-4)
  {
    image_rgb->setTo(cv::Scalar(0, 0, 0));  // at or below the floor, or an invalid pose: dark
    return;
  }
  const int level = mipLevel(camera, T_world_camera);
  const double scale = 1.0 / static_cast<double>(1 << level);
  Eigen::Matrix3d level_scale = Eigen::Matrix3d::Identity();
  level_scale(0, 0) = scale;
  level_scale(1, 1) = scale;
  // Camera ray d -> homogeneous floor point: p = c + lambda R d with p_z = 0 gives
  // (c_x r_z - c_z r_x, c_y r_z - c_z r_y, r_z) for r = R d (eq. 5); valid where r_z < 0.
  Eigen::Matrix3d A;
  A << -c.z(), 0.0, c.x(), 0.0, -c.z(), c.y(), 0.0, 0.0, 1.0;
  const Eigen::Matrix3d G = level_scale * world_to_texture_ * A * R;
  const cv::Mat& texture = pyramid_[level];

  if (!camera.hasDistortion())
  {
    const Eigen::Matrix3d H = G * camera.K().inverse();
    cv::Matx33d H_cv;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        H_cv(i, j) = H(i, j);
      }
    }
    cv::warpPerspective(texture, *image_rgb, H_cv, image_rgb->size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                        cv::BORDER_CONSTANT, outside_rgb_);
    // Above the horizon (r_z >= 0): a half-plane of the image, filled with the sky colour.
    const Eigen::RowVector3d n = (R * camera.K().inverse()).row(2);
    std::vector<Eigen::Vector2d> rect = {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(w - 0.5, -0.5),
                                         Eigen::Vector2d(w - 0.5, h - 0.5), Eigen::Vector2d(-0.5, h - 0.5)};
    const std::vector<Eigen::Vector2d> sky =
        clipPolygon(rect, [&n](const Eigen::Vector2d& p) { return n.dot(p.homogeneous()); });
    fillPolygon(image_rgb, sky, toScalar(params_.sky_rgb));
  }
  else
  {
    RayCache& cache = raysFor(camera);
    const cv::Matx33d Gf(G(0, 0), G(0, 1), G(0, 2), G(1, 0), G(1, 1), G(1, 2), G(2, 0), G(2, 1), G(2, 2));
    bool any_sky = false;
    for (int v = 0; v < h; ++v)
    {
      const cv::Vec3f* ray = cache.rays.ptr<cv::Vec3f>(v);
      float* mx = cache.map_x.ptr<float>(v);
      float* my = cache.map_y.ptr<float>(v);
      uint8_t* sky = cache.sky_mask.ptr<uint8_t>(v);
      for (int u = 0; u < w; ++u)
      {
        const double dx = ray[u][0];
        const double dy = ray[u][1];
        const double dz = ray[u][2];
        const double tz = Gf(2, 0) * dx + Gf(2, 1) * dy + Gf(2, 2) * dz;
        if (tz >= 0.0)
        {
          mx[u] = -1e6f;
          my[u] = -1e6f;
          sky[u] = 255;
          any_sky = true;
          continue;
        }
        sky[u] = 0;
        mx[u] = static_cast<float>((Gf(0, 0) * dx + Gf(0, 1) * dy + Gf(0, 2) * dz) / tz);
        my[u] = static_cast<float>((Gf(1, 0) * dx + Gf(1, 1) * dy + Gf(1, 2) * dz) / tz);
      }
    }
    cv::remap(texture, *image_rgb, cache.map_x, cache.map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, outside_rgb_);
    if (any_sky)
    {
      image_rgb->setTo(toScalar(params_.sky_rgb), cache.sky_mask);
    }
  }
  if (!world_->obstacles.empty())
  {
    drawBoxes(camera, T_world_camera, image_rgb);
  }
}

void FloorRenderer::drawBoxes(const visual_map::PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera,
                              cv::Mat* image) const
{
  const Eigen::Vector3d c = T_world_camera.translation();
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  const Eigen::Matrix3d K = camera.K();
  // Painter's order: the farthest box first.
  std::vector<std::size_t> order(world_->obstacles.size());
  std::iota(order.begin(), order.end(), 0);
  auto dist = [&](std::size_t i)
  {
    const Obstacle& o = world_->obstacles[i];
    return (Eigen::Vector3d(o.x_m, o.y_m, 0.5 * o.height_m) - c).squaredNorm();
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dist(a) > dist(b); });

  for (std::size_t i : order)
  {
    const Obstacle& o = world_->obstacles[i];
    const double x0 = o.x_m - 0.5 * o.size_x_m;
    const double x1 = o.x_m + 0.5 * o.size_x_m;
    const double y0 = o.y_m - 0.5 * o.size_y_m;
    const double y1 = o.y_m + 0.5 * o.size_y_m;
    const double z1 = o.height_m;
    struct Face
    {
      std::vector<Eigen::Vector3d> corners;
      Eigen::Vector3d normal;
      double shade;
    };
    const std::vector<Face> faces = {
        {{{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}}, Eigen::Vector3d::UnitZ(), 1.0},
        {{{x1, y0, 0.0}, {x1, y1, 0.0}, {x1, y1, z1}, {x1, y0, z1}}, Eigen::Vector3d::UnitX(), 0.8},
        {{{x0, y0, 0.0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, 0.0}}, -Eigen::Vector3d::UnitX(), 0.8},
        {{{x0, y1, 0.0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, 0.0}}, Eigen::Vector3d::UnitY(), 0.65},
        {{{x0, y0, 0.0}, {x1, y0, 0.0}, {x1, y0, z1}, {x0, y0, z1}}, -Eigen::Vector3d::UnitY(), 0.65},
    };
    for (const Face& f : faces)
    {
      if ((c - f.corners[0]).dot(f.normal) <= 0.0)
      {
        continue;  // back face
      }
      std::vector<Eigen::Vector3d> in_cam;
      for (const Eigen::Vector3d& p : f.corners)
      {
        in_cam.push_back(T_camera_world * p);
      }
      const std::vector<Eigen::Vector3d> clipped =
          clipPolygon(in_cam, [](const Eigen::Vector3d& p) { return p.z() - kNearPlaneM; });
      std::vector<Eigen::Vector2d> px;
      for (const Eigen::Vector3d& p : clipped)
      {
        Eigen::Vector2d q;
        const Eigen::Vector2d xy = p.head<2>() / p.z();
        if (camera.hasDistortion() && xy.norm() < 1.0 && camera.projectPoint(p, &q))
        {
          px.push_back(q);
        }
        else
        {
          px.push_back((K * p).hnormalized());
        }
      }
      fillPolygon(image, px, toScalar(params_.box_rgb, f.shade));
    }
  }
}

}  // namespace ardrone_sim
