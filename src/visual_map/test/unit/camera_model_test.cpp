#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "sample_calibrations.h"
#include "visual_map/camera_model.h"

namespace visual_map
{
namespace
{
using test::bottomCalibration;
using test::deg;
using test::frontCalibration;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Runs f and returns the std::invalid_argument message, or "" if nothing was thrown.
template <typename F>
std::string invalidArgumentMessage(F f)
{
  try
  {
    f();
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}

TEST(CameraIntrinsics, ValidCalibrationsPass)
{
  EXPECT_NO_THROW(bottomCalibration().validate());
  EXPECT_NO_THROW(frontCalibration().validate());
}

TEST(CameraIntrinsics, EachBadValueIsNamed)
{
  auto with = [](auto mutate)
  {
    CameraIntrinsics in = bottomCalibration();
    mutate(in);
    return invalidArgumentMessage([&] { in.validate(); });
  };
  EXPECT_NE(with([](CameraIntrinsics& in) { in.fx = 0.0; }).find("fx"), std::string::npos);
  EXPECT_NE(with([](CameraIntrinsics& in) { in.fy = -3.0; }).find("fy"), std::string::npos);
  EXPECT_NE(with([](CameraIntrinsics& in) { in.fy = kNaN; }).find("fy"), std::string::npos);
  EXPECT_NE(with([](CameraIntrinsics& in) { in.cx = kInf; }).find("cx"), std::string::npos);
  EXPECT_NE(with([](CameraIntrinsics& in) { in.cy = kNaN; }).find("cy"), std::string::npos);
  EXPECT_NE(with([](CameraIntrinsics& in) { in.distortion[1] = kNaN; }).find("k2"), std::string::npos);
  EXPECT_NE(with([](CameraIntrinsics& in) { in.distortion[3] = kInf; }).find("p2"), std::string::npos);
  EXPECT_NE(with([](CameraIntrinsics& in) { in.width_px = 0; }).find("width_px"), std::string::npos);
  EXPECT_NE(with([](CameraIntrinsics& in) { in.height_px = -1; }).find("height_px"), std::string::npos);
  // A default-constructed struct is not a camera.
  EXPECT_THROW(CameraIntrinsics().validate(), std::invalid_argument);
  EXPECT_THROW(PinholeCamera{CameraIntrinsics{}}, std::invalid_argument);
}

TEST(PinholeCamera, FromHorizontalFov)
{
  // 64 deg over 640 px: fx = 320 / tan(32 deg); principal point at the centre of the pixel grid.
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(640, 360, deg(64.0));
  EXPECT_NEAR(cam.intrinsics().fx, 320.0 / std::tan(deg(32.0)), 1e-9);
  EXPECT_DOUBLE_EQ(cam.intrinsics().fy, cam.intrinsics().fx);
  EXPECT_DOUBLE_EQ(cam.intrinsics().cx, 319.5);
  EXPECT_DOUBLE_EQ(cam.intrinsics().cy, 179.5);
  EXPECT_FALSE(cam.hasDistortion());
  EXPECT_EQ(cam.maxRadiusSquared(), kInf);
  // The outer edges of the border pixels lie at +-32 deg.
  const Eigen::Vector3d right = cam.pixelToRay(Eigen::Vector2d(639.5, 179.5));
  EXPECT_NEAR(std::atan2(right.x(), right.z()), deg(32.0), 1e-12);
  const Eigen::Vector3d left = cam.pixelToRay(Eigen::Vector2d(-0.5, 179.5));
  EXPECT_NEAR(std::atan2(left.x(), left.z()), -deg(32.0), 1e-12);

  EXPECT_THROW(PinholeCamera::fromHorizontalFov(640, 360, 0.0), std::invalid_argument);
  EXPECT_THROW(PinholeCamera::fromHorizontalFov(640, 360, EIGEN_PI), std::invalid_argument);
  EXPECT_THROW(PinholeCamera::fromHorizontalFov(640, 360, kNaN), std::invalid_argument);
  EXPECT_THROW(PinholeCamera::fromHorizontalFov(0, 360, deg(64.0)), std::invalid_argument);
}

TEST(PinholeCamera, KMatrixAndPrincipalRay)
{
  const PinholeCamera cam(bottomCalibration());
  Eigen::Matrix3d K_expected;
  K_expected << 700.5, 0.0, 319.5, 0.0, 701.7, 218.7, 0.0, 0.0, 1.0;
  EXPECT_TRUE(cam.K().isApprox(K_expected, 1e-15));
  EXPECT_TRUE(cam.hasDistortion());
  // The principal point is undistorted by any radial/tangential model: ray = optical axis.
  const Eigen::Vector3d ray = cam.pixelToRay(Eigen::Vector2d(319.5, 218.7));
  EXPECT_NEAR((ray - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
  const Eigen::Vector3d corner = cam.pixelToRay(Eigen::Vector2d(-0.5, -0.5));
  EXPECT_NEAR(corner.norm(), 1.0, 1e-15);
  EXPECT_LT(corner.x(), 0.0);
  EXPECT_LT(corner.y(), 0.0);
}

TEST(PinholeCamera, DistortionMatchesPlumbBobByHand)
{
  // x = (0.1, 0.2): r^2 = 0.05, xy = 0.02.
  const Eigen::Vector2d xy(0.1, 0.2);
  auto distortWith = [&](int index, double value)
  {
    CameraIntrinsics in = bottomCalibration();
    in.distortion = {{0.0, 0.0, 0.0, 0.0, 0.0}};
    in.distortion[index] = value;
    return PinholeCamera(in).distortNormalized(xy);
  };
  // k1 = 0.1: radial = 1 + 0.1 * 0.05 = 1.005.
  EXPECT_NEAR((distortWith(0, 0.1) - Eigen::Vector2d(0.1005, 0.201)).norm(), 0.0, 1e-15);
  // k2 = 1: radial = 1 + 0.05^2 = 1.0025.
  EXPECT_NEAR((distortWith(1, 1.0) - Eigen::Vector2d(0.10025, 0.2005)).norm(), 0.0, 1e-15);
  // p1 = 0.01: dx = 2 p1 x y = 0.0004, dy = p1 (r^2 + 2 y^2) = 0.0013.
  EXPECT_NEAR((distortWith(2, 0.01) - Eigen::Vector2d(0.1004, 0.2013)).norm(), 0.0, 1e-15);
  // p2 = 0.01: dx = p2 (r^2 + 2 x^2) = 0.0007, dy = 2 p2 x y = 0.0004.
  EXPECT_NEAR((distortWith(3, 0.01) - Eigen::Vector2d(0.1007, 0.2004)).norm(), 0.0, 1e-15);
  // k3 = 1: radial = 1 + 0.05^3 = 1.000125.
  EXPECT_NEAR((distortWith(4, 1.0) - Eigen::Vector2d(0.1000125, 0.200025)).norm(), 0.0, 1e-15);
}

// Distort/undistort both ways over the whole image, for the sample calibrations.
void checkDistortionRoundTrip(const CameraIntrinsics& in)
{
  const PinholeCamera cam(in);
  double max_undistort_err = 0.0;  // |distort(undistort(x_d)) - x_d|, normalised
  double max_inverse_err = 0.0;    // |undistort(distort(x)) - x|, normalised
  double max_pixel_err = 0.0;      // |project(pixelToRay(px)) - px|, px
  int failures = 0;
  for (double v = -0.5; v <= in.height_px - 0.5; v += 4.0)
  {
    for (double u = -0.5; u <= in.width_px - 0.5; u += 4.0)
    {
      const Eigen::Vector2d px(u, v);
      const Eigen::Vector2d xy_d((u - in.cx) / in.fx, (v - in.cy) / in.fy);
      const Eigen::Vector2d xy = cam.undistortNormalized(xy_d);
      Eigen::Vector2d px_back(kNaN, kNaN);
      if (!xy.allFinite() || !cam.projectPoint(cam.pixelToRay(px), &px_back))
      {
        ++failures;
        continue;
      }
      max_undistort_err = std::max(max_undistort_err, (cam.distortNormalized(xy) - xy_d).norm());
      max_inverse_err = std::max(max_inverse_err, (cam.undistortNormalized(cam.distortNormalized(xy)) - xy).norm());
      max_pixel_err = std::max(max_pixel_err, (px_back - px).norm());
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_LT(max_undistort_err, 1e-12);
  EXPECT_LT(max_inverse_err, 1e-12);
  EXPECT_LT(max_pixel_err, 1e-9);
}

TEST(PinholeCamera, BottomCalibrationRoundTrip)
{
  checkDistortionRoundTrip(bottomCalibration());
}

TEST(PinholeCamera, StrongBarrelFrontCalibrationRoundTrip)
{
  const CameraIntrinsics in = frontCalibration();
  checkDistortionRoundTrip(in);
  // 1 + 3 k1 s + 5 k2 s^2 has no real root (9 k1^2 < 20 k2): this model never folds.
  EXPECT_EQ(PinholeCamera(in).maxRadiusSquared(), kInf);
  // Barrel: the undistorted corner lies farther from the axis than the distorted one.
  const PinholeCamera cam(in);
  const Eigen::Vector2d xy_d((-0.5 - in.cx) / in.fx, (-0.5 - in.cy) / in.fy);
  EXPECT_GT(cam.undistortNormalized(xy_d).norm(), xy_d.norm() * 1.1);
}

TEST(PinholeCamera, RandomNormalisedRoundTrip)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-0.8, 0.8);
  for (const CameraIntrinsics& in : {bottomCalibration(), frontCalibration()})
  {
    const PinholeCamera cam(in);
    double max_err = 0.0;
    for (int i = 0; i < 2000; ++i)
    {
      const Eigen::Vector2d xy(uni(rng), uni(rng));
      max_err = std::max(max_err, (cam.undistortNormalized(cam.distortNormalized(xy)) - xy).norm());
    }
    EXPECT_LT(max_err, 1e-12);
  }
}

TEST(PinholeCamera, FoldingDistortionIsRefusedBeyondItsRadius)
{
  // k1 = -0.3 alone: d/dr [r (1 - 0.3 r^2)] = 1 - 0.9 r^2 vanishes at r^2 = 1 / 0.9; the largest
  // distorted radius is r (1 - 0.3 r^2) there = 1.0541 * (2 / 3) = 0.7027.
  CameraIntrinsics in = bottomCalibration();
  in.distortion = {{-0.3, 0.0, 0.0, 0.0, 0.0}};
  const PinholeCamera cam(in);
  EXPECT_NEAR(cam.maxRadiusSquared(), 1.0 / 0.9, 1e-12);
  Eigen::Vector2d px(-1.0, -1.0);
  EXPECT_TRUE(cam.projectPoint(Eigen::Vector3d(1.0, 0.0, 1.0), &px));  // r^2 = 1 < 1.111
  const Eigen::Vector2d untouched = px;
  EXPECT_FALSE(cam.projectPoint(Eigen::Vector3d(1.2, 0.0, 1.0), &px));  // r^2 = 1.44
  EXPECT_EQ(px, untouched);
  EXPECT_TRUE(cam.undistortNormalized(Eigen::Vector2d(0.6, 0.0)).allFinite());
  EXPECT_FALSE(cam.undistortNormalized(Eigen::Vector2d(0.8, 0.0)).allFinite());
  const Eigen::Vector2d far_px(in.cx + 0.8 * in.fx, in.cy);
  EXPECT_FALSE(cam.pixelToRay(far_px).allFinite());
  EXPECT_FALSE(cam.undistortPixel(far_px).allFinite());
}

TEST(PinholeCamera, ProjectRefusalsAndContains)
{
  const PinholeCamera cam(bottomCalibration());
  Eigen::Vector2d px(5.0, 6.0);
  EXPECT_FALSE(cam.projectPoint(Eigen::Vector3d(0.1, 0.1, 0.0), &px));
  EXPECT_FALSE(cam.projectPoint(Eigen::Vector3d(0.1, 0.1, -1.0), &px));
  EXPECT_FALSE(cam.projectPoint(Eigen::Vector3d(kNaN, 0.1, 1.0), &px));
  EXPECT_EQ(px, Eigen::Vector2d(5.0, 6.0));
  EXPECT_FALSE(cam.pixelToRay(Eigen::Vector2d(kNaN, 3.0)).allFinite());
  EXPECT_TRUE(cam.contains(Eigen::Vector2d(-0.5, -0.5)));
  EXPECT_TRUE(cam.contains(Eigen::Vector2d(639.5, 359.5)));
  EXPECT_FALSE(cam.contains(Eigen::Vector2d(-0.51, 10.0)));
  EXPECT_FALSE(cam.contains(Eigen::Vector2d(10.0, 359.51)));
  EXPECT_FALSE(cam.contains(Eigen::Vector2d(kNaN, 10.0)));
}

TEST(PinholeCamera, UndistortPixelKeepsTheRay)
{
  const PinholeCamera cam(frontCalibration());
  const PinholeCamera ideal(
      []
      {
        CameraIntrinsics in = frontCalibration();
        in.distortion = {{0.0, 0.0, 0.0, 0.0, 0.0}};
        return in;
      }());
  const Eigen::Vector2d px(12.0, 300.0);
  const Eigen::Vector3d ray = cam.pixelToRay(px);
  const Eigen::Vector3d ray_ideal = ideal.pixelToRay(cam.undistortPixel(px));
  EXPECT_NEAR((ray - ray_ideal).norm(), 0.0, 1e-12);
}

TEST(Rotation, RpyAxesFollowRep103)
{
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  // Yaw +90 deg turns the nose (x) to the left (y).
  EXPECT_NEAR((rotationFromRpy(0, 0, deg(90)) * x - y).norm(), 0.0, 1e-15);
  // Pitch +90 deg turns the nose down: Ry(90) x = -z.
  EXPECT_NEAR((rotationFromRpy(0, deg(90), 0) * x + z).norm(), 0.0, 1e-15);
  // Roll +90 deg lifts the left side: Rx(90) y = z.
  EXPECT_NEAR((rotationFromRpy(deg(90), 0, 0) * y - z).norm(), 0.0, 1e-15);
  // Order R = Rz Ry Rx: roll 90 then pitch 90 takes y -> z (Rx) -> x (Ry). The other order
  // (Rx Ry) would give y -> y -> z.
  EXPECT_NEAR((rotationFromRpy(deg(90), deg(90), 0) * y - x).norm(), 0.0, 1e-15);
  const Eigen::Matrix3d R = rotationFromRpy(0.3, -0.2, 2.5);
  EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
}

TEST(Mount, BottomCameraMatchesFramesYaml)
{
  const YAML::Node frames = YAML::LoadFile(VISUAL_MAP_FRAMES_YAML)["frames"]["bottom_camera"];
  ASSERT_TRUE(frames["xyz"].IsSequence());
  ASSERT_TRUE(frames["xyzw"].IsSequence());
  const Eigen::Quaterniond q(frames["xyzw"][3].as<double>(), frames["xyzw"][0].as<double>(),
                             frames["xyzw"][1].as<double>(), frames["xyzw"][2].as<double>());
  const Eigen::Vector3d t(frames["xyz"][0].as<double>(), frames["xyz"][1].as<double>(), frames["xyz"][2].as<double>());
  const Eigen::Isometry3d T = defaultBottomCameraMount();
  EXPECT_NEAR((T.linear() - q.normalized().toRotationMatrix()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((T.translation() - t).norm(), 0.0, 1e-12);
  EXPECT_NEAR((T.translation() - Eigen::Vector3d(0.0, 0.0, -0.03)).norm(), 0.0, 1e-15);
  // x_cam = -y_base, y_cam = -x_base, z_cam = -z_base.
  EXPECT_NEAR((T.linear().col(0) + Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((T.linear().col(1) + Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((T.linear().col(2) + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
}

TEST(Mount, CameraPoseInWorld)
{
  const Eigen::Isometry3d mount = defaultBottomCameraMount();
  // Level drone at (1, 2, 0.8): the camera sits 0.03 m lower and looks straight down.
  const Eigen::Isometry3d T = cameraPoseInWorld(0, 0, 0, Eigen::Vector3d(1.0, 2.0, 0.8), mount);
  EXPECT_NEAR((T.translation() - Eigen::Vector3d(1.0, 2.0, 0.77)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((T.linear().col(2) + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
  // Yawed 90 deg, the image top (-y_cam) points along the nose = world +y.
  const Eigen::Isometry3d T_yaw = cameraPoseInWorld(0, 0, deg(90), Eigen::Vector3d::Zero(), mount);
  EXPECT_NEAR((T_yaw.linear() * -Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-15);
  // Pitched by theta, the lens centre moves with the body: p + Ry(theta) (0, 0, -0.03)
  // = p - 0.03 (sin theta, 0, cos theta).
  const double theta = deg(12.0);
  const Eigen::Isometry3d T_pitch = cameraPoseInWorld(0, theta, 0, Eigen::Vector3d(0.0, 0.0, 1.0), mount);
  const Eigen::Vector3d expected(-0.03 * std::sin(theta), 0.0, 1.0 - 0.03 * std::cos(theta));
  EXPECT_NEAR((T_pitch.translation() - expected).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace visual_map
