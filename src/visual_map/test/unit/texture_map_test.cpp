#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "sample_calibrations.h"
#include "synthetic_floor.h"
#include "visual_map/texture_map.h"

namespace visual_map
{
namespace
{
using test::deg;

const std::vector<Eigen::Vector2d> kLandmarks = {{-0.9, 0.4}, {0.8, -0.5}, {0.3, 0.6}};

const test::SyntheticFloor& floor()
{
  static const test::SyntheticFloor f = test::makeFloor(4.0, 3.0, kLandmarks);
  return f;
}

// A lawnmower over [-1.4, 1.4] x [-0.9, 0.9] at 0.8 m, yaw and a little tilt varying: exact poses.
void mapFloor(TextureMap* map, const PinholeCamera& cam, const test::SyntheticFloor& f = floor())
{
  int k = 0;
  for (double y = -0.9; y <= 0.91; y += 0.3)
    for (double x = -1.4; x <= 1.41; x += 0.35, ++k)
    {
      const Eigen::Isometry3d T = test::bottomCameraAt(x, y, 0.8 + 0.05 * std::sin(k), 0.4 * std::sin(0.7 * k),
                                                       deg(4.0) * std::sin(1.3 * k), deg(3.0) * std::cos(0.9 * k));
      ASSERT_EQ(map->insert(test::renderFrame(f, cam, T), cam, T), FrameSkip::kNone) << k;
    }
}

double grey(const cv::Vec3f& c)
{
  return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
}

// Normalised cross-correlation of the painted mosaic pixels with the floor at the same points.
double nccWithFloor(const TextureMap& map, std::size_t* painted)
{
  Eigen::Vector2d origin;
  const cv::Mat m = map.mosaic(&origin);
  const double r = map.params().resolution_m_per_px;
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  std::size_t n = 0;
  for (int v = 0; v < m.rows; ++v)
    for (int u = 0; u < m.cols; ++u)
    {
      const cv::Vec4b c = m.at<cv::Vec4b>(v, u);
      if (c[3] == 0)
        continue;
      const Eigen::Vector2d p(origin.x() + (u + 0.5) * r, origin.y() + (m.rows - v - 0.5) * r);
      const double a = grey(cv::Vec3f(c[0], c[1], c[2])), b = grey(floor().sample(p));
      sa += a;
      sb += b;
      saa += a * a;
      sbb += b * b;
      sab += a * b;
      ++n;
    }
  *painted = n;
  const double cov = sab / n - (sa / n) * (sb / n);
  return cov / std::sqrt((saa / n - (sa / n) * (sa / n)) * (sbb / n - (sb / n) * (sb / n)));
}

// Centroid of the dark pixels within 0.09 m of `guess` in the mosaic (a landmark disc).
Eigen::Vector2d darkCentroid(const TextureMap& map, const Eigen::Vector2d& guess)
{
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double wsum = 0;
  const double r = map.params().resolution_m_per_px;
  for (double y = guess.y() - 0.09; y <= guess.y() + 0.09; y += r)
    for (double x = guess.x() - 0.09; x <= guess.x() + 0.09; x += r)
    {
      cv::Vec4b c;
      if (!map.sample(Eigen::Vector2d(x, y), &c))
        continue;
      const double w = std::max(0.0, 128.0 - grey(cv::Vec3f(c[0], c[1], c[2])));
      sum += w * Eigen::Vector2d(x, y);
      wsum += w;
    }
  return wsum > 0 ? Eigen::Vector2d(sum / wsum) : Eigen::Vector2d(1e9, 1e9);
}

TEST(TextureMap, ReproducesTheFloorWithExactPoses)
{
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(176, 144, deg(64.0));
  TextureMap map;
  mapFloor(&map, cam);
  std::size_t painted = 0;
  const double ncc = nccWithFloor(map, &painted);
  const double area = painted * std::pow(map.params().resolution_m_per_px, 2);
  EXPECT_GT(area, 3.0) << "m^2 mapped";
  EXPECT_GT(ncc, 0.9);
  for (const Eigen::Vector2d& l : kLandmarks)
    EXPECT_LT((darkCentroid(map, l) - l).norm(), 0.01) << l.transpose();
}

TEST(TextureMap, DistortedCameraIsUndistortedBeforeTheWarp)
{
  CameraIntrinsics in = test::bottomCalibration();
  // The 640x360 sample calibration scaled to 320x180 keeps the test fast.
  in.fx /= 2;
  in.fy /= 2;
  in.cx = (in.cx + 0.5) / 2 - 0.5;
  in.cy = (in.cy + 0.5) / 2 - 0.5;
  in.width_px = 320;
  in.height_px = 180;
  in.distortion = {{-0.2, 0.05, 0.0, 0.0, 0.0}};
  const PinholeCamera cam(in);
  TextureMap map;
  const Eigen::Isometry3d T = test::bottomCameraAt(0.8, -0.4, 0.5, 0.2);
  ASSERT_EQ(map.insert(test::renderFrame(floor(), cam, T), cam, T), FrameSkip::kNone);
  EXPECT_LT((darkCentroid(map, kLandmarks[1]) - kLandmarks[1]).norm(), 0.01);
}

TEST(TextureMap, GrowsInTilesWithTheAreaSeen)
{
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(176, 144, deg(64.0));
  TextureMap map;
  const cv::Mat img = test::renderFrame(floor(), cam, test::bottomCameraAt(0, 0, 0.8, 0));
  ASSERT_EQ(map.insert(img, cam, test::bottomCameraAt(0, 0, 0.8, 0)), FrameSkip::kNone);
  const std::size_t one = map.tileCount();
  EXPECT_LE(one, 4u);  // a 1.0 x 0.8 m footprint spans at most 2 x 2 tiles of 1.25 m
  // A frame 500 m away adds its own few tiles, not a canvas spanning the gap.
  ASSERT_EQ(map.insert(img, cam, test::bottomCameraAt(500, -300, 0.8, 0)), FrameSkip::kNone);
  EXPECT_LE(map.tileCount(), 2 * one);
  const std::size_t tile_bytes = 256u * 256u * 4u;
  EXPECT_EQ(map.memoryBytes(), map.tileCount() * tile_bytes);
}

TEST(TextureMap, OverlapPolicies)
{
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(176, 144, deg(64.0));
  const Eigen::Isometry3d T = test::bottomCameraAt(0, 0, 0.8, 0);
  const cv::Mat a(144, 176, CV_8UC3, cv::Scalar(200, 40, 40));
  cv::Mat b(144, 176, CV_8UC3, cv::Scalar(40, 40, 200));
  cv::randn(b, cv::Scalar(40, 40, 200), cv::Scalar(20, 20, 20));  // contrast, so it is not blank
  cv::Mat a_tex;
  cv::randn(a_tex = a.clone(), cv::Scalar(200, 40, 40), cv::Scalar(20, 20, 20));
  auto centre = [](const TextureMap& m)
  {
    cv::Vec4b c;
    EXPECT_TRUE(m.sample(Eigen::Vector2d(0.0, 0.0), &c));
    return c;
  };
  TextureMapParams p;
  p.min_sharpness = 0.0;
  for (OverlapPolicy policy : {OverlapPolicy::kOverwrite, OverlapPolicy::kFirst, OverlapPolicy::kFeather})
  {
    p.overlap = policy;
    TextureMap map(p);
    ASSERT_EQ(map.insert(a_tex, cam, T), FrameSkip::kNone);
    ASSERT_EQ(map.insert(b, cam, T), FrameSkip::kNone);
    const cv::Vec4b c = centre(map);
    if (policy == OverlapPolicy::kOverwrite)
    {
      EXPECT_GT(c[2], 120) << "newest frame wins";
    }
    if (policy == OverlapPolicy::kFirst)
    {
      EXPECT_GT(c[0], 120) << "first frame kept";
    }
    if (policy == OverlapPolicy::kFeather)
    {
      EXPECT_GT(c[0], 70);  // equal weights at the centre: the mean of both
      EXPECT_GT(c[2], 70);
    }
  }
  EXPECT_EQ(overlapPolicyFromString("feather"), OverlapPolicy::kFeather);
  EXPECT_THROW(overlapPolicyFromString("blend"), std::invalid_argument);
}

TEST(TextureMap, BadFramesAreSkippedByReasonAndLeaveTheMapUnchanged)
{
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(176, 144, deg(64.0));
  TextureMap map;
  const Eigen::Isometry3d T = test::bottomCameraAt(0, 0, 0.8, 0);
  const cv::Mat img = test::renderFrame(floor(), cam, T);
  ASSERT_EQ(map.insert(img, cam, T), FrameSkip::kNone);
  Eigen::Vector2d o0;
  const cv::Mat before = map.mosaic(&o0).clone();

  const double nan = std::numeric_limits<double>::quiet_NaN();
  cv::Mat blurred;
  cv::GaussianBlur(img, blurred, cv::Size(0, 0), 6.0);
  const cv::Mat other = test::renderFrame(floor(), cam, test::bottomCameraAt(0.3, 0.2, 0.8, 0.5));
  EXPECT_EQ(map.insert(other, cam, test::bottomCameraAt(0, 0, 0.8, 0, deg(30), 0)), FrameSkip::kTilt);
  EXPECT_EQ(map.insert(other, cam, test::bottomCameraAt(0, 0, 9.0, 0)), FrameSkip::kAltitude);
  EXPECT_EQ(map.insert(other, cam, test::bottomCameraAt(0, 0, 0.05, 0)), FrameSkip::kAltitude);
  EXPECT_EQ(map.insert(other, cam, test::bottomCameraAt(nan, 0, 0.8, 0)), FrameSkip::kInvalidPose);
  EXPECT_EQ(map.insert(cv::Mat(144, 176, CV_8UC3, cv::Scalar(0, 0, 0)), cam, T), FrameSkip::kBlank);
  EXPECT_EQ(map.insert(blurred, cam, T), FrameSkip::kBlur);
  EXPECT_EQ(map.insert(cv::Mat(), cam, T), FrameSkip::kBadImage);
  EXPECT_EQ(map.insert(cv::Mat(144, 176, CV_16UC1, cv::Scalar(0)), cam, T), FrameSkip::kBadImage);
  EXPECT_EQ(map.insert(img(cv::Rect(0, 0, 100, 100)).clone(), cam, T), FrameSkip::kBadImage);  // size != camera

  Eigen::Vector2d o1;
  const cv::Mat after = map.mosaic(&o1);
  EXPECT_EQ(o0, o1);
  ASSERT_EQ(before.size(), after.size());
  EXPECT_EQ(cv::norm(before, after, cv::NORM_INF), 0.0);
}

TEST(TextureMap, MosaicRoundTripsThroughSetMosaic)
{
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(176, 144, deg(64.0));
  TextureMap map;
  const Eigen::Isometry3d T = test::bottomCameraAt(-0.7, 0.3, 0.8, 1.0);
  ASSERT_EQ(map.insert(test::renderFrame(floor(), cam, T), cam, T), FrameSkip::kNone);
  Eigen::Vector2d origin;
  const cv::Mat m = map.mosaic(&origin);
  TextureMap copy;
  copy.setMosaic(m, origin);
  Eigen::Vector2d origin2;
  const cv::Mat m2 = copy.mosaic(&origin2);
  EXPECT_NEAR((origin - origin2).norm(), 0.0, 1e-12);
  EXPECT_EQ(cv::norm(m, m2, cv::NORM_INF), 0.0);
  EXPECT_THROW(copy.setMosaic(m, origin + Eigen::Vector2d(0.001, 0)), std::invalid_argument);
  EXPECT_EQ(copy.tileCount(), map.tileCount());  // unchanged by the refused call
}

}  // namespace
}  // namespace visual_map
