#ifndef VISUAL_MAP_CAMERA_MODEL_H
#define VISUAL_MAP_CAMERA_MODEL_H

#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace visual_map
{
// Intrinsics as a ROS CameraInfo carries them: K (fx, fy, cx, cy in px), plumb_bob distortion
// D = (k1, k2, p1, p2, k3) and the image size in px. validate() throws std::invalid_argument
// naming the bad value (non-positive focal length, size, non-finite numbers).
struct CameraIntrinsics
{
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  std::array<double, 5> distortion{{0.0, 0.0, 0.0, 0.0, 0.0}};
  int width_px = 0;
  int height_px = 0;

  void validate() const;
};

// Pinhole camera with plumb_bob distortion (paper eq. 4, matrix A). Pixel coordinates follow
// OpenCV and ROS CameraInfo: (0, 0) is the centre of the top-left pixel, x right, y down; the
// image covers [-0.5, width - 0.5] x [-0.5, height - 0.5]. The camera frame is the optical frame:
// z along the lens, x right, y down in the image.
//
// Strong distortion polynomials fold back on themselves far from the axis. The camera finds the
// radius where the radial part r * (1 + k1 r^2 + k2 r^4 + k3 r^6) stops growing and treats
// points beyond it as unprojectable (projectPoint() returns false, undistortion returns NaN), so a
// point far outside the view can never alias into the image.
class PinholeCamera
{
public:
  // Throws std::invalid_argument when intrinsics.validate() does.
  explicit PinholeCamera(const CameraIntrinsics& intrinsics);

  // Square pixels, principal point at the image centre, no distortion; hfov_rad is the full
  // horizontal field of view (the paper's bottom camera: 64 deg).
  static PinholeCamera fromHorizontalFov(int width_px, int height_px, double hfov_rad);

  const CameraIntrinsics& intrinsics() const;
  Eigen::Matrix3d K() const;
  bool hasDistortion() const;

  // Distorted pixel -> unit ray in the camera frame (undistortion, then A^-1, eq. 6). All three
  // components are NaN when px is non-finite or cannot be undistorted (see the class comment).
  Eigen::Vector3d pixelToRay(const Eigen::Vector2d& px) const;

  // Distorted pixel -> the pixel of the same ray in the undistorted image with the same K (what
  // cv::undistort produces with newCameraMatrix = K). NaN as pixelToRay().
  Eigen::Vector2d undistortPixel(const Eigen::Vector2d& px) const;

  // Camera-frame point -> distorted pixel. Returns false (px untouched) for points at or behind
  // the lens (z <= 0), non-finite points and points beyond the distortion's valid radius; the
  // pixel may lie outside the image (check with contains()).
  bool projectPoint(const Eigen::Vector3d& p_cam, Eigen::Vector2d* px) const;

  // Normalised image coordinates (x/z, y/z) -> distorted normalised coordinates and back.
  // undistortNormalized() inverts distortNormalized() by Newton iteration to < 1e-12; it returns
  // NaN when xy_distorted is non-finite or has no inverse within the valid radius.
  Eigen::Vector2d distortNormalized(const Eigen::Vector2d& xy) const;
  Eigen::Vector2d undistortNormalized(const Eigen::Vector2d& xy_distorted) const;

  // Squared undistorted normalised radius (x^2 + y^2) up to which the distortion is invertible;
  // infinity when it never folds (e.g. no distortion).
  double maxRadiusSquared() const;

  // True when px lies on the image, corners included: -0.5 <= x <= width - 0.5, same for y.
  bool contains(const Eigen::Vector2d& px) const;

private:
  CameraIntrinsics intrinsics_;
  double max_radius_sq_;
};

// Rotation of a body from roll, pitch, yaw (rad, REP-103: R = Rz(yaw) * Ry(pitch) * Rx(roll)).
Eigen::Matrix3d rotationFromRpy(double roll_rad, double pitch_rad, double yaw_rad);

// Default mounting of the AR.Drone bottom camera in base_link (T_base_camera, as in
// config/frames.yaml): looking straight down, image top towards the nose (x_cam = -y_base,
// y_cam = -x_base, z_cam = -z_base), centre 0.03 m below the base_link origin.
Eigen::Isometry3d defaultBottomCameraMount();

// Pose of the camera optical frame in the world (T_world_camera) from the drone's attitude
// (roll, pitch, yaw in rad, REP-103), its position p_world_base_m and the mount T_base_camera.
Eigen::Isometry3d cameraPoseInWorld(double roll_rad, double pitch_rad, double yaw_rad,
                                    const Eigen::Vector3d& p_world_base_m, const Eigen::Isometry3d& T_base_camera);

}  // namespace visual_map

#endif  // VISUAL_MAP_CAMERA_MODEL_H
