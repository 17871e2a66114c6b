#include "visual_map/camera_model.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace visual_map
{
namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = EIGEN_PI;
constexpr const char* kDistortionNames[5] = {"k1", "k2", "p1", "p2", "k3"};

// Undistortion stops when the residual |distort(x) - x_d| falls below kNewtonTolerance and
// accepts the result when it is below kAcceptTolerance.
constexpr double kNewtonTolerance = 1e-15;
constexpr double kAcceptTolerance = 1e-12;
constexpr int kNewtonMaxIterations = 50;

// The fold of the radial polynomial is searched for up to this undistorted radius (tan of
// 89.4 deg); beyond it a pinhole model means nothing anyway.
constexpr double kFoldSearchMaxRadius = 100.0;

std::string describe(const char* name, double value, const char* requirement)
{
  std::ostringstream os;
  os << "CameraIntrinsics: " << name << " = " << value << " " << requirement;
  return os.str();
}

void requirePositive(const char* name, double value)
{
  if (!std::isfinite(value) || value <= 0.0)
  {
    throw std::invalid_argument(describe(name, value, "(must be finite and > 0)"));
  }
}

void requireFinite(const char* name, double value)
{
  if (!std::isfinite(value))
  {
    throw std::invalid_argument(describe(name, value, "(must be finite)"));
  }
}

// d/dr of r * (1 + k1 r^2 + k2 r^4 + k3 r^6), written in s = r^2.
double radialSlope(const std::array<double, 5>& d, double s)
{
  return 1.0 + s * (3.0 * d[0] + s * (5.0 * d[1] + s * 7.0 * d[4]));
}

// Smallest s = r^2 > 0 where the radial slope reaches zero, or infinity.
double findFoldRadiusSquared(const std::array<double, 5>& d)
{
  double r_prev = 0.0;
  for (double r = 1e-3; r <= kFoldSearchMaxRadius; r *= 1.005)
  {
    if (radialSlope(d, r * r) <= 0.0)
    {
      double lo = r_prev;
      double hi = r;
      for (int i = 0; i < 100; ++i)
      {
        const double mid = 0.5 * (lo + hi);
        (radialSlope(d, mid * mid) > 0.0 ? lo : hi) = mid;
      }
      return lo * lo;
    }
    r_prev = r;
  }
  return kInf;
}
}  // namespace

void CameraIntrinsics::validate() const
{
  requirePositive("fx", fx);
  requirePositive("fy", fy);
  requireFinite("cx", cx);
  requireFinite("cy", cy);
  for (size_t i = 0; i < distortion.size(); ++i)
  {
    if (!std::isfinite(distortion[i]))
    {
      const std::string name = "distortion[" + std::to_string(i) + "] (" + kDistortionNames[i] + ")";
      throw std::invalid_argument(describe(name.c_str(), distortion[i], "(must be finite)"));
    }
  }
  if (width_px <= 0)
  {
    throw std::invalid_argument(describe("width_px", width_px, "(must be > 0)"));
  }
  if (height_px <= 0)
  {
    throw std::invalid_argument(describe("height_px", height_px, "(must be > 0)"));
  }
}

PinholeCamera::PinholeCamera(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics), max_radius_sq_(kInf)
{
  intrinsics_.validate();
  max_radius_sq_ = findFoldRadiusSquared(intrinsics_.distortion);
}

PinholeCamera PinholeCamera::fromHorizontalFov(int width_px, int height_px, double hfov_rad)
{
  if (!std::isfinite(hfov_rad) || hfov_rad <= 0.0 || hfov_rad >= kPi)
  {
    std::ostringstream os;
    os << "PinholeCamera::fromHorizontalFov: hfov_rad = " << hfov_rad << " (must be in (0, pi))";
    throw std::invalid_argument(os.str());
  }
  CameraIntrinsics in;
  in.width_px = width_px;
  in.height_px = height_px;
  in.fx = 0.5 * width_px / std::tan(0.5 * hfov_rad);
  in.fy = in.fx;
  in.cx = 0.5 * (width_px - 1);
  in.cy = 0.5 * (height_px - 1);
  return PinholeCamera(in);
}

const CameraIntrinsics& PinholeCamera::intrinsics() const
{
  return intrinsics_;
}

Eigen::Matrix3d PinholeCamera::K() const
{
  Eigen::Matrix3d k;
  k << intrinsics_.fx, 0.0, intrinsics_.cx, 0.0, intrinsics_.fy, intrinsics_.cy, 0.0, 0.0, 1.0;
  return k;
}

bool PinholeCamera::hasDistortion() const
{
  for (double c : intrinsics_.distortion)
  {
    if (c != 0.0)
    {
      return true;
    }
  }
  return false;
}

double PinholeCamera::maxRadiusSquared() const
{
  return max_radius_sq_;
}

Eigen::Vector2d PinholeCamera::distortNormalized(const Eigen::Vector2d& xy) const
{
  const auto& d = intrinsics_.distortion;
  const double x = xy.x();
  const double y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  return Eigen::Vector2d(x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x),
                         y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y);
}

