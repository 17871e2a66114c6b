#ifndef ARDRONE_SIM_RENDERER_H
#define ARDRONE_SIM_RENDERER_H

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "ardrone_sim/world.h"
#include "visual_map/camera_model.h"

namespace ardrone_sim
{
// Colours of what is not floor texture (RGB).
struct RenderParams
{
  std::array<int, 3> sky_rgb{{196, 206, 214}};  // plain wall / sky above the horizon
  std::array<int, 3> box_rgb{{150, 112, 74}};   // box tops; the sides are shaded darker
  bool mipmaps = true;                          // sample a pre-filtered floor when minifying

  void validate() const;
};

// Renders what a camera sees of a world: the floor texture through the same pinhole geometry the
// maps invert (visual_map: a pixel's ray, eq. 6, meets the floor, eq. 5, at a world point, whose
// texture pixel follows the canvas convention, eq. 7), the boxes drawn over it, and a plain
// colour above the horizon. Without distortion the pixel -> texture map is the plane-induced
// homography and the floor is one perspective warp; with distortion the per-pixel rays come
// from PinholeCamera::pixelToRay (computed once per camera) and the floor is a remap. Bilinear
// sampling; when the texture is minified, a coarser level of a Gaussian pyramid.
class FloorRenderer
{
public:
  FloorRenderer(std::shared_ptr<const World> world, const RenderParams& params);

  // Image of `camera` at T_world_camera (optical frame), CV_8UC3 in R, G, B order, camera size.
  void render(const visual_map::PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera, cv::Mat* image_rgb);

  // Texture pixel (level 0, OpenCV convention) of a world point on the floor.
  Eigen::Vector2d texturePixel(const Eigen::Vector2d& p_world_m) const;
  const World& world() const
  {
    return *world_;
  }

private:
  struct RayCache
  {
    visual_map::CameraIntrinsics intrinsics;
    cv::Mat rays;  // CV_32FC3, unit rays in the camera frame
    cv::Mat map_x;
    cv::Mat map_y;
    cv::Mat sky_mask;
  };
  RayCache& raysFor(const visual_map::PinholeCamera& camera);
  int mipLevel(const visual_map::PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera) const;
  void drawBoxes(const visual_map::PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera,
                 cv::Mat* image) const;

  std::shared_ptr<const World> world_;
  RenderParams params_;
  std::vector<cv::Mat> pyramid_;
  Eigen::Matrix3d world_to_texture_;  // homogeneous (x, y, 1) -> level-0 texture pixel
  cv::Scalar outside_rgb_;
  std::vector<RayCache> ray_caches_;
};

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_RENDERER_H
