#ifndef LOCALIZER_TEST_COMMON_SYNTHETIC_FLOOR_H
#define LOCALIZER_TEST_COMMON_SYNTHETIC_FLOOR_H

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "localizer/feature_map.h"
#include "localizer/localizer.h"
#include "visual_map/camera_model.h"

// Synthetic but realistic test data for the localizer: a drawn floor texture (grey noise, tiles,
// tape lines, blobs and printed text, like a hall floor with magazines), frames rendered from it
// through visual_map's camera and floor geometry, real SIFT/ORB features on them, and a feature
// map built from frames at known poses (eq. 9-10). Used by the gtests and the benchmark.
namespace localizer
{
namespace synthetic
{
// A floor image in map_server's convention: pixel (u, v) has its centre at
// x = min.x + (u + 0.5) res, y = max.y - (v + 0.5) res.
struct Floor
{
  Eigen::Vector2d min_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_m = Eigen::Vector2d::Zero();
  double resolution_m = 0.005;
  cv::Mat image;  // CV_8U

  // Deterministic for a given seed.
  static Floor generate(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, double resolution_m,
                        std::uint64_t seed);
};

// Square-pixel camera without distortion, principal point at the centre, full horizontal field
// of view hfov_rad (the paper's bottom camera: 64 deg).
visual_map::CameraIntrinsics intrinsics(int width_px, int height_px, double hfov_rad = 64.0 * EIGEN_PI / 180.0);

// A pose of base_link in map.
struct DronePose
{
  Eigen::Vector3d p_m = Eigen::Vector3d(0.0, 0.0, 0.8);
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

// Renders the bottom camera's view of the floor (bilinear), grey outside the floor.
class Renderer
{
public:
  Renderer(const Floor& floor, const visual_map::CameraIntrinsics& intrinsics,
           const Eigen::Isometry3d& T_base_camera = visual_map::defaultBottomCameraMount());
  cv::Mat render(const DronePose& pose) const;

private:
  const Floor& floor_;
  visual_map::CameraIntrinsics intrinsics_;
  Eigen::Isometry3d T_base_camera_;
  std::vector<Eigen::Vector3d> rays_;
};

enum class Detector
{
  kSift,
  kOrb
};

struct Features
{
  std::vector<Eigen::Vector2d> px;
  std::vector<float> response;
  cv::Mat descriptors;
  DescriptorFormat format = DescriptorFormat::kFloat32;
};

Features extract(const cv::Mat& image, Detector detector, int max_features = 500);

Frame toFrame(const Features& f, double stamp_s);

// Builds a feature map as section 3.3.2 does, from frames rendered at known poses on a grid
// over [min, max] (step_m apart, at altitude_m, yaw alternating a little): features cast with
// the true pose, the strongest per 0.1 m cell of a frame, a cell kept once filled (eq. 10).
void buildMap(FeatureMap* map, const Renderer& renderer, const Localizer& caster, const Eigen::Vector2d& min_m,
              const Eigen::Vector2d& max_m, double step_m, double altitude_m, Detector detector,
              double cell_size_m = 0.1);

PoseEstimate estimateFrom(const DronePose& pose, double sigma_xy_m, double sigma_yaw_rad);

}  // namespace synthetic
}  // namespace localizer

#endif  // LOCALIZER_TEST_COMMON_SYNTHETIC_FLOOR_H
