// Benchmark of the camera / floor geometry as the simulator's renderer and the maps use it:
// per-pixel rays of a 640x360 distorted camera computed once, then intersected with the floor
// for every frame. Prints a table and writes DIR/floor_geometry.json (ardrone_common's bench report).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "ardrone_common/bench_report.h"
#include "sample_calibrations.h"  // test/unit: the sample AR.Drone 2 calibrations
#include "visual_map/floor_geometry.h"

namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

visual_map::PinholeCamera bottomCamera()
{
  return visual_map::PinholeCamera(visual_map::test::bottomCalibration());
}

Eigen::Isometry3d poseOfFrame(int i)
{
  const double t = 0.05 * i;
  return visual_map::cameraPoseInWorld(0.1 * std::sin(t), 0.1 * std::cos(1.3 * t), t,
                                       Eigen::Vector3d(std::sin(t), std::cos(t), 0.8 + 0.1 * std::sin(2 * t)),
                                       visual_map::defaultBottomCameraMount());
}
}  // namespace

int main(int argc, char** argv)
{
  ardrone_common::BenchArgs args("visual_map camera/floor geometry on a 640x360 distorted bottom camera.");
  if (!args.parse(argc, argv))
  {
    return 2;
  }

  const visual_map::PinholeCamera cam = bottomCamera();
  const int w = cam.intrinsics().width_px;
  const int h = cam.intrinsics().height_px;
  const int n_px = w * h;
  double checksum = 0.0;

  std::vector<Eigen::Vector3d> rays(n_px);
  auto t0 = Clock::now();
  for (int v = 0; v < h; ++v)
  {
    for (int u = 0; u < w; ++u)
    {
      rays[v * w + u] = cam.pixelToRay(Eigen::Vector2d(u, v));
    }
  }
  const double ray_ns = 1e9 * secondsSince(t0) / n_px;

  const int frames = 60;
  int hits = 0;
  t0 = Clock::now();
  for (int f = 0; f < frames; ++f)
  {
    const Eigen::Isometry3d T = poseOfFrame(f);
    for (const Eigen::Vector3d& ray : rays)
    {
      const visual_map::FloorHit hit = visual_map::intersectFloor(T, ray);
      hits += hit.ok() ? 1 : 0;
      checksum += hit.p_world_m.x();
    }
  }
  const double intersect_s = secondsSince(t0);
  const double intersect_ns = 1e9 * intersect_s / (static_cast<double>(frames) * n_px);
  const double frame_ms = 1e3 * intersect_s / frames;

  const Eigen::Isometry3d T0 = poseOfFrame(0);
  std::vector<Eigen::Vector2d> floor_points;
  floor_points.reserve(n_px);
  double max_round_trip_px = 0.0;
  for (int i = 0; i < n_px; ++i)
  {
    const visual_map::FloorHit hit = visual_map::intersectFloor(T0, rays[i]);
    Eigen::Vector2d px;
    if (hit.ok() && visual_map::floorToPixel(cam, T0, hit.p_world_m, &px))
    {
      floor_points.push_back(hit.p_world_m);
      max_round_trip_px = std::max(max_round_trip_px, (px - Eigen::Vector2d(i % w, i / w)).norm());
    }
  }
  t0 = Clock::now();
  for (const Eigen::Vector2d& p : floor_points)
  {
    Eigen::Vector2d px;
    visual_map::floorToPixel(cam, T0, p, &px);
    checksum += px.x();
  }
  const double project_ns = 1e9 * secondsSince(t0) / static_cast<double>(floor_points.size());

  visual_map::Canvas canvas;
  canvas.origin_m = Eigen::Vector2d(-10.0, -10.0);
  canvas.width_px = 4096;
  canvas.height_px = 4096;
  const int homographies = 2000;
  int homography_ok = 0;
  t0 = Clock::now();
  for (int i = 0; i < homographies; ++i)
  {
    Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
    homography_ok += visual_map::frameToCanvasHomography(cam, poseOfFrame(i), canvas, &H) ? 1 : 0;
    checksum += H(0, 0);
  }
  const double homography_us = 1e6 * secondsSince(t0) / homographies;

  ardrone_common::BenchReport report(
      "floor_geometry",
      "visual_map camera/floor geometry on a 640x360 plumb_bob bottom camera: per-pixel undistorted rays, ray-floor "
      "intersection (eq. 5), floor-to-pixel projection, frame-to-canvas homography (eq. 8); one thread");
  report.add("pixel_to_ray_ns", ray_ns, "ns");
  report.add("intersect_floor_ns", intersect_ns, "ns");
  report.add("frame_640x360_intersect_ms", frame_ms, "ms");
  report.add("frames_per_s_640x360", 1e3 / frame_ms, "frames/s");
  report.add("floor_to_pixel_ns", project_ns, "ns");
  report.add("homography_us", homography_us, "us");
  report.add("round_trip_max_error_px", max_round_trip_px, "px");
  report.add("floor_hit_fraction", static_cast<double>(hits) / (static_cast<double>(frames) * n_px), "");
  report.add("homography_ok_fraction", static_cast<double>(homography_ok) / homographies, "");
  std::printf("(checksum %g)\n", checksum);
  return ardrone_common::finishBench(report, args);
}
