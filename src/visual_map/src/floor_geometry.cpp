#include "visual_map/floor_geometry.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace visual_map
{
namespace
{
// Points tested along each image edge, besides the corners, before a homography is accepted.
constexpr int kEdgeSamples = 8;

std::string describe(const char* who, const char* name, double value, const char* requirement)
{
  std::ostringstream os;
  os << who << ": " << name << " = " << value << " " << requirement;
  return os.str();
}

FloorHit refuse(FloorHitStatus status)
{
  FloorHit hit;
  hit.status = status;
  return hit;
}

// The outer corners of the corner pixels, in Footprint order.
std::array<Eigen::Vector2d, 4> imageCorners(const CameraIntrinsics& in)
{
  const double u_max = in.width_px - 0.5;
  const double v_max = in.height_px - 0.5;
  return {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(u_max, -0.5), Eigen::Vector2d(u_max, v_max),
          Eigen::Vector2d(-0.5, v_max)};
}
}  // namespace

const char* toString(FloorHitStatus status)
{
  switch (status)
  {
    case FloorHitStatus::kOk:
      return "ok";
    case FloorHitStatus::kParallel:
      return "ray parallel to the floor";
    case FloorHitStatus::kAboveHorizon:
      return "ray points away from the floor (above the horizon)";
    case FloorHitStatus::kCameraBelowFloor:
      return "camera at or below the floor";
    case FloorHitStatus::kInvalidInput:
      return "non-finite pose or ray";
  }
  return "unknown status";
}

FloorHit intersectFloor(const Eigen::Isometry3d& T_world_camera, const Eigen::Vector3d& ray_cam, double floor_z_m)
{
  const auto& M = T_world_camera.matrix();
  if (!M.topRows<3>().allFinite() || !ray_cam.allFinite() || !std::isfinite(floor_z_m))
  {
    return refuse(FloorHitStatus::kInvalidInput);
  }
  const double ray_norm = ray_cam.norm();
  if (!(ray_norm > 0.0))
  {
    return refuse(FloorHitStatus::kInvalidInput);
  }
  const Eigen::Vector3d c = M.block<3, 1>(0, 3);
  const double height_m = c.z() - floor_z_m;
  if (!(height_m > 0.0))
  {
    return refuse(FloorHitStatus::kCameraBelowFloor);
  }
  // l is not normalised: |l| = |ray_cam| as the rotation keeps lengths.
  const Eigen::Vector3d l = M.block<3, 3>(0, 0) * ray_cam;
  if (std::abs(l.z()) <= kParallelRayTolerance * ray_norm)
  {
    return refuse(FloorHitStatus::kParallel);
  }
  if (l.z() > 0.0)
  {
    return refuse(FloorHitStatus::kAboveHorizon);
  }
  // Eq. 5 with n = (0, 0, -1), p0 = (0, 0, floor_z_m), l0 = c: t = (p0 - l0) . n / (l . n).
  const double t = height_m / -l.z();
  FloorHit hit;
  hit.status = FloorHitStatus::kOk;
  hit.p_world_m = Eigen::Vector2d(c.x() + t * l.x(), c.y() + t * l.y());
  hit.range_m = t * ray_norm;
  return hit;
}

FloorHit pixelToFloor(const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera, const Eigen::Vector2d& px,
                      double floor_z_m)
{
  return intersectFloor(T_world_camera, camera.pixelToRay(px), floor_z_m);
}

bool floorToPixel(const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera,
                  const Eigen::Vector2d& p_world_m, Eigen::Vector2d* px, double floor_z_m)
{
  const auto& M = T_world_camera.matrix();
  if (!M.topRows<3>().allFinite() || !p_world_m.allFinite() || !std::isfinite(floor_z_m))
  {
    return false;
  }
  const Eigen::Vector3d c = M.block<3, 1>(0, 3);
  if (!(c.z() - floor_z_m > 0.0))
  {
    return false;
  }
  const Eigen::Vector3d p_world(p_world_m.x(), p_world_m.y(), floor_z_m);
  const Eigen::Vector3d p_cam = M.block<3, 3>(0, 0).transpose() * (p_world - c);
  return camera.projectPoint(p_cam, px);
}

void Canvas::validate() const
{
  if (!std::isfinite(resolution_m_per_px) || resolution_m_per_px <= 0.0)
  {
    throw std::invalid_argument(
        describe("Canvas", "resolution_m_per_px", resolution_m_per_px, "(must be finite and > 0)"));
  }
  if (!std::isfinite(origin_m.x()))
  {
    throw std::invalid_argument(describe("Canvas", "origin_m.x", origin_m.x(), "(must be finite)"));
  }
  if (!std::isfinite(origin_m.y()))
  {
    throw std::invalid_argument(describe("Canvas", "origin_m.y", origin_m.y(), "(must be finite)"));
  }
  if (width_px <= 0)
  {
    throw std::invalid_argument(describe("Canvas", "width_px", width_px, "(must be > 0)"));
  }
  if (height_px <= 0)
  {
    throw std::invalid_argument(describe("Canvas", "height_px", height_px, "(must be > 0)"));
  }
}

Eigen::Vector2d Canvas::worldToPixel(const Eigen::Vector2d& p_world_m) const
{
  return Eigen::Vector2d((p_world_m.x() - origin_m.x()) / resolution_m_per_px - 0.5,
                         height_px - (p_world_m.y() - origin_m.y()) / resolution_m_per_px - 0.5);
}

Eigen::Vector2d Canvas::pixelToWorld(const Eigen::Vector2d& px) const
{
  return Eigen::Vector2d(origin_m.x() + (px.x() + 0.5) * resolution_m_per_px,
                         origin_m.y() + (height_px - px.y() - 0.5) * resolution_m_per_px);
}

Eigen::Matrix3d Canvas::worldToPixelMatrix() const
{
  const double s = 1.0 / resolution_m_per_px;
  Eigen::Matrix3d A;
  A << s, 0.0, -origin_m.x() * s - 0.5, 0.0, -s, height_px + origin_m.y() * s - 0.5, 0.0, 0.0, 1.0;
  return A;
}

bool Canvas::contains(const Eigen::Vector2d& px) const
{
  return px.x() >= -0.5 && px.x() <= width_px - 0.5 && px.y() >= -0.5 && px.y() <= height_px - 0.5;
}

void Grid::validate() const
{
  if (!std::isfinite(cell_size_m) || cell_size_m <= 0.0)
  {
    throw std::invalid_argument(describe("Grid", "cell_size_m", cell_size_m, "(must be finite and > 0)"));
  }
}

bool Grid::tryWorldToCell(const Eigen::Vector2d& p_world_m, Eigen::Vector2i* cell) const
{
  const double i = std::floor(p_world_m.x() / cell_size_m + 0.5);
  const double j = std::floor(p_world_m.y() / cell_size_m + 0.5);
  constexpr double kMin = std::numeric_limits<int>::min();
  constexpr double kMax = std::numeric_limits<int>::max();
  if (!(i >= kMin && i <= kMax && j >= kMin && j <= kMax))
  {
    return false;
  }
  *cell = Eigen::Vector2i(static_cast<int>(i), static_cast<int>(j));
  return true;
}

Eigen::Vector2i Grid::worldToCell(const Eigen::Vector2d& p_world_m) const
{
  Eigen::Vector2i cell;
  if (!tryWorldToCell(p_world_m, &cell))
  {
    std::ostringstream os;
    os << "Grid::worldToCell: point (" << p_world_m.x() << ", " << p_world_m.y()
       << ") m is non-finite or outside the int cell range at cell_size_m = " << cell_size_m;
    throw std::out_of_range(os.str());
  }
  return cell;
}

Eigen::Vector2d Grid::cellCentre(const Eigen::Vector2i& cell) const
{
  return cell.cast<double>() * cell_size_m;
}

Footprint frameFootprint(const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera, double floor_z_m)
{
  Footprint footprint;
  const auto corners_px = imageCorners(camera.intrinsics());
  for (size_t i = 0; i < corners_px.size(); ++i)
  {
    const FloorHit hit = pixelToFloor(camera, T_world_camera, corners_px[i], floor_z_m);
    if (!hit.ok())
    {
      footprint.status = hit.status;
      for (auto& corner : footprint.corners_world_m)
      {
        corner.setZero();
      }
      return footprint;
    }
    footprint.corners_world_m[i] = hit.p_world_m;
  }
  footprint.status = FloorHitStatus::kOk;
  return footprint;
}

bool frameToCanvasHomography(const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera, const Canvas& canvas,
                             Eigen::Matrix3d* H, double floor_z_m)
{
  canvas.validate();
  if (!frameFootprint(camera, T_world_camera, floor_z_m).ok())
  {
    return false;
  }
  const auto corners_px = imageCorners(camera.intrinsics());
  for (size_t e = 0; e < corners_px.size(); ++e)
  {
    const Eigen::Vector2d& a = corners_px[e];
    const Eigen::Vector2d& b = corners_px[(e + 1) % corners_px.size()];
    for (int k = 1; k <= kEdgeSamples; ++k)
    {
      const double s = static_cast<double>(k) / (kEdgeSamples + 1);
      if (!pixelToFloor(camera, T_world_camera, a + s * (b - a), floor_z_m).ok())
      {
        return false;
      }
    }
  }
  // A floor point minus the camera centre is (x, y, floor_z_m) - c = M_plane * (x, y, 1), so its
  // undistorted frame pixel is ~ K R^T M_plane (x, y, 1): the plane-induced homography G.
  const Eigen::Matrix3d R = T_world_camera.linear();
  const Eigen::Vector3d c = T_world_camera.translation();
  Eigen::Matrix3d M_plane;
  M_plane << 1.0, 0.0, -c.x(), 0.0, 1.0, -c.y(), 0.0, 0.0, floor_z_m - c.z();
  const Eigen::Matrix3d G = camera.K() * R.transpose() * M_plane;
  bool invertible = false;
  Eigen::Matrix3d G_inv;
  G.computeInverseWithCheck(G_inv, invertible, 0.0);
  if (!invertible)
  {
    return false;
  }
  Eigen::Matrix3d H_frame_canvas = canvas.worldToPixelMatrix() * G_inv;
  const double scale =
      std::abs(H_frame_canvas(2, 2)) > 1e-12 * H_frame_canvas.norm() ? H_frame_canvas(2, 2) : H_frame_canvas.norm();
  H_frame_canvas /= scale;
  if (!H_frame_canvas.allFinite())
  {
    return false;
  }
  *H = H_frame_canvas;
  return true;
}

}  // namespace visual_map
