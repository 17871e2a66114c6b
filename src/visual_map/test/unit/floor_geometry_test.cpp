#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sample_calibrations.h"
#include "visual_map/floor_geometry.h"

namespace visual_map
{
namespace
{
using test::bottomCalibration;
using test::deg;
using test::frontCalibration;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string sci(double x)
{
  std::ostringstream os;
  os << std::scientific << std::setprecision(2) << x;
  return os.str();
}

// The bottom mount without its 3 cm lever arm, so that hand derivations start at the lens.
Eigen::Isometry3d lensAtBaseMount()
{
  Eigen::Isometry3d T = defaultBottomCameraMount();
  T.translation().setZero();
  return T;
}

Eigen::Isometry3d cameraAt(const Eigen::Vector3d& p_world_m, const Eigen::Matrix3d& R_world_camera)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_world_camera;
  T.translation() = p_world_m;
  return T;
}

// 64 deg horizontal FOV, 640 x 360: half-widths on the floor per metre of height.
const double kTanHalfH = std::tan(deg(32.0));
const double kTanHalfV = std::tan(deg(32.0)) * 360.0 / 640.0;

TEST(FloorGeometry, StatusNames)
{
  EXPECT_STREQ(toString(FloorHitStatus::kOk), "ok");
  EXPECT_NE(std::string(toString(FloorHitStatus::kParallel)).find("parallel"), std::string::npos);
  EXPECT_NE(std::string(toString(FloorHitStatus::kAboveHorizon)).find("horizon"), std::string::npos);
  EXPECT_NE(std::string(toString(FloorHitStatus::kCameraBelowFloor)).find("below"), std::string::npos);
  EXPECT_NE(std::string(toString(FloorHitStatus::kInvalidInput)).find("non-finite"), std::string::npos);
}

TEST(FloorGeometry, StraightDownFootprintIsTwoTan32Wide)
{
  // Drone level at 1.03 m: the lens is 0.03 m lower, at 1.000 m. With the default mount the
  // image top is the nose (+x) and image right the drone's right (-y), so the corners are
  // TL (+v, +h), TR (+v, -h), BR (-v, -h), BL (-v, +h) with h = tan 32 deg, v = h * 360 / 640.
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(640, 360, deg(64.0));
  const Eigen::Isometry3d T = cameraPoseInWorld(0, 0, 0, Eigen::Vector3d(0.0, 0.0, 1.03), defaultBottomCameraMount());
  const Footprint fp = frameFootprint(cam, T);
  ASSERT_TRUE(fp.ok());
  const double tol = 1e-12;  // m
  EXPECT_NEAR((fp.corners_world_m[0] - fp.corners_world_m[1]).norm(), 2.0 * std::tan(deg(32.0)), tol);
  EXPECT_NEAR((fp.corners_world_m[0] - Eigen::Vector2d(kTanHalfV, kTanHalfH)).norm(), 0.0, tol);
  EXPECT_NEAR((fp.corners_world_m[1] - Eigen::Vector2d(kTanHalfV, -kTanHalfH)).norm(), 0.0, tol);
  EXPECT_NEAR((fp.corners_world_m[2] - Eigen::Vector2d(-kTanHalfV, -kTanHalfH)).norm(), 0.0, tol);
  EXPECT_NEAR((fp.corners_world_m[3] - Eigen::Vector2d(-kTanHalfV, kTanHalfH)).norm(), 0.0, tol);
  const FloorHit centre = pixelToFloor(cam, T, Eigen::Vector2d(319.5, 179.5));
  ASSERT_TRUE(centre.ok());
  EXPECT_NEAR(centre.p_world_m.norm(), 0.0, tol);
  EXPECT_NEAR(centre.range_m, 1.0, tol);
  // A raised floor (z = 0.25) shrinks the footprint to 0.75 of its width.
  const Footprint raised = frameFootprint(cam, T, 0.25);
  ASSERT_TRUE(raised.ok());
  EXPECT_NEAR((raised.corners_world_m[0] - raised.corners_world_m[1]).norm(), 1.5 * kTanHalfH, tol);
}

TEST(FloorGeometry, PitchMovesTheViewBackwards)
{
  // Pitch +theta (REP-103: nose down) turns the downward camera axis -z_base into
  // Ry(theta) (0, 0, -1) = (-sin theta, 0, -cos theta): the centre ray hits h tan(theta) behind
  // the drone at range h / cos(theta). The image-top ray leans forward by phi = atan(v) in the
  // body; pitched it leans by phi - theta, so it hits x = h tan(phi - theta); the image-bottom
  // ray hits x = -h tan(phi + theta).
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(640, 360, deg(64.0));
  const double h = 0.8;
  const double theta = deg(10.0);
  const double phi = std::atan(kTanHalfV);
  const Eigen::Vector3d p(2.0, -1.0, h);
  const Eigen::Isometry3d T = cameraPoseInWorld(0, theta, 0, p, lensAtBaseMount());
  const FloorHit centre = pixelToFloor(cam, T, Eigen::Vector2d(319.5, 179.5));
  ASSERT_TRUE(centre.ok());
  EXPECT_NEAR((centre.p_world_m - Eigen::Vector2d(2.0 - h * std::tan(theta), -1.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(centre.range_m, h / std::cos(theta), 1e-12);
  const FloorHit top = pixelToFloor(cam, T, Eigen::Vector2d(319.5, -0.5));
  ASSERT_TRUE(top.ok());
  EXPECT_NEAR(top.p_world_m.x(), 2.0 + h * std::tan(phi - theta), 1e-12);
  EXPECT_NEAR(top.p_world_m.y(), -1.0, 1e-12);
  const FloorHit bottom = pixelToFloor(cam, T, Eigen::Vector2d(319.5, 359.5));
  ASSERT_TRUE(bottom.ok());
  EXPECT_NEAR(bottom.p_world_m.x(), 2.0 - h * std::tan(phi + theta), 1e-12);
}

TEST(FloorGeometry, RollMovesTheViewLeft)
{
  // Roll +psi (right side down) turns -z_base into Rx(psi) (0, 0, -1) = (0, sin psi, -cos psi):
  // the centre ray hits h tan(psi) to the left (+y). The image-right ray (drone's right, angle
  // 32 deg) leans right by 32 deg - psi: y = -h tan(32 deg - psi).
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(640, 360, deg(64.0));
  const double h = 1.5;
  const double psi = deg(7.0);
  const Eigen::Isometry3d T = cameraPoseInWorld(psi, 0, 0, Eigen::Vector3d(0.0, 0.0, h), lensAtBaseMount());
  const FloorHit centre = pixelToFloor(cam, T, Eigen::Vector2d(319.5, 179.5));
  ASSERT_TRUE(centre.ok());
  EXPECT_NEAR((centre.p_world_m - Eigen::Vector2d(0.0, h * std::tan(psi))).norm(), 0.0, 1e-12);
  const FloorHit right = pixelToFloor(cam, T, Eigen::Vector2d(639.5, 179.5));
  ASSERT_TRUE(right.ok());
  EXPECT_NEAR((right.p_world_m - Eigen::Vector2d(0.0, -h * std::tan(deg(32.0) - psi))).norm(), 0.0, 1e-12);
}

TEST(FloorGeometry, YawTurnsTheFootprint)
{
  // Yaw +90 deg, level: the nose (image top) points to +y, the drone's right (image right) to
  // +x. So the top-centre edge hits (0, h v) and the right-centre edge (h tan 32, 0).
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(640, 360, deg(64.0));
  const double h = 0.7;
  const Eigen::Vector3d p(-3.0, 4.0, h);
  const Eigen::Isometry3d T = cameraPoseInWorld(0, 0, deg(90.0), p, lensAtBaseMount());
  const FloorHit top = pixelToFloor(cam, T, Eigen::Vector2d(319.5, -0.5));
  ASSERT_TRUE(top.ok());
  EXPECT_NEAR((top.p_world_m - Eigen::Vector2d(-3.0, 4.0 + h * kTanHalfV)).norm(), 0.0, 1e-12);
  const FloorHit right = pixelToFloor(cam, T, Eigen::Vector2d(639.5, 179.5));
  ASSERT_TRUE(right.ok());
  EXPECT_NEAR((right.p_world_m - Eigen::Vector2d(-3.0 + h * kTanHalfH, 4.0)).norm(), 0.0, 1e-12);
}

TEST(FloorGeometry, CombinedAttitudeMatchesHandDerivation)
{
  // d = Rz(g) Ry(t) Rx(r) (0, 0, -1)
  //   = (-cos g sin t cos r - sin g sin r, -sin g sin t cos r + cos g sin r, -cos t cos r),
  // so the centre ray hits c + h / (cos t cos r) * d:
  //   dx = h (-cos g tan t - sin g tan r / cos t), dy = h (-sin g tan t + cos g tan r / cos t).
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(640, 360, deg(64.0));
  const double r = deg(5.0), t = deg(-8.0), g = deg(30.0), h = 1.2;
  const Eigen::Isometry3d T = cameraPoseInWorld(r, t, g, Eigen::Vector3d(0.5, 0.25, h), lensAtBaseMount());
  const FloorHit centre = pixelToFloor(cam, T, Eigen::Vector2d(319.5, 179.5));
  ASSERT_TRUE(centre.ok());
  const double dx = h * (-std::cos(g) * std::tan(t) - std::sin(g) * std::tan(r) / std::cos(t));
  const double dy = h * (-std::sin(g) * std::tan(t) + std::cos(g) * std::tan(r) / std::cos(t));
  EXPECT_NEAR((centre.p_world_m - Eigen::Vector2d(0.5 + dx, 0.25 + dy)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(centre.range_m, h / (std::cos(t) * std::cos(r)), 1e-12);
}

struct RoundTripStats
{
  int pixel_trips = 0;
  int floor_trips = 0;
  double max_pixel_err_px = 0.0;
  double max_floor_err_m = 0.0;
};

// pixel -> floor -> pixel and floor -> pixel -> floor over random poses and points.
RoundTripStats randomRoundTrips(const PinholeCamera& cam, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> tilt(deg(-15.0), deg(15.0));
  std::uniform_real_distribution<double> yaw(-EIGEN_PI, EIGEN_PI);
  std::uniform_real_distribution<double> height(0.3, 3.0);
  std::uniform_real_distribution<double> xy(-10.0, 10.0);
  std::uniform_real_distribution<double> floor_z(-0.5, 0.5);
  std::uniform_real_distribution<double> u(-0.5, cam.intrinsics().width_px - 0.5);
  std::uniform_real_distribution<double> v(-0.5, cam.intrinsics().height_px - 0.5);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);
  RoundTripStats stats;
  for (int pose = 0; pose < 200; ++pose)
  {
    const double z0 = floor_z(rng);
    const Eigen::Vector3d p(xy(rng), xy(rng), z0 + height(rng));
    const Eigen::Isometry3d T = cameraPoseInWorld(tilt(rng), tilt(rng), yaw(rng), p, defaultBottomCameraMount());
    for (int i = 0; i < 50; ++i)
    {
      const Eigen::Vector2d px(u(rng), v(rng));
      const FloorHit hit = pixelToFloor(cam, T, px, z0);
      Eigen::Vector2d px_back;
      if (hit.ok() && floorToPixel(cam, T, hit.p_world_m, &px_back, z0))
      {
        ++stats.pixel_trips;
        stats.max_pixel_err_px = std::max(stats.max_pixel_err_px, (px_back - px).norm());
      }
      const Eigen::Vector2d q(p.x() + offset(rng), p.y() + offset(rng));
      Eigen::Vector2d q_px;
      if (floorToPixel(cam, T, q, &q_px, z0) && cam.contains(q_px))
      {
        const FloorHit back = pixelToFloor(cam, T, q_px, z0);
        if (back.ok())
        {
          ++stats.floor_trips;
          stats.max_floor_err_m = std::max(stats.max_floor_err_m, (back.p_world_m - q).norm());
        }
      }
    }
  }
  ::testing::Test::RecordProperty("pixel_trips", stats.pixel_trips);
  ::testing::Test::RecordProperty("floor_trips", stats.floor_trips);
  ::testing::Test::RecordProperty("max_pixel_err_px", sci(stats.max_pixel_err_px));
  ::testing::Test::RecordProperty("max_floor_err_m", sci(stats.max_floor_err_m));
  return stats;
}

TEST(FloorGeometry, RandomRoundTripsWithoutDistortion)
{
  const RoundTripStats s = randomRoundTrips(PinholeCamera::fromHorizontalFov(176, 144, deg(64.0)), 1);
  EXPECT_EQ(s.pixel_trips, 200 * 50);
  EXPECT_GT(s.floor_trips, 2000);
  EXPECT_LT(s.max_pixel_err_px, 1e-9);
  EXPECT_LT(s.max_floor_err_m, 1e-9);
}

TEST(FloorGeometry, RandomRoundTripsBottomCalibration)
{
  const RoundTripStats s = randomRoundTrips(PinholeCamera(bottomCalibration()), 2);
  EXPECT_EQ(s.pixel_trips, 200 * 50);
  EXPECT_GT(s.floor_trips, 1000);
  EXPECT_LT(s.max_pixel_err_px, 1e-9);
  EXPECT_LT(s.max_floor_err_m, 1e-9);
}

TEST(FloorGeometry, RandomRoundTripsStrongBarrel)
{
  const RoundTripStats s = randomRoundTrips(PinholeCamera(frontCalibration()), 3);
  EXPECT_EQ(s.pixel_trips, 200 * 50);
  EXPECT_GT(s.floor_trips, 1000);
  EXPECT_LT(s.max_pixel_err_px, 1e-9);
  EXPECT_LT(s.max_floor_err_m, 1e-9);
}

TEST(FloorGeometry, IntersectRefusals)
{
  const Eigen::Isometry3d level = cameraAt(Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Matrix3d::Identity());
  // Identity rotation: camera z = world z. A horizontal ray is parallel, an upward one points
  // away from the floor, a downward one hits it.
  EXPECT_EQ(intersectFloor(level, Eigen::Vector3d(1.0, 0.0, 0.0)).status, FloorHitStatus::kParallel);
  EXPECT_EQ(intersectFloor(level, Eigen::Vector3d(1.0, 0.0, 1e-13)).status, FloorHitStatus::kParallel);
  EXPECT_EQ(intersectFloor(level, Eigen::Vector3d(0.0, 0.0, 1.0)).status, FloorHitStatus::kAboveHorizon);
  EXPECT_EQ(intersectFloor(level, Eigen::Vector3d(1.0, 0.0, 1e-6)).status, FloorHitStatus::kAboveHorizon);
  const FloorHit down = intersectFloor(level, Eigen::Vector3d(1.0, 0.0, -1.0));
  ASSERT_TRUE(down.ok());
  EXPECT_NEAR((down.p_world_m - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(down.range_m, std::sqrt(2.0), 1e-15);
  // The ray length does not matter.
  EXPECT_NEAR(intersectFloor(level, Eigen::Vector3d(7.0, 0.0, -7.0)).range_m, std::sqrt(2.0), 1e-15);

  // Camera at or below the floor, whatever the ray.
  const Eigen::Vector3d ray(0.0, 0.0, -1.0);
  EXPECT_EQ(intersectFloor(cameraAt(Eigen::Vector3d(0, 0, 0), Eigen::Matrix3d::Identity()), ray).status,
            FloorHitStatus::kCameraBelowFloor);
  EXPECT_EQ(intersectFloor(cameraAt(Eigen::Vector3d(0, 0, -1), Eigen::Matrix3d::Identity()), ray).status,
            FloorHitStatus::kCameraBelowFloor);
  EXPECT_EQ(intersectFloor(level, ray, 2.0).status, FloorHitStatus::kCameraBelowFloor);

  // Non-finite pose, ray or floor, and a zero ray.
  Eigen::Isometry3d bad_t = level;
  bad_t.translation().x() = kNaN;
  Eigen::Isometry3d bad_r = level;
  bad_r.linear()(1, 2) = kNaN;
  EXPECT_EQ(intersectFloor(bad_t, ray).status, FloorHitStatus::kInvalidInput);
  EXPECT_EQ(intersectFloor(bad_r, ray).status, FloorHitStatus::kInvalidInput);
  EXPECT_EQ(intersectFloor(level, Eigen::Vector3d(kNaN, 0.0, -1.0)).status, FloorHitStatus::kInvalidInput);
  EXPECT_EQ(intersectFloor(level, ray, kNaN).status, FloorHitStatus::kInvalidInput);
  EXPECT_EQ(intersectFloor(level, Eigen::Vector3d::Zero()).status, FloorHitStatus::kInvalidInput);
  const FloorHit refused = intersectFloor(bad_t, ray);
  EXPECT_FALSE(refused.ok());
  EXPECT_EQ(refused.p_world_m, Eigen::Vector2d::Zero());
  EXPECT_EQ(refused.range_m, 0.0);

  const PinholeCamera cam(bottomCalibration());
  const Eigen::Isometry3d T = cameraPoseInWorld(0, 0, 0, Eigen::Vector3d(0, 0, 1), defaultBottomCameraMount());
  EXPECT_EQ(pixelToFloor(cam, T, Eigen::Vector2d(kNaN, 0.0)).status, FloorHitStatus::kInvalidInput);
}

TEST(FloorGeometry, FrontCameraSeesTheHorizon)
{
  // Front camera (frames.yaml: z_cam = x_base, x_cam = -y_base, y_cam = -z_base), level drone:
  // the optical axis is horizontal (parallel), the image's upper half looks above the horizon,
  // the lower half at the floor. A point 2 m ahead on the floor of a camera 1 m up lies
  // atan(1 / 2) below the axis: v = cy + fy / 2.
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(640, 360, deg(80.0));
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.linear() = Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5).toRotationMatrix();
  const Eigen::Isometry3d T = cameraPoseInWorld(0, 0, 0, Eigen::Vector3d(0.0, 0.0, 1.0), mount);
  EXPECT_EQ(pixelToFloor(cam, T, Eigen::Vector2d(319.5, 179.5)).status, FloorHitStatus::kParallel);
  EXPECT_EQ(pixelToFloor(cam, T, Eigen::Vector2d(319.5, 10.0)).status, FloorHitStatus::kAboveHorizon);
  Eigen::Vector2d px;
  ASSERT_TRUE(floorToPixel(cam, T, Eigen::Vector2d(2.0, 0.0), &px));
  EXPECT_NEAR((px - Eigen::Vector2d(319.5, 179.5 + cam.intrinsics().fy / 2.0)).norm(), 0.0, 1e-9);
  // A floor point behind the drone is behind the camera.
  EXPECT_FALSE(floorToPixel(cam, T, Eigen::Vector2d(-2.0, 0.0), &px));
  EXPECT_EQ(frameFootprint(cam, T).status, FloorHitStatus::kAboveHorizon);
}

TEST(FloorGeometry, FloorToPixelRefusals)
{
  const PinholeCamera cam(bottomCalibration());
  const Eigen::Isometry3d T = cameraPoseInWorld(0, 0, 0, Eigen::Vector3d(0, 0, 1), defaultBottomCameraMount());
  Eigen::Vector2d px(-7.0, -7.0);
  EXPECT_FALSE(floorToPixel(cam, T, Eigen::Vector2d(kNaN, 0.0), &px));
  EXPECT_FALSE(floorToPixel(cam, T, Eigen::Vector2d(0.0, 0.0), &px, 5.0));  // camera under the floor
  EXPECT_FALSE(floorToPixel(cam, T, Eigen::Vector2d(0.0, 0.0), &px, kNaN));
  Eigen::Isometry3d bad = T;
  bad.translation().z() = kNaN;
  EXPECT_FALSE(floorToPixel(cam, bad, Eigen::Vector2d(0.0, 0.0), &px));
  // Camera above the floor but looking up: every floor point is behind it.
  const Eigen::Isometry3d up = cameraAt(Eigen::Vector3d(0, 0, 1), Eigen::Matrix3d::Identity());
  EXPECT_FALSE(floorToPixel(cam, up, Eigen::Vector2d(0.1, 0.1), &px));
  EXPECT_EQ(px, Eigen::Vector2d(-7.0, -7.0));
}

TEST(FloorGeometry, FootprintRefusedWhenTiltedPastTheHorizon)
{
  // Pitch 80 deg: the image-bottom edge leans back by 80 + 19.4 deg, past the horizontal.
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(640, 360, deg(64.0));
  const Eigen::Isometry3d T = cameraPoseInWorld(0, deg(80.0), 0, Eigen::Vector3d(0, 0, 1), defaultBottomCameraMount());
  const Footprint fp = frameFootprint(cam, T);
  EXPECT_EQ(fp.status, FloorHitStatus::kAboveHorizon);
  for (const auto& corner : fp.corners_world_m)
  {
    EXPECT_EQ(corner, Eigen::Vector2d::Zero());
  }
  Canvas canvas;
  canvas.width_px = 100;
  canvas.height_px = 100;
  Eigen::Matrix3d H = Eigen::Matrix3d::Constant(3.0);
  EXPECT_FALSE(frameToCanvasHomography(cam, T, canvas, &H));
  EXPECT_EQ(H, Eigen::Matrix3d::Constant(3.0));
  const Eigen::Isometry3d below = cameraPoseInWorld(0, 0, 0, Eigen::Vector3d(0, 0, 0.01), defaultBottomCameraMount());
  EXPECT_EQ(frameFootprint(cam, below).status, FloorHitStatus::kCameraBelowFloor);
}

TEST(FloorGeometry, HomographyRefusesAnEdgeThatBulgesPastTheHorizon)
{
  // Pincushion distortion (k1 > 0) bends the undistorted image edges outwards: the top edge's
  // midpoint looks higher than the top corners. Tilt a forward camera until the top corners are
  // just below the horizon while the midpoint is above it: the footprint exists, but the frame
  // is not fully on the floor, so no homography.
  CameraIntrinsics in;
  in.fx = in.fy = 300.0;
  in.cx = 319.5;
  in.cy = 179.5;
  in.width_px = 640;
  in.height_px = 360;
  in.distortion = {{0.3, 0.0, 0.0, 0.0, 0.0}};
  const PinholeCamera cam(in);
  const Eigen::Vector3d corner_ray = cam.pixelToRay(Eigen::Vector2d(-0.5, -0.5));
  const Eigen::Vector3d mid_ray = cam.pixelToRay(Eigen::Vector2d(319.5, -0.5));
  const double corner_up = std::atan2(-corner_ray.y(), corner_ray.z());
  const double mid_up = std::atan2(-mid_ray.y(), mid_ray.z());
  ASSERT_GT(mid_up, corner_up + deg(1.0));
  // Pitch the camera down by delta = (corner_up + mid_up) / 2 about its own x axis (horizontal):
  // that lowers every ray's elevation atan2(-y, z) by exactly delta, so the top corners end up
  // (mid_up - corner_up) / 2 below the horizon and the top-edge midpoint as much above it.
  const double delta = 0.5 * (corner_up + mid_up);
  Eigen::Matrix3d R_world_camera;
  // Camera looking along world +x, image x = world -y, image y = world -z, then pitched down.
  R_world_camera << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  R_world_camera = Eigen::AngleAxisd(delta, Eigen::Vector3d::UnitY()) * R_world_camera;
  const Eigen::Isometry3d T = cameraAt(Eigen::Vector3d(0, 0, 1), R_world_camera);
  ASSERT_TRUE(frameFootprint(cam, T).ok());
  EXPECT_EQ(pixelToFloor(cam, T, Eigen::Vector2d(319.5, -0.5)).status, FloorHitStatus::kAboveHorizon);
  Canvas canvas;
  canvas.width_px = 100;
  canvas.height_px = 100;
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  EXPECT_FALSE(frameToCanvasHomography(cam, T, canvas, &H));
  EXPECT_EQ(H, Eigen::Matrix3d::Identity());
}

TEST(Canvas, MapServerConvention)
{
  // 0.5 m/px, origin (-2, -1), 8 x 4 px: covers x in [-2, 2], y in [-1, 1].
  Canvas c;
  c.resolution_m_per_px = 0.5;
  c.origin_m = Eigen::Vector2d(-2.0, -1.0);
  c.width_px = 8;
  c.height_px = 4;
  ASSERT_NO_THROW(c.validate());
  // Top-left pixel centre: x = -2 + 0.5 * 0.5, y = -1 + (4 - 0.5) * 0.5.
  EXPECT_EQ(c.pixelToWorld(Eigen::Vector2d(0, 0)), Eigen::Vector2d(-1.75, 0.75));
  // Bottom-right pixel centre.
  EXPECT_EQ(c.pixelToWorld(Eigen::Vector2d(7, 3)), Eigen::Vector2d(1.75, -0.75));
  // The origin is the lower-left corner of the lower-left pixel (row 3, column 0).
  EXPECT_EQ(c.worldToPixel(Eigen::Vector2d(-2.0, -1.0)), Eigen::Vector2d(-0.5, 3.5));
  EXPECT_EQ(c.worldToPixel(Eigen::Vector2d(2.0, 1.0)), Eigen::Vector2d(7.5, -0.5));
  EXPECT_EQ(c.worldToPixel(Eigen::Vector2d(0.0, 0.0)), Eigen::Vector2d(3.5, 1.5));
  EXPECT_TRUE(c.contains(Eigen::Vector2d(-0.5, 3.5)));
  EXPECT_FALSE(c.contains(Eigen::Vector2d(7.6, 0.0)));
  EXPECT_FALSE(c.contains(c.worldToPixel(Eigen::Vector2d(0.0, 1.1))));

  std::mt19937 rng(4);
  std::uniform_real_distribution<double> w(-50.0, 50.0);
  double max_err = 0.0;
  double max_matrix_err = 0.0;
  const Eigen::Matrix3d A = c.worldToPixelMatrix();
  for (int i = 0; i < 1000; ++i)
  {
    const Eigen::Vector2d p(w(rng), w(rng));
    max_err = std::max(max_err, (c.pixelToWorld(c.worldToPixel(p)) - p).norm());
    max_matrix_err = std::max(max_matrix_err, ((A * p.homogeneous()).hnormalized() - c.worldToPixel(p)).norm());
  }
  EXPECT_LT(max_err, 1e-12);
  EXPECT_LT(max_matrix_err, 1e-12);
}

TEST(Canvas, PaperResolutionAndValidation)
{
  Canvas c;
  EXPECT_DOUBLE_EQ(c.resolution_m_per_px, 0.004883);
  // The default canvas has no size yet.
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.width_px = 10;
  c.height_px = 10;
  EXPECT_NO_THROW(c.validate());
  auto message = [](Canvas bad)
  {
    try
    {
      bad.validate();
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  Canvas bad = c;
  bad.resolution_m_per_px = 0.0;
  EXPECT_NE(message(bad).find("resolution_m_per_px"), std::string::npos);
  bad.resolution_m_per_px = kNaN;
  EXPECT_NE(message(bad).find("resolution_m_per_px"), std::string::npos);
  bad = c;
  bad.origin_m.y() = kNaN;
  EXPECT_NE(message(bad).find("origin_m.y"), std::string::npos);
  bad = c;
  bad.width_px = 0;
  EXPECT_NE(message(bad).find("width_px"), std::string::npos);
  bad = c;
  bad.height_px = -4;
  EXPECT_NE(message(bad).find("height_px"), std::string::npos);
  // A homography onto an invalid canvas is refused loudly.
  bad = c;
  bad.resolution_m_per_px = 0.0;
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(176, 144, deg(64.0));
  const Eigen::Isometry3d T = cameraPoseInWorld(0, 0, 0, Eigen::Vector3d(0, 0, 1), defaultBottomCameraMount());
  Eigen::Matrix3d H;
  EXPECT_THROW(frameToCanvasHomography(cam, T, bad, &H), std::invalid_argument);
}

TEST(Grid, RoundsHalvesUp)
{
  Grid g;
  EXPECT_DOUBLE_EQ(g.cell_size_m, 0.1);
  EXPECT_EQ(g.worldToCell(Eigen::Vector2d(0.04, -0.04)), Eigen::Vector2i(0, 0));
  EXPECT_EQ(g.worldToCell(Eigen::Vector2d(0.06, -0.06)), Eigen::Vector2i(1, -1));
  EXPECT_EQ(g.worldToCell(Eigen::Vector2d(-7.26, 3.449)), Eigen::Vector2i(-73, 34));
  // Exactly representable half cells with 0.25 m cells: +0.125 -> 1, -0.125 -> 0,
  // 0.375 -> 2, -0.375 -> -1; cell i covers [(i - 0.5) c, (i + 0.5) c).
  g.cell_size_m = 0.25;
  EXPECT_EQ(g.worldToCell(Eigen::Vector2d(0.125, -0.125)), Eigen::Vector2i(1, 0));
  EXPECT_EQ(g.worldToCell(Eigen::Vector2d(0.375, -0.375)), Eigen::Vector2i(2, -1));
  EXPECT_EQ(g.worldToCell(Eigen::Vector2d(0.124999, -0.125001)), Eigen::Vector2i(0, -1));
  EXPECT_EQ(g.cellCentre(Eigen::Vector2i(3, -2)), Eigen::Vector2d(0.75, -0.5));
  g.cell_size_m = 0.1;
  int mismatches = 0;
  for (int i = -50; i <= 50; ++i)
  {
    for (int j = -50; j <= 50; j += 7)
    {
      mismatches += g.worldToCell(g.cellCentre(Eigen::Vector2i(i, j))) == Eigen::Vector2i(i, j) ? 0 : 1;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(Grid, RefusesUnrepresentablePoints)
{
  Grid g;
  Eigen::Vector2i cell(4, 5);
  EXPECT_FALSE(g.tryWorldToCell(Eigen::Vector2d(kNaN, 0.0), &cell));
  EXPECT_FALSE(g.tryWorldToCell(Eigen::Vector2d(0.0, 1e12), &cell));
  EXPECT_EQ(cell, Eigen::Vector2i(4, 5));
  EXPECT_THROW(g.worldToCell(Eigen::Vector2d(kNaN, 0.0)), std::out_of_range);
  EXPECT_TRUE(g.tryWorldToCell(Eigen::Vector2d(0.31, 0.0), &cell));
  EXPECT_EQ(cell, Eigen::Vector2i(3, 0));
  EXPECT_NO_THROW(g.validate());
  g.cell_size_m = 0.0;
  EXPECT_THROW(g.validate(), std::invalid_argument);
  g.cell_size_m = -0.1;
  EXPECT_THROW(g.validate(), std::invalid_argument);
  g.cell_size_m = kNaN;
  try
  {
    g.validate();
    ADD_FAILURE() << "NaN cell size accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("cell_size_m"), std::string::npos);
  }
}

// Every frame pixel: H * undistorted pixel must land where pixelToFloor + worldToPixel puts it.
double maxHomographyError(const PinholeCamera& cam, const Eigen::Isometry3d& T, const Canvas& canvas, double floor_z,
                          int* checked)
{
  Eigen::Matrix3d H;
  if (!frameToCanvasHomography(cam, T, canvas, &H, floor_z))
  {
    return std::numeric_limits<double>::infinity();
  }
  double max_err = 0.0;
  for (int v = 0; v < cam.intrinsics().height_px; ++v)
  {
    for (int u = 0; u < cam.intrinsics().width_px; ++u)
    {
      const Eigen::Vector2d px(u, v);
      const FloorHit hit = pixelToFloor(cam, T, px, floor_z);
      if (!hit.ok())
      {
        return std::numeric_limits<double>::infinity();
      }
      const Eigen::Vector2d expected = canvas.worldToPixel(hit.p_world_m);
      const Eigen::Vector2d mapped = (H * cam.undistortPixel(px).homogeneous()).hnormalized();
      max_err = std::max(max_err, (mapped - expected).norm());
      ++*checked;
    }
  }
  return max_err;
}

TEST(Homography, MatchesPerPixelProjection)
{
  Canvas canvas;
  canvas.origin_m = Eigen::Vector2d(-15.0, -15.0);
  canvas.width_px = 6144;
  canvas.height_px = 6144;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> tilt(deg(-15.0), deg(15.0));
  std::uniform_real_distribution<double> yaw(-EIGEN_PI, EIGEN_PI);
  std::uniform_real_distribution<double> xy(-8.0, 8.0);
  std::uniform_real_distribution<double> height(0.4, 2.5);
  CameraIntrinsics small = bottomCalibration();
  small.width_px = 176;
  small.height_px = 144;
  small.fx = small.fy = 190.0;
  small.cx = 87.5;
  small.cy = 71.5;
  const std::vector<PinholeCamera> cameras = {PinholeCamera::fromHorizontalFov(176, 144, deg(64.0)),
                                              PinholeCamera(small)};
  for (const PinholeCamera& cam : cameras)
  {
    double worst = 0.0;
    int checked = 0;
    for (int pose = 0; pose < 6; ++pose)
    {
      const double floor_z = 0.1 * pose - 0.2;
      const Eigen::Vector3d p(xy(rng), xy(rng), floor_z + height(rng));
      const Eigen::Isometry3d T = cameraPoseInWorld(tilt(rng), tilt(rng), yaw(rng), p, defaultBottomCameraMount());
      worst = std::max(worst, maxHomographyError(cam, T, canvas, floor_z, &checked));
    }
    EXPECT_EQ(checked, 6 * 176 * 144);
    EXPECT_LT(worst, 1e-6);
  }
}

TEST(Homography, StraightDownIsAScaledFlip)
{
  // Level camera 1 m up at the world origin, yaw 0, no distortion, square pixels f: a frame
  // pixel (u, v) sees the floor at x = -(v - cy) / f, y = -(u - cx) / f (image top = +x, image
  // right = -y). On a canvas of resolution r with the origin at (-W r / 2, -H r / 2), that is
  // canvas u_c = (W - 1) / 2 - (v - cy) / (f r), v_c = (H - 1) / 2 + (u - cx) / (f r).
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(176, 144, deg(64.0));
  const double f = cam.intrinsics().fx;
  Canvas canvas;
  canvas.resolution_m_per_px = 0.01;
  canvas.width_px = 400;
  canvas.height_px = 300;
  canvas.origin_m = Eigen::Vector2d(-2.0, -1.5);
  const Eigen::Isometry3d T = cameraPoseInWorld(0, 0, 0, Eigen::Vector3d(0, 0, 1.03), defaultBottomCameraMount());
  Eigen::Matrix3d H;
  ASSERT_TRUE(frameToCanvasHomography(cam, T, canvas, &H));
  const double s = 1.0 / (f * 0.01);
  Eigen::Matrix3d expected;
  expected << 0.0, -s, 199.5 + s * 71.5, s, 0.0, 149.5 - s * 87.5, 0.0, 0.0, 1.0;
  EXPECT_NEAR((H - expected).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace visual_map
