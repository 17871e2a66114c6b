#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sample_calibrations.h"
#include "visual_map/camera_model.h"
#include "visual_map/elevation_map.h"

namespace visual_map
{
namespace
{
// A box on the floor: [x0, x1] x [y0, y1], top at h.
struct Box
{
  double x0, x1, y0, y1, h;
};
constexpr Box kBox{2.7, 3.3, 0.8, 1.2, 0.35};
constexpr double kHalfFov = 0.26;

// Sonar in base_link: beam (+x of sonar_link) straight down, 3 cm below the base.
Eigen::Isometry3d sonarPose(double x, double y, double z, double roll = 0.0, double pitch = 0.0)
{
  Eigen::Isometry3d T_base_sonar = Eigen::Isometry3d::Identity();
  T_base_sonar.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T_base_sonar.translation() = Eigen::Vector3d(0, 0, -0.03);
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.linear() = rotationFromRpy(roll, pitch, 0.0);
  T_world_base.translation() = Eigen::Vector3d(x, y, z);
  return T_world_base * T_base_sonar;
}

// The echo: the nearest surface over the cone (the simulator's trace-cone idea, finely sampled).
double echo(const Eigen::Isometry3d& T)
{
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d o = T.translation();
  for (int i = 0; i <= 6; ++i)
    for (int k = 0; k < 24; ++k)
    {
      const double th = kHalfFov * i / 6, ph = 2 * M_PI * k / 24;
      const Eigen::Vector3d d =
          T.linear() * Eigen::Vector3d(std::cos(th), std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph));
      if (d.z() >= 0)
        continue;
      const double t_top = (kBox.h - o.z()) / d.z();
      const Eigen::Vector3d p = o + t_top * d;
      if (p.x() >= kBox.x0 && p.x() <= kBox.x1 && p.y() >= kBox.y0 && p.y() <= kBox.y1)
        best = std::min(best, t_top);
      best = std::min(best, -o.z() / d.z());
    }
  return best;
}

ElevationMap flyOver()
{
  ElevationMap map;
  for (double y = 0.0; y <= 2.01; y += 0.1)
    for (double x = 2.0; x <= 4.01; x += 0.05)
    {
      const Eigen::Isometry3d T = sonarPose(x, y, 0.83, 0.02 * std::sin(10 * x), 0.02 * std::cos(7 * y));
      EXPECT_EQ(map.insertRange(T, echo(T), 2 * kHalfFov, 0.0, 6.0), RangeSkip::kNone);
    }
  return map;
}

TEST(ElevationMap, BoxTopAppearsAtItsHeightAndFootprint)
{
  const ElevationMap map = flyOver();
  const double res = map.params().resolution_m;
  // Box top within one voxel, across the box (not only at its centre).
  for (double x = kBox.x0 + 0.05; x <= kBox.x1 - 0.05; x += 0.05)
    for (double y = kBox.y0 + 0.05; y <= kBox.y1 - 0.05; y += 0.05)
    {
      double z = 0;
      ASSERT_TRUE(map.surfaceHeight(Eigen::Vector2d(x, y), &z)) << x << " " << y;
      EXPECT_NEAR(z, kBox.h, res) << x << " " << y;
    }
  // Footprint: occupied voxels well above the floor lie within the box grown by one voxel plus the
  // cone's radius at the longest range that still sees the box top (0.45 m / cos(fov / 2)), the
  // cone tilted by up to 0.02 rad.
  const double cone_radius = (0.8 - kBox.h) / std::cos(kHalfFov) * std::sin(kHalfFov + 0.02);
  int high = 0;
  for (const Voxel& v : map.occupiedVoxels())
  {
    if (v.centre_m.z() < 0.15)
      continue;
    ++high;
    const double grow = res + cone_radius;
    EXPECT_GE(v.centre_m.x(), kBox.x0 - grow);
    EXPECT_LE(v.centre_m.x(), kBox.x1 + grow);
    EXPECT_GE(v.centre_m.y(), kBox.y0 - grow);
    EXPECT_LE(v.centre_m.y(), kBox.y1 + grow);
  }
  EXPECT_GT(high, 20);
  // The bare floor: at its height, with free air above it.
  double z = 1;
  ASSERT_TRUE(map.surfaceHeight(Eigen::Vector2d(2.2, 0.2), &z));
  EXPECT_NEAR(z, 0.0, res);
  for (double h : {0.2, 0.4, 0.6})
    EXPECT_EQ(map.occupancyAt(Eigen::Vector3d(2.2, 0.2, h)), 0) << h;
  EXPECT_EQ(map.occupancyAt(Eigen::Vector3d(-5, -5, 0.4)), -1);
}

TEST(ElevationMap, BadEchoesAreSkipped)
{
  ElevationMap map;
  const Eigen::Isometry3d T = sonarPose(0, 0, 0.8);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(map.insertRange(T, inf, 0.52, 0.0, 6.0), RangeSkip::kNoEcho);
  EXPECT_EQ(map.insertRange(T, nan, 0.52, 0.0, 6.0), RangeSkip::kNoEcho);
  EXPECT_EQ(map.insertRange(T, 7.0, 0.52, 0.0, 6.0), RangeSkip::kOutOfRange);
  EXPECT_EQ(map.insertRange(T, 0.1, 0.52, 0.2, 6.0), RangeSkip::kOutOfRange);
  EXPECT_EQ(map.insertRange(T, 0.8, nan, 0.0, 6.0), RangeSkip::kBadFov);
  EXPECT_EQ(map.insertRange(sonarPose(nan, 0, 0.8), 0.8, 0.52, 0.0, 6.0), RangeSkip::kInvalidPose);
  EXPECT_EQ(map.leafCount(), 0u);
  EXPECT_EQ(map.insertRange(T, 0.8, 0.52, 0.0, 6.0), RangeSkip::kNone);
  EXPECT_GT(map.leafCount(), 0u);
}

}  // namespace
}  // namespace visual_map
