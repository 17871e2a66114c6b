#ifndef VISUAL_MAP_TEST_UNIT_SYNTHETIC_FLOOR_H
#define VISUAL_MAP_TEST_UNIT_SYNTHETIC_FLOOR_H

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "visual_map/camera_model.h"

namespace visual_map
{
namespace test
{
// A known floor for the map tests: an RGB texture (CV_8UC3) of resolution_m per pixel whose
// lower-left corner is at origin_m (the canvas convention), made of smoothed random blobs and
// planks, with black discs of radius 0.06 m on white squares at `landmarks`.
struct SyntheticFloor
{
  cv::Mat rgb;
  double resolution_m = 0.002;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> landmarks_m;

  // Bilinear colour at a world point (black outside).
  cv::Vec3f sample(const Eigen::Vector2d& p_world_m) const;
};

// width_m x height_m floor centred on the origin, deterministic for a seed.
SyntheticFloor makeFloor(double width_m, double height_m, const std::vector<Eigen::Vector2d>& landmarks_m,
                         unsigned seed = 7);

// What `camera` sees of the floor at T_world_camera (pixel rays through the camera's distortion),
// RGB CV_8UC3.
cv::Mat renderFrame(const SyntheticFloor& floor, const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera);

// Camera pose of a drone at (x, y, z) base height with roll, pitch, yaw (rad), default bottom mount.
Eigen::Isometry3d bottomCameraAt(double x, double y, double z, double yaw, double roll = 0.0, double pitch = 0.0);

}  // namespace test
}  // namespace visual_map

#endif  // VISUAL_MAP_TEST_UNIT_SYNTHETIC_FLOOR_H
