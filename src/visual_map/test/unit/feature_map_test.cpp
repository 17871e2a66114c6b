#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sample_calibrations.h"
#include "synthetic_floor.h"
#include "visual_map/feature_map.h"

namespace visual_map
{
namespace
{
using test::deg;

DescriptorLayout floatLayout(int length = 4)
{
  DescriptorLayout l;
  l.type = "TEST";
  l.cv_type = CV_32F;
  l.length = length;
  return l;
}

FloorFeature feature(double x, double y, float response, float tag = 0.0f)
{
  FloorFeature f;
  f.p_world_m = Eigen::Vector2d(x, y);
  f.response = response;
  f.descriptor = cv::Mat(1, 4, CV_32F, cv::Scalar(tag));
  return f;
}

TEST(FeatureMap, CellPositionsAreWithinOneCentimetreOfTheFeaturesOnTheFloor)
{
  // Landmark discs on a grid; SIFT finds blobs at their centres.
  std::vector<Eigen::Vector2d> discs;
  for (double x = -0.4; x <= 0.41; x += 0.2)
    for (double y = -0.3; y <= 0.31; y += 0.2)
      discs.emplace_back(x, y);
  const test::SyntheticFloor floor = test::makeFloor(3.0, 3.0, discs);
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(320, 240, deg(64.0));
  const Eigen::Isometry3d T = test::bottomCameraAt(0.02, -0.03, 0.8, 0.3, deg(3), deg(-2));
  ExtractorParams ep;
  ep.max_keypoints = 2000;
  const FeatureExtractor ex(ep);
  FrameFeatureSet frame;
  ASSERT_EQ(ex.extract(test::renderFrame(floor, cam, T), &frame), ExtractStatus::kOk);
  const std::vector<FloorFeature> cast = castToFloor(cam, T, frame);
  ASSERT_EQ(cast.size(), frame.keypoints.size());

  FeatureMap map;
  DescriptorLayout layout;
  layout.type = "SIFT";
  layout.cv_type = CV_32F;
  layout.length = 128;
  map.update(cast, layout);
  // Every disc whose cell holds a keypoint of the disc's size: that cell's position is the centre.
  int found = 0;
  for (const Eigen::Vector2d& d : discs)
  {
    double best = 1e9;
    for (const FeatureCell& c : map.cells())
      best = std::min(best, (c.p_world_m - d).norm());
    if (best < 0.03)
    {
      ++found;
      EXPECT_LT(best, 0.01) << d.transpose();
    }
  }
  EXPECT_GE(found, 10);
  // Cast positions are exactly the keypoints' rays on the floor: back-projection returns the pixel.
  for (std::size_t i = 0; i < cast.size(); ++i)
  {
    Eigen::Vector2d px;
    ASSERT_TRUE(floorToPixel(cam, T, cast[i].p_world_m, &px));
    EXPECT_NEAR(px.x(), frame.keypoints[i].pt.x, 1e-3);
    EXPECT_NEAR(px.y(), frame.keypoints[i].pt.y, 1e-3);
  }
}

TEST(FeatureMap, Eq10KeepsTheFirstFeatureOfACell)
{
  FeatureMap map;
  // One frame: three features in cell (1, 2), the strongest is kept.
  auto changed = map.update({feature(0.11, 0.19, 1.0f, 1), feature(0.12, 0.21, 3.0f, 2), feature(0.09, 0.2, 2.0f, 3),
                             feature(-0.31, 0.0, 0.5f, 4)},
                            floatLayout());
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(changed.size(), 2u);
  const FeatureCell* c = map.find(Eigen::Vector2i(1, 2));
  ASSERT_NE(c, nullptr);
  EXPECT_FLOAT_EQ(c->response, 3.0f);
  EXPECT_FLOAT_EQ(c->descriptor.at<float>(0, 0), 2.0f);
  EXPECT_NEAR(c->p_world_m.x(), 0.12, 1e-12);
  ASSERT_NE(map.find(Eigen::Vector2i(-3, 0)), nullptr);

  // A later, stronger feature in the same cell leaves it alone (eq. 10); a new cell is filled.
  changed = map.update({feature(0.1, 0.2, 10.0f, 9), feature(0.5, 0.5, 1.0f, 8)}, floatLayout());
  EXPECT_EQ(map.size(), 3u);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(map.cell(changed[0]).cell, Eigen::Vector2i(5, 5));
  c = map.find(Eigen::Vector2i(1, 2));
  EXPECT_FLOAT_EQ(c->response, 3.0f);
  EXPECT_FLOAT_EQ(c->descriptor.at<float>(0, 0), 2.0f);

  // keep_strongest replaces it.
  FeatureMapParams p;
  p.policy = CellPolicy::kKeepStrongest;
  FeatureMap strongest(p);
  strongest.update({feature(0.1, 0.2, 3.0f, 1)}, floatLayout());
  changed = strongest.update({feature(0.1, 0.2, 10.0f, 9), feature(0.1, 0.21, 1.0f, 7)}, floatLayout());
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_FLOAT_EQ(strongest.find(Eigen::Vector2i(1, 2))->descriptor.at<float>(0, 0), 9.0f);
}

TEST(FeatureMap, BadInputIsRefusedOrIgnored)
{
  FeatureMap map;
  map.update({feature(0.0, 0.0, 1.0f)}, floatLayout());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  map.update({feature(nan, 0.0, 1.0f), feature(1e30, 0.0, 1.0f), feature(1.0, 1.0, std::nanf(""))}, floatLayout());
  EXPECT_EQ(map.size(), 1u);
  DescriptorLayout binary;
  binary.type = "ORB";
  binary.cv_type = CV_8U;
  binary.length = 32;
  FloorFeature b;
  b.p_world_m = Eigen::Vector2d(2, 2);
  b.descriptor = cv::Mat(1, 32, CV_8U, cv::Scalar(1));
  EXPECT_THROW(map.update({b}, binary), std::invalid_argument);
  EXPECT_THROW(map.update({feature(3, 3, 1.0f)}, floatLayout(5)), std::invalid_argument);
  EXPECT_EQ(map.size(), 1u);
  EXPECT_EQ(map.layout(), floatLayout());
}

TEST(FeatureMap, WindowQueryReturnsExactlyTheCellsInside)
{
  FeatureMap map;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-7.0, 7.0);
  std::vector<FloorFeature> fs;
  for (int i = 0; i < 5000; ++i)
    fs.push_back(feature(u(rng), u(rng), 1.0f, static_cast<float>(i)));
  map.update(fs, floatLayout());
  ASSERT_GT(map.size(), 3000u);
  for (int trial = 0; trial < 50; ++trial)
  {
    Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
    const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    std::vector<std::size_t> brute;
    for (std::size_t i = 0; i < map.size(); ++i)
    {
      const Eigen::Vector2d& p = map.cell(i).p_world_m;
      if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y())
        brute.push_back(i);
    }
    EXPECT_EQ(map.queryWindow(lo, hi), brute) << lo.transpose() << " .. " << hi.transpose();
    const FeatureWindow w = map.window(lo, hi);
    ASSERT_EQ(w.positions_m.size(), brute.size());
    ASSERT_EQ(w.descriptors.rows, static_cast<int>(brute.size()));
    for (std::size_t r = 0; r < brute.size(); ++r)
    {
      EXPECT_EQ(w.positions_m[r], map.cell(brute[r]).p_world_m);
      EXPECT_EQ(w.descriptors.at<float>(static_cast<int>(r), 0), map.cell(brute[r]).descriptor.at<float>(0, 0));
    }
  }
  EXPECT_TRUE(map.queryWindow(Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0)).empty());
  EXPECT_TRUE(map.queryWindow(Eigen::Vector2d(100, 100), Eigen::Vector2d(200, 200)).empty());
}

}  // namespace
}  // namespace visual_map
