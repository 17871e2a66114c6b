#include "synthetic_floor.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "visual_map/floor_geometry.h"

namespace visual_map
{
namespace test
{
cv::Vec3f SyntheticFloor::sample(const Eigen::Vector2d& p) const
{
  const double u = (p.x() - origin_m.x()) / resolution_m - 0.5;
  const double v = rgb.rows - (p.y() - origin_m.y()) / resolution_m - 0.5;
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  if (u0 < 0 || v0 < 0 || u0 + 1 >= rgb.cols || v0 + 1 >= rgb.rows)
    return cv::Vec3f(0, 0, 0);
  const float a = static_cast<float>(u - u0), b = static_cast<float>(v - v0);
  const cv::Vec3f c00 = rgb.at<cv::Vec3b>(v0, u0), c01 = rgb.at<cv::Vec3b>(v0, u0 + 1);
  const cv::Vec3f c10 = rgb.at<cv::Vec3b>(v0 + 1, u0), c11 = rgb.at<cv::Vec3b>(v0 + 1, u0 + 1);
  return (1 - b) * ((1 - a) * c00 + a * c01) + b * ((1 - a) * c10 + a * c11);
}

SyntheticFloor makeFloor(double width_m, double height_m, const std::vector<Eigen::Vector2d>& landmarks_m,
                         unsigned seed)
{
  SyntheticFloor f;
  f.origin_m = Eigen::Vector2d(-0.5 * width_m, -0.5 * height_m);
  f.landmarks_m = landmarks_m;
  const int w = static_cast<int>(std::lround(width_m / f.resolution_m));
  const int h = static_cast<int>(std::lround(height_m / f.resolution_m));
  std::mt19937 rng(seed);
  // Multi-scale noise: coarse blobs plus fine grain, in colour.
  cv::Mat acc(h, w, CV_32FC3, cv::Scalar(0, 0, 0));
  for (int scale : {64, 16, 4})
  {
    cv::Mat small(std::max(2, h / scale), std::max(2, w / scale), CV_32FC3);
    cv::RNG cvrng(rng());
    cvrng.fill(small, cv::RNG::NORMAL, cv::Scalar(0, 0, 0), cv::Scalar(1, 1, 1));
    cv::Mat up;
    cv::resize(small, up, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
    acc += up * (scale == 64 ? 40.0 : scale == 16 ? 30.0 : 20.0);
  }
  acc += cv::Scalar(120, 110, 100);
  acc.convertTo(f.rgb, CV_8UC3);
  for (const Eigen::Vector2d& l : landmarks_m)
  {
    const cv::Point c(static_cast<int>(std::lround((l.x() - f.origin_m.x()) / f.resolution_m - 0.5)),
                      static_cast<int>(std::lround(h - (l.y() - f.origin_m.y()) / f.resolution_m - 0.5)));
    const int half = static_cast<int>(std::lround(0.1 / f.resolution_m));
    cv::rectangle(f.rgb, cv::Rect(c.x - half, c.y - half, 2 * half + 1, 2 * half + 1), cv::Scalar(255, 255, 255),
                  cv::FILLED);
    cv::circle(f.rgb, c, static_cast<int>(std::lround(0.06 / f.resolution_m)), cv::Scalar(0, 0, 0), cv::FILLED,
               cv::LINE_AA);
  }
  return f;
}

cv::Mat renderFrame(const SyntheticFloor& floor, const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera)
{
  const int w = camera.intrinsics().width_px, h = camera.intrinsics().height_px;
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
    {
      const FloorHit hit = pixelToFloor(camera, T_world_camera, Eigen::Vector2d(x, y));
      const cv::Vec3f c = hit.ok() ? floor.sample(hit.p_world_m) : cv::Vec3f(0, 0, 0);
      img.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]), cv::saturate_cast<uchar>(c[2]));
    }
  return img;
}

Eigen::Isometry3d bottomCameraAt(double x, double y, double z, double yaw, double roll, double pitch)
{
  return cameraPoseInWorld(roll, pitch, yaw, Eigen::Vector3d(x, y, z), defaultBottomCameraMount());
}

}  // namespace test
}  // namespace visual_map