Eigen::Vector2d PinholeCamera::undistortNormalized(const Eigen::Vector2d& xy_distorted) const
{
  if (!xy_distorted.allFinite())
  {
    return Eigen::Vector2d(kNaN, kNaN);
  }
  if (!hasDistortion())
  {
    return xy_distorted;
  }
  const auto& d = intrinsics_.distortion;
  Eigen::Vector2d xy = xy_distorted;
  Eigen::Vector2d f = distortNormalized(xy) - xy_distorted;
  double f_norm = f.norm();
  for (int it = 0; it < kNewtonMaxIterations && f_norm > kNewtonTolerance; ++it)
  {
    const double x = xy.x();
    const double y = xy.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
    // d(radial)/dx = dradial * x, d(radial)/dy = dradial * y.
    const double dradial = 2.0 * d[0] + r2 * (4.0 * d[1] + r2 * 6.0 * d[4]);
    Eigen::Matrix2d J;
    J(0, 0) = radial + dradial * x * x + 2.0 * d[2] * y + 6.0 * d[3] * x;
    J(0, 1) = dradial * x * y + 2.0 * d[2] * x + 2.0 * d[3] * y;
    J(1, 0) = dradial * x * y + 2.0 * d[2] * x + 2.0 * d[3] * y;
    J(1, 1) = radial + dradial * y * y + 6.0 * d[2] * y + 2.0 * d[3] * x;
    const double det = J.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-300)
    {
      break;
    }
    const Eigen::Vector2d step =
        Eigen::Vector2d(J(1, 1) * f.x() - J(0, 1) * f.y(), J(0, 0) * f.y() - J(1, 0) * f.x()) / det;
    // Backtracking keeps every step a descent step on |f|.
    double t = 1.0;
    Eigen::Vector2d candidate = xy - step;
    Eigen::Vector2d f_candidate = distortNormalized(candidate) - xy_distorted;
    while (!(f_candidate.norm() < f_norm) && t > 1e-6)
    {
      t *= 0.5;
      candidate = xy - t * step;
      f_candidate = distortNormalized(candidate) - xy_distorted;
    }
    if (!(f_candidate.norm() < f_norm))
    {
      break;
    }
    xy = candidate;
    f = f_candidate;
    f_norm = f.norm();
  }
  if (!(f_norm <= kAcceptTolerance) || !(xy.squaredNorm() <= max_radius_sq_))
  {
    return Eigen::Vector2d(kNaN, kNaN);
  }
  return xy;
}

Eigen::Vector3d PinholeCamera::pixelToRay(const Eigen::Vector2d& px) const
{
  const Eigen::Vector2d xy_d((px.x() - intrinsics_.cx) / intrinsics_.fx, (px.y() - intrinsics_.cy) / intrinsics_.fy);
  const Eigen::Vector2d xy = undistortNormalized(xy_d);
  if (!xy.allFinite())
  {
    return Eigen::Vector3d(kNaN, kNaN, kNaN);
  }
  return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

Eigen::Vector2d PinholeCamera::undistortPixel(const Eigen::Vector2d& px) const
{
  const Eigen::Vector2d xy_d((px.x() - intrinsics_.cx) / intrinsics_.fx, (px.y() - intrinsics_.cy) / intrinsics_.fy);
  const Eigen::Vector2d xy = undistortNormalized(xy_d);
  return Eigen::Vector2d(intrinsics_.fx * xy.x() + intrinsics_.cx, intrinsics_.fy * xy.y() + intrinsics_.cy);
}

bool PinholeCamera::projectPoint(const Eigen::Vector3d& p_cam, Eigen::Vector2d* px) const
{
  if (!p_cam.allFinite() || !(p_cam.z() > 0.0))
  {
    return false;
  }
  const Eigen::Vector2d xy(p_cam.x() / p_cam.z(), p_cam.y() / p_cam.z());
  if (!xy.allFinite() || xy.squaredNorm() > max_radius_sq_)
  {
    return false;
  }
  const Eigen::Vector2d xy_d = distortNormalized(xy);
  *px = Eigen::Vector2d(intrinsics_.fx * xy_d.x() + intrinsics_.cx, intrinsics_.fy * xy_d.y() + intrinsics_.cy);
  return true;
}

bool PinholeCamera::contains(const Eigen::Vector2d& px) const
{
  return px.x() >= -0.5 && px.x() <= intrinsics_.width_px - 0.5 && px.y() >= -0.5 &&
         px.y() <= intrinsics_.height_px - 0.5;
}

Eigen::Matrix3d rotationFromRpy(double roll_rad, double pitch_rad, double yaw_rad)
{
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d defaultBottomCameraMount()
{
  Eigen::Matrix3d R_base_camera;
  // Columns: the camera axes x, y, z expressed in base_link.
  R_base_camera << 0.0, -1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, -1.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_base_camera;
  T.translation() = Eigen::Vector3d(0.0, 0.0, -0.03);
  return T;
}

Eigen::Isometry3d cameraPoseInWorld(double roll_rad, double pitch_rad, double yaw_rad,
                                    const Eigen::Vector3d& p_world_base_m, const Eigen::Isometry3d& T_base_camera)
{
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.linear() = rotationFromRpy(roll_rad, pitch_rad, yaw_rad);
  T_world_base.translation() = p_world_base_m;
  return T_world_base * T_base_camera;
}

}  // namespace visual_map
