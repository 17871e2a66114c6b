// Floor renderer: checkerboard corners at known world points land on the pixel projected by hand
// (pinhole K [R|t], eq. 4) within 0.5 px, with and without distortion; the front camera sees
// the sky colour above the horizon; boxes are drawn over the floor.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "ardrone_sim/camera.h"
#include "ardrone_sim/mounts.h"
#include "ardrone_sim/renderer.h"
#include "ardrone_sim/world.h"

namespace ardrone_sim
{
namespace
{
constexpr double kDeg = M_PI / 180.0;

std::shared_ptr<World> checkerWorld(bool with_box)
{
  World w = loadWorld(std::string(ARDRONE_SIM_TEST_DATA_DIR) + "/checker_world.yaml");
  if (!with_box)
  {
    w.obstacles.clear();
  }
  return std::make_shared<World>(w);
}

// T_world_camera built by hand: R_world_base = Rz(yaw) Ry(pitch) Rx(roll), then the mount.
Eigen::Isometry3d cameraPose(const Eigen::Vector3d& p, double roll, double pitch, double yaw,
                             const Eigen::Isometry3d& mount)
{
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  T_world_base.translation() = p;
  return T_world_base * mount;
}

// Hand-derived plumb_bob projection of a world point (OpenCV / ROS model).
bool project(const visual_map::CameraIntrinsics& in, const Eigen::Isometry3d& T_world_camera,
             const Eigen::Vector3d& p_world, Eigen::Vector2d* px)
{
  const Eigen::Vector3d p = T_world_camera.inverse() * p_world;
  if (p.z() <= 0.0)
  {
    return false;
  }
  const double x = p.x() / p.z();
  const double y = p.y() / p.z();
  const double r2 = x * x + y * y;
  const auto& d = in.distortion;
  const double radial = 1.0 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  const double xd = x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y;
  *px = Eigen::Vector2d(in.fx * xd + in.cx, in.fy * yd + in.cy);
  return true;
}

// Renders the checkerboard and compares every square corner in the image (away from the border)
// with its analytic pixel; returns the number of corners checked.
int checkCorners(const visual_map::PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera, double tolerance_px)
{
  FloorRenderer renderer(checkerWorld(false), RenderParams());
  cv::Mat rgb;
  renderer.render(camera, T_world_camera, &rgb);
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  const visual_map::CameraIntrinsics& in = camera.intrinsics();
  int checked = 0;
  for (int i = -14; i <= 14; ++i)
  {
    for (int j = -14; j <= 14; ++j)
    {
      Eigen::Vector2d expected;
      if (!project(in, T_world_camera, Eigen::Vector3d(0.1 * i, 0.1 * j, 0.0), &expected))
      {
        continue;
      }
      const double margin = 12.0;
      if (expected.x() < margin || expected.y() < margin || expected.x() > in.width_px - 1 - margin ||
          expected.y() > in.height_px - 1 - margin)
      {
        continue;
      }
      // Start the refinement away from the answer, so that it has to find the corner.
      std::vector<cv::Point2f> corner = {
          cv::Point2f(static_cast<float>(expected.x() + 1.3), static_cast<float>(expected.y() - 1.1))};
      cv::cornerSubPix(gray, corner, cv::Size(5, 5), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
      const double err = std::hypot(corner[0].x - expected.x(), corner[0].y - expected.y());
      EXPECT_LT(err, tolerance_px) << "corner (" << 0.1 * i << ", " << 0.1 * j << ") expected at (" << expected.x()
                                   << ", " << expected.y() << "), found (" << corner[0].x << ", " << corner[0].y << ")";
      ++checked;
    }
  }
  return checked;
}

TEST(Renderer, CheckerCornersLandOnTheAnalyticPixel)
{
  const Eigen::Isometry3d mount = SensorMounts::defaults().T_base_bottom_camera;
  const visual_map::PinholeCamera cam = visual_map::PinholeCamera::fromHorizontalFov(320, 240, 64.0 * kDeg);
  EXPECT_GT(checkCorners(cam, cameraPose(Eigen::Vector3d(0.0, 0.0, 0.8), 0.0, 0.0, 0.0, mount), 0.5), 50);
  EXPECT_GT(checkCorners(cam, cameraPose(Eigen::Vector3d(0.13, -0.07, 1.1), 0.05, -0.08, 0.4, mount), 0.5), 50);
  EXPECT_GT(checkCorners(cam, cameraPose(Eigen::Vector3d(-0.31, 0.22, 0.65), -0.12, 0.1, -2.2, mount), 0.5), 30);
  const visual_map::PinholeCamera ar1 = visual_map::PinholeCamera::fromHorizontalFov(176, 144, 64.0 * kDeg);
  EXPECT_GT(checkCorners(ar1, cameraPose(Eigen::Vector3d(0.05, 0.02, 0.9), 0.03, 0.02, 1.0, mount), 0.5), 20);
}

// With distortion the floor is a remap of per-pixel rays (pixelToRay): the corners follow the
// plumb_bob model.
TEST(Renderer, DistortedCameraFollowsPlumbBob)
{
  visual_map::CameraIntrinsics in;
  in.width_px = 320;
  in.height_px = 240;
  in.fx = 260.0;
  in.fy = 262.0;
  in.cx = 161.3;
  in.cy = 118.2;
  in.distortion = {{-0.12, 0.03, 0.001, -0.0015, 0.0}};
  const visual_map::PinholeCamera cam(in);
  const Eigen::Isometry3d mount = SensorMounts::defaults().T_base_bottom_camera;
  EXPECT_GT(checkCorners(cam, cameraPose(Eigen::Vector3d(0.02, 0.04, 0.9), 0.04, -0.03, 0.25, mount), 0.5), 50);
}

// Level front camera 1 m up: the principal row is the horizon; sky above, floor below.
TEST(Renderer, FrontCameraSeesSkyAboveTheHorizon)
{
  RenderParams params;
  FloorRenderer renderer(checkerWorld(false), params);
  const visual_map::PinholeCamera cam = resolveCamera(CameraId::kFront, 2, CameraSetup());
  EXPECT_EQ(cam.intrinsics().width_px, 640);
  EXPECT_EQ(cam.intrinsics().height_px, 360);
  // At x = -1.2 the bottom row (27 deg down) meets the floor 2 m ahead, on the checkerboard.
  const Eigen::Isometry3d T =
      cameraPose(Eigen::Vector3d(-1.2, 0.0, 1.0), 0.0, 0.0, 0.0, SensorMounts::defaults().T_base_front_camera);
  cv::Mat rgb;
  renderer.render(cam, T, &rgb);
  const int cy = static_cast<int>(cam.intrinsics().cy);
  const cv::Vec3b sky = rgb.at<cv::Vec3b>(cy - 20, 320);
  EXPECT_EQ(sky, cv::Vec3b(params.sky_rgb[0], params.sky_rgb[1], params.sky_rgb[2]));
  EXPECT_EQ(rgb.at<cv::Vec3b>(5, 5), sky);
  const cv::Vec3b floor = rgb.at<cv::Vec3b>(350, 320);
  EXPECT_NE(floor, sky);
  // The near floor 1 m down at the bottom row is the checkerboard: black or white squares.
  EXPECT_TRUE(floor[0] < 60 || floor[0] > 200) << static_cast<int>(floor[0]);
  // Pitched nose down by 10 deg the horizon moves up by fy tan(10 deg).
  const Eigen::Isometry3d down =
      cameraPose(Eigen::Vector3d(-1.2, 0.0, 1.0), 0.0, 10.0 * kDeg, 0.0, SensorMounts::defaults().T_base_front_camera);
  renderer.render(cam, down, &rgb);
  const double horizon = cam.intrinsics().cy - cam.intrinsics().fy * std::tan(10.0 * kDeg);
  ASSERT_GT(horizon, 10.0);
  EXPECT_EQ(rgb.at<cv::Vec3b>(static_cast<int>(horizon) - 3, 100), sky);
  EXPECT_NE(rgb.at<cv::Vec3b>(static_cast<int>(horizon) + 3, 100), sky);
}

TEST(Renderer, BoxesAreDrawnOverTheFloor)
{
  RenderParams params;
  FloorRenderer renderer(checkerWorld(true), params);
  const visual_map::PinholeCamera cam = resolveCamera(CameraId::kBottom, 2, CameraSetup());
  EXPECT_EQ(cam.intrinsics().width_px, 320);
  EXPECT_NEAR(2.0 * std::atan(0.5 * cam.intrinsics().width_px / cam.intrinsics().fx), 64.0 * kDeg, 1e-9);
  const Eigen::Isometry3d mount = SensorMounts::defaults().T_base_bottom_camera;
  cv::Mat rgb;
  // Straight above the box top (0.3 m high, centred at (0.8, 0)), 1 m up.
  renderer.render(cam, cameraPose(Eigen::Vector3d(0.8, 0.0, 1.0), 0.0, 0.0, 0.0, mount), &rgb);
  EXPECT_EQ(rgb.at<cv::Vec3b>(120, 160), cv::Vec3b(params.box_rgb[0], params.box_rgb[1], params.box_rgb[2]));
  // The box top (0.4 x 0.6 m at 0.67 m from the camera) covers its projection exactly: its edge
  // along x (world) is image y; 0.2 m ahead of the centre -> fy * 0.2 / 0.67 px up.
  const double fy = cam.intrinsics().fy;
  const int edge = static_cast<int>(std::lround(cam.intrinsics().cy - fy * 0.2 / (0.97 - 0.3)));
  EXPECT_EQ(rgb.at<cv::Vec3b>(edge + 3, 160)[0], params.box_rgb[0]);
  EXPECT_NE(rgb.at<cv::Vec3b>(edge - 3, 160)[0], params.box_rgb[0]);
  // Beside the box, the floor.
  renderer.render(cam, cameraPose(Eigen::Vector3d(-0.8, 0.0, 1.0), 0.0, 0.0, 0.0, mount), &rgb);
  EXPECT_NE(rgb.at<cv::Vec3b>(120, 160), cv::Vec3b(params.box_rgb[0], params.box_rgb[1], params.box_rgb[2]));
}

TEST(Renderer, TexturePixelFollowsTheCanvasConvention)
{
  const std::shared_ptr<World> w = checkerWorld(false);
  FloorRenderer renderer(w, RenderParams());
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-1.2, 0.7), Eigen::Vector2d(1.4, -1.3)})
  {
    EXPECT_NEAR((renderer.texturePixel(p) - w->floor.canvas.worldToPixel(p)).norm(), 0.0, 1e-9);
  }
}

TEST(Renderer, InvalidPosesGiveADarkImage)
{
  FloorRenderer renderer(checkerWorld(false), RenderParams());
  const visual_map::PinholeCamera cam = resolveCamera(CameraId::kBottom, 1, CameraSetup());
  EXPECT_EQ(cam.intrinsics().width_px, 176);
  EXPECT_EQ(cam.intrinsics().height_px, 144);
  cv::Mat rgb;
  Eigen::Isometry3d below = Eigen::Isometry3d::Identity();
  below.translation() = Eigen::Vector3d(0, 0, -0.1);
  renderer.render(cam, below, &rgb);
  EXPECT_EQ(cv::countNonZero(rgb.reshape(1)), 0);
  Eigen::Isometry3d nan_pose = Eigen::Isometry3d::Identity();
  nan_pose.translation() = Eigen::Vector3d(std::nan(""), 0, 1);
  renderer.render(cam, nan_pose, &rgb);
  EXPECT_EQ(cv::countNonZero(rgb.reshape(1)), 0);
}

}  // namespace
}  // namespace ardrone_sim
