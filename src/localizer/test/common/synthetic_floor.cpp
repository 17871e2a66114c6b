#include "synthetic_floor.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "visual_map/floor_geometry.h"

namespace localizer
{
namespace synthetic
{
Floor Floor::generate(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, double resolution_m,
                      std::uint64_t seed)
{
  Floor f;
  f.min_m = min_m;
  f.max_m = max_m;
  f.resolution_m = resolution_m;
  const int w = static_cast<int>(std::lround((max_m.x() - min_m.x()) / resolution_m));
  const int h = static_cast<int>(std::lround((max_m.y() - min_m.y()) / resolution_m));
  cv::RNG rng(seed);

  // Smooth large-scale shading (stains, light) and fine grain.
  cv::Mat coarse(std::max(2, h / 60), std::max(2, w / 60), CV_32F);
  rng.fill(coarse, cv::RNG::NORMAL, 0.0, 18.0);
  cv::Mat shade;
  cv::resize(coarse, shade, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
  cv::Mat grain(h, w, CV_32F);
  rng.fill(grain, cv::RNG::NORMAL, 0.0, 6.0);
  cv::Mat img32 = shade + grain + 128.0;
  cv::Mat img;
  img32.convertTo(img, CV_8U);

  const double area_m2 = (max_m.x() - min_m.x()) * (max_m.y() - min_m.y());
  const int px_per_m = static_cast<int>(std::lround(1.0 / resolution_m));
  auto randomPoint = [&]() { return cv::Point(rng.uniform(0, w), rng.uniform(0, h)); };
  auto randomGrey = [&]() { return cv::Scalar(rng.uniform(0, 2) == 0 ? rng.uniform(10, 90) : rng.uniform(170, 250)); };

  // Tape lines (long, thin), like court markings.
  const int lines = static_cast<int>(area_m2 * 0.5);
  for (int i = 0; i < lines; ++i)
  {
    const cv::Point a = randomPoint();
    const double angle = rng.uniform(0.0, CV_PI);
    const double len = rng.uniform(0.5, 3.0) * px_per_m;
    const cv::Point b(a.x + static_cast<int>(len * std::cos(angle)), a.y + static_cast<int>(len * std::sin(angle)));
    cv::line(img, a, b, randomGrey(), std::max(1, static_cast<int>(0.01 * px_per_m)), cv::LINE_AA);
  }
  // Blobs, boxes and polygons: 3-15 cm.
  const int shapes = static_cast<int>(area_m2 * 25.0);
  for (int i = 0; i < shapes; ++i)
  {
    const cv::Point c = randomPoint();
    const int size = static_cast<int>(rng.uniform(0.015, 0.075) * px_per_m);
    switch (rng.uniform(0, 4))
    {
      case 0:
        cv::circle(img, c, std::max(2, size), randomGrey(), cv::FILLED, cv::LINE_AA);
        break;
      case 1:
      {
        const cv::RotatedRect r(c, cv::Size2f(2.0F * size, static_cast<float>(size) * rng.uniform(0.5F, 2.0F)),
                                rng.uniform(0.0F, 180.0F));
        cv::Point2f v[4];
        r.points(v);
        std::vector<cv::Point> poly(v, v + 4);
        cv::fillConvexPoly(img, poly, randomGrey(), cv::LINE_AA);
        break;
      }
      case 2:
      {
        std::vector<cv::Point> poly;
        const int k = rng.uniform(3, 7);
        for (int j = 0; j < k; ++j)
        {
          const double a = 2.0 * CV_PI * j / k + rng.uniform(-0.3, 0.3);
          const double r = size * rng.uniform(0.6, 1.4);
          poly.emplace_back(c.x + static_cast<int>(r * std::cos(a)), c.y + static_cast<int>(r * std::sin(a)));
        }
        cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, randomGrey(), cv::LINE_AA);
        break;
      }
      default:
      {
        std::string text;
        const int letters = rng.uniform(2, 6);
        for (int j = 0; j < letters; ++j)
        {
          text.push_back(
              static_cast<char>(rng.uniform(0, 2) == 0 ? 'A' + rng.uniform(0, 26) : '0' + rng.uniform(0, 10)));
        }
        const double scale = size / 12.0;
        cv::putText(img, text, c, cv::FONT_HERSHEY_SIMPLEX, std::max(0.3, scale), randomGrey(), std::max(1, size / 8),
                    cv::LINE_AA);
        break;
      }
    }
  }
  cv::GaussianBlur(img, f.image, cv::Size(3, 3), 0.7);
  return f;
}

visual_map::CameraIntrinsics intrinsics(int width_px, int height_px, double hfov_rad)
{
  visual_map::CameraIntrinsics in;
  in.width_px = width_px;
  in.height_px = height_px;
  in.fx = 0.5 * width_px / std::tan(0.5 * hfov_rad);
  in.fy = in.fx;
  in.cx = 0.5 * width_px - 0.5;
  in.cy = 0.5 * height_px - 0.5;
  return in;
}

Renderer::Renderer(const Floor& floor, const visual_map::CameraIntrinsics& intrinsics,
                   const Eigen::Isometry3d& T_base_camera)
    : floor_(floor), intrinsics_(intrinsics), T_base_camera_(T_base_camera)
{
  const visual_map::PinholeCamera camera(intrinsics);
  rays_.reserve(static_cast<std::size_t>(intrinsics.width_px * intrinsics.height_px));
  for (int v = 0; v < intrinsics.height_px; ++v)
  {
    for (int u = 0; u < intrinsics.width_px; ++u)
    {
      rays_.push_back(camera.pixelToRay(Eigen::Vector2d(u, v)));
    }
  }
}

cv::Mat Renderer::render(const DronePose& pose) const
{
  const Eigen::Isometry3d T =
      visual_map::cameraPoseInWorld(pose.roll_rad, pose.pitch_rad, pose.yaw_rad, pose.p_m, T_base_camera_);
  const int w = intrinsics_.width_px;
  const int h = intrinsics_.height_px;
  cv::Mat map_u(h, w, CV_32F);
  cv::Mat map_v(h, w, CV_32F);
  const double inv_res = 1.0 / floor_.resolution_m;
  for (int v = 0; v < h; ++v)
  {
    float* mu = map_u.ptr<float>(v);
    float* mv = map_v.ptr<float>(v);
    for (int u = 0; u < w; ++u)
    {
      const visual_map::FloorHit hit = visual_map::intersectFloor(T, rays_[static_cast<std::size_t>(v * w + u)]);
      if (!hit.ok())
      {
        mu[u] = -1e6F;
        mv[u] = -1e6F;
        continue;
      }
      mu[u] = static_cast<float>((hit.p_world_m.x() - floor_.min_m.x()) * inv_res - 0.5);
      mv[u] = static_cast<float>((floor_.max_m.y() - hit.p_world_m.y()) * inv_res - 0.5);
    }
  }
  cv::Mat out;
  cv::remap(floor_.image, out, map_u, map_v, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(128));
  return out;
}

Features extract(const cv::Mat& image, Detector detector, int max_features)
{
  Features f;
  std::vector<cv::KeyPoint> kps;
  if (detector == Detector::kSift)
  {
    cv::Ptr<cv::SIFT> sift = cv::SIFT::create(max_features);
    sift->detectAndCompute(image, cv::noArray(), kps, f.descriptors);
    f.format = DescriptorFormat::kFloat32;
  }
  else
  {
    cv::Ptr<cv::ORB> orb = cv::ORB::create(max_features, 1.2F, 4, 15, 0, 2, cv::ORB::HARRIS_SCORE, 15);
    orb->detectAndCompute(image, cv::noArray(), kps, f.descriptors);
    f.format = DescriptorFormat::kBinary;
  }
  if (f.descriptors.empty())
  {
    f.descriptors.create(0, detector == Detector::kSift ? 128 : 32, detector == Detector::kSift ? CV_32F : CV_8U);
  }
  for (const cv::KeyPoint& k : kps)
  {
    f.px.emplace_back(k.pt.x, k.pt.y);
    f.response.push_back(k.response);
  }
  return f;
}

Frame toFrame(const Features& f, double stamp_s)
{
  Frame frame;
  frame.stamp_s = stamp_s;
  frame.keypoints_px = f.px;
  frame.descriptors = f.descriptors;
  frame.format = f.format;
  return frame;
}

void buildMap(FeatureMap* map, const Renderer& renderer, const Localizer& caster, const Eigen::Vector2d& min_m,
              const Eigen::Vector2d& max_m, double step_m, double altitude_m, Detector detector, double cell_size_m)
{
  std::set<std::pair<int, int>> filled;
  int k = 0;
  for (double x = min_m.x(); x <= max_m.x() + 1e-9; x += step_m)
  {
    for (double y = min_m.y(); y <= max_m.y() + 1e-9; y += step_m, ++k)
    {
      DronePose pose;
      pose.p_m = Eigen::Vector3d(x, y, altitude_m);
      pose.yaw_rad = 0.1 * ((k % 3) - 1);
      const Features f = extract(renderer.render(pose), detector, 1000);
      const FloorFeatures cast = caster.castToFloor(toFrame(f, 0.0), estimateFrom(pose, 0.01, 0.01));
      // Strongest feature per cell of this frame (eq. 10), then only cells still empty.
      std::map<std::pair<int, int>, int> best;
      for (std::size_t i = 0; i < cast.size(); ++i)
      {
        const std::pair<int, int> cell(static_cast<int>(std::floor(cast.p_map_m[i].x() / cell_size_m + 0.5)),
                                       static_cast<int>(std::floor(cast.p_map_m[i].y() / cell_size_m + 0.5)));
        const int kp = cast.cell_ids[i];
        auto it = best.find(cell);
        if (it == best.end() ||
            f.response[static_cast<std::size_t>(kp)] > f.response[static_cast<std::size_t>(it->second)])
        {
          best[cell] = static_cast<int>(i);
        }
      }
      std::vector<Eigen::Vector2i> cells;
      std::vector<Eigen::Vector2d> positions;
      std::vector<float> responses;
      cv::Mat desc;
      for (const auto& [cell, i] : best)
      {
        if (!filled.insert(cell).second)
        {
          continue;
        }
        cells.emplace_back(cell.first, cell.second);
        positions.push_back(cast.p_map_m[static_cast<std::size_t>(i)]);
        responses.push_back(f.response[static_cast<std::size_t>(cast.cell_ids[static_cast<std::size_t>(i)])]);
        desc.push_back(cast.descriptors.row(i));
      }
      std::string why;
      if (!cells.empty())
      {
        map->upsert(f.format, cell_size_m, cells, positions, responses, desc, &why);
      }
    }
  }
}

PoseEstimate estimateFrom(const DronePose& pose, double sigma_xy_m, double sigma_yaw_rad)
{
  PoseEstimate e;
  e.p_map_base_m = pose.p_m;
  e.roll_rad = pose.roll_rad;
  e.pitch_rad = pose.pitch_rad;
  e.yaw_rad = pose.yaw_rad;
  e.covariance =
      Eigen::Vector3d(sigma_xy_m * sigma_xy_m, sigma_xy_m * sigma_xy_m, sigma_yaw_rad * sigma_yaw_rad).asDiagonal();
  return e;
}

}  // namespace synthetic
}  // namespace localizer
