#ifndef VISUAL_MAP_TEXTURE_MAP_H
#define VISUAL_MAP_TEXTURE_MAP_H

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "visual_map/camera_model.h"
#include "visual_map/floor_geometry.h"

namespace visual_map
{
// What a new frame does where the canvas is already painted.
enum class OverlapPolicy
{
  kOverwrite,  // the newest frame wins (the paper)
  kFirst,      // painted pixels are kept
  kFeather,    // weighted mean, weight = distance to the frame's border (costs a float plane per tile)
};

const char* toString(OverlapPolicy policy);
// "overwrite", "first", "feather" -> policy; throws std::invalid_argument otherwise.
OverlapPolicy overlapPolicyFromString(const std::string& name);

// Parameters of the texture map (paper section 3.3.1). validate() throws std::invalid_argument
// naming the bad key.
struct TextureMapParams
{
  double resolution_m_per_px = 0.004883;  // canvas resolution (eq. 7; the paper's 4.883 mm/px); > 0
  int tile_size_px = 256;                 // edge of a square canvas tile; 16..4096
  OverlapPolicy overlap = OverlapPolicy::kOverwrite;
  double max_tilt_rad = 0.35;    // frames whose optical axis is further than this from straight down are skipped
  double min_altitude_m = 0.15;  // camera height above the floor, m; frames outside are skipped
  double max_altitude_m = 5.0;   // m
  double min_contrast = 3.0;     // grey-level standard deviation below which a frame is blank (black, empty)
  double min_sharpness = 20.0;   // variance of the grey Laplacian below which a frame is blurred; 0 = off
  double floor_z_m = 0.0;        // height of the floor plane in map

  void validate() const;
};

// Why a frame was not painted (kNone: it was).
enum class FrameSkip
{
  kNone,
  kBadImage,     // empty, or not 8-bit mono / RGB
  kInvalidPose,  // non-finite pose
  kTilt,         // tilted beyond max_tilt_rad
  kAltitude,     // camera height outside [min_altitude_m, max_altitude_m]
  kBlank,        // no contrast (black or uniform frame)
  kBlur,         // Laplacian variance below min_sharpness
  kOffFloor,     // part of the footprint does not hit the floor
  kCount
};

const char* toString(FrameSkip skip);

// The texture map (paper section 3.3.1): frames warped onto a floor canvas that grows in square
// tiles as the drone explores, so memory follows the area seen. The canvas has no fixed size: its
// global pixel (u, v) covers x in [u, u + 1) * res and y in (-(v + 1), -v] * res (map_server's
// orientation: v grows towards -y). Each tile is CV_8UC4 RGBA, alpha 0 where nothing was painted.
// A frame is undistorted (when the camera has distortion), its footprint cast on the floor (eq.
// 5-6), and for every tile it touches only the footprint's bounding box is warped with the
// frame->canvas homography (eq. 7-8).
class TextureMap
{
public:
  // Throws std::invalid_argument when params.validate() does.
  explicit TextureMap(const TextureMapParams& params = TextureMapParams());

  const TextureMapParams& params() const
  {
    return params_;
  }

  // Paints one frame (CV_8UC1 or CV_8UC3 in R, G, B order) seen by `camera` at T_world_camera.
  // Returns why it was skipped; on a skip the map is unchanged.
  FrameSkip insert(const cv::Mat& image, const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera);

  // The frame checks of insert() alone (pose, tilt, altitude, contrast, blur).
  FrameSkip check(const cv::Mat& image, const Eigen::Isometry3d& T_world_camera) const;

  bool empty() const
  {
    return tiles_.empty();
  }
  std::size_t tileCount() const
  {
    return tiles_.size();
  }
  // Bytes held by pixel planes.
  std::size_t memoryBytes() const;
  void clear();

  // The colour at a world point (nearest pixel); false where unpainted.
  bool sample(const Eigen::Vector2d& p_world_m, cv::Vec4b* rgba) const;

  // All tiles as one RGBA image covering their bounding box; origin_m is the world position of the
  // image's lower-left corner (map_server's origin). Empty image when the map is empty.
  cv::Mat mosaic(Eigen::Vector2d* origin_m) const;

  // Replaces the map with a mosaic (CV_8UC4 RGBA, alpha 0 = unpainted) whose lower-left corner is at
  // origin_m, at this map's resolution. Throws std::invalid_argument (map unchanged) when the image
  // is not RGBA or origin_m is not on this map's pixel grid (within 1e-3 px).
  void setMosaic(const cv::Mat& rgba, const Eigen::Vector2d& origin_m);

  // Painted pixels every `step_px`, as world positions and RGB colours (for a point cloud).
  void samplePoints(int step_px, std::vector<Eigen::Vector2d>* p_world_m, std::vector<cv::Vec3b>* rgb) const;

  // World position of the centre of global canvas pixel (u, v) and back (fractional pixels).
  Eigen::Vector2d pixelToWorld(double u, double v) const;
  Eigen::Vector2d worldToPixel(const Eigen::Vector2d& p_world_m) const;

private:
  struct Tile
  {
    cv::Mat rgba;    // CV_8UC4
    cv::Mat weight;  // CV_32FC1, feather only
  };
  struct Undistorter
  {
    CameraIntrinsics intrinsics;
    cv::Mat map1;
    cv::Mat map2;
  };
  static std::int64_t key(int tx, int ty)
  {
    return (static_cast<std::int64_t>(tx) << 32) ^ static_cast<std::uint32_t>(ty);
  }
  Tile& tileAt(int tx, int ty);
  const Undistorter& undistorterFor(const PinholeCamera& camera);
  Canvas tileCanvas(int tx, int ty) const;

  TextureMapParams params_;
  std::unordered_map<std::int64_t, Tile> tiles_;
  std::vector<Undistorter> undistorters_;
};

}  // namespace visual_map

#endif  // VISUAL_MAP_TEXTURE_MAP_H
