#ifndef VISUAL_MAP_FLOOR_GEOMETRY_H
#define VISUAL_MAP_FLOOR_GEOMETRY_H

#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "visual_map/camera_model.h"

namespace visual_map
{
// Why a ray did or did not give a floor point. Anything but kOk carries no point.
enum class FloorHitStatus
{
  kOk,
  kParallel,          // ray parallel to the floor (|l . n| ~ 0)
  kAboveHorizon,      // the ray points away from the floor: intersection behind the camera
  kCameraBelowFloor,  // the camera centre is at or below the floor plane
  kInvalidInput       // non-finite pose or ray
};

const char* toString(FloorHitStatus status);

struct FloorHit
{
  FloorHitStatus status = FloorHitStatus::kInvalidInput;
  Eigen::Vector2d p_world_m = Eigen::Vector2d::Zero();  // (x_w, y_w) on the plane z = floor_z_m
  double range_m = 0.0;                                 // distance from the camera centre along the ray

  bool ok() const
  {
    return status == FloorHitStatus::kOk;
  }
};

// Rays whose unit direction has |z_world| at or below this are reported as kParallel.
constexpr double kParallelRayTolerance = 1e-12;

// Ray-plane intersection (paper eq. 5): ray from the camera centre of T_world_camera along
// ray_cam (camera frame, any non-zero length), floor plane z = floor_z_m with normal
// n = (0, 0, -1). Checks, in this order: non-finite pose, ray or floor_z_m, or a zero ray ->
// kInvalidInput; camera centre at or below the floor -> kCameraBelowFloor; |unit ray z| <=
// kParallelRayTolerance -> kParallel; ray pointing up -> kAboveHorizon. Allocation-free.
FloorHit intersectFloor(const Eigen::Isometry3d& T_world_camera, const Eigen::Vector3d& ray_cam,
                        double floor_z_m = 0.0);

// Pixel -> floor point: eq. 6 (ray through the undistorted pixel) then eq. 5.
FloorHit pixelToFloor(const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera, const Eigen::Vector2d& px,
                      double floor_z_m = 0.0);

// Floor point -> distorted pixel (eq. 4 with z_w = floor_z_m). Returns false (px untouched) when
// the point is behind the camera or beyond the distortion's valid radius, when the camera is at
// or below the floor (the floor is seen from above only, as in intersectFloor()) or an input is
// non-finite; the pixel may lie outside the image.
bool floorToPixel(const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera,
                  const Eigen::Vector2d& p_world_m, Eigen::Vector2d* px, double floor_z_m = 0.0);

// The texture canvas (eq. 7), in map_server's convention: origin_m is the world position of the
// lower-left corner of the lower-left pixel, resolution in m/px, image row 0 at the top.
// Canvas pixel coordinates are OpenCV's (pixel centres at integers), so
//   x_world = origin_x + (u + 0.5) * res,   y_world = origin_y + (height_px - v - 0.5) * res.
// validate() throws std::invalid_argument for a non-positive or non-finite resolution, a
// non-finite origin or a non-positive size.
struct Canvas
{
  double resolution_m_per_px = 0.004883;  // the paper's 4.883 mm/px
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  int width_px = 0;
  int height_px = 0;

  void validate() const;
  Eigen::Vector2d worldToPixel(const Eigen::Vector2d& p_world_m) const;
  Eigen::Vector2d pixelToWorld(const Eigen::Vector2d& px) const;
  // The affine map of worldToPixel() as a 3x3 matrix: (u, v, 1) = A * (x_world, y_world, 1).
  Eigen::Matrix3d worldToPixelMatrix() const;
  // True when px lies on the canvas: -0.5 <= u <= width_px - 0.5, same for v.
  bool contains(const Eigen::Vector2d& px) const;
};

// The feature grid (eq. 9): cell index = round(p / cell_size_m), rounding halves up
// (floor(p / cell_size_m + 0.5)), so cell i covers [(i - 0.5) * c, (i + 0.5) * c) on each axis
// and cell (i, j) is centred on (i, j) * cell_size_m. The paper uses 100 mm cells.
struct Grid
{
  double cell_size_m = 0.1;

  void validate() const;
  // Throws std::out_of_range when p_world_m is non-finite or its cell index does not fit an int.
  Eigen::Vector2i worldToCell(const Eigen::Vector2d& p_world_m) const;
  // Same without throwing: false (cell untouched) where worldToCell() would throw.
  bool tryWorldToCell(const Eigen::Vector2d& p_world_m, Eigen::Vector2i* cell) const;
  Eigen::Vector2d cellCentre(const Eigen::Vector2i& cell) const;
};

// The four image corners projected on the floor, in image order: top-left, top-right,
// bottom-right, bottom-left (corner pixels (-0.5, -0.5), (w - 0.5, -0.5), (w - 0.5, h - 0.5),
// (-0.5, h - 0.5): the outer corners of the corner pixels, distorted image). status is the first
// corner's refusal in that order, or kOk; corners are zero unless kOk.
struct Footprint
{
  FloorHitStatus status = FloorHitStatus::kInvalidInput;
  std::array<Eigen::Vector2d, 4> corners_world_m{
      {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}};

  bool ok() const
  {
    return status == FloorHitStatus::kOk;
  }
};

Footprint frameFootprint(const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera, double floor_z_m = 0.0);

// Frame -> canvas homography (eq. 8): canvas_px ~ H * (undistorted frame px, 1), with the
// undistorted frame pixel as PinholeCamera::undistortPixel() gives it (same K). Exact for the
// pinhole part; distortion must be removed from the frame first (or per pixel). Built
// analytically as the plane-induced homography A_canvas * (K R^T [e1 e2 p0 - c])^-1 and scaled
// so that H(2, 2) = 1. Returns false (H untouched) when the footprint is not fully on the floor
// (every corner and 8 points along each image edge must hit it). Throws std::invalid_argument
// for an invalid canvas.
bool frameToCanvasHomography(const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera, const Canvas& canvas,
                             Eigen::Matrix3d* H, double floor_z_m = 0.0);

}  // namespace visual_map

#endif  // VISUAL_MAP_FLOOR_GEOMETRY_H
