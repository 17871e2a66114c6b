#include "ardrone_ekf/state.h"

#include <cmath>

#include "ardrone_ekf/measurements.h"

namespace ardrone_ekf
{
Eigen::Matrix3d rotationFromRpy(double roll_rad, double pitch_rad, double yaw_rad)
{
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  Eigen::Matrix3d r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

void rotationDerivatives(double roll_rad, double pitch_rad, double yaw_rad, Eigen::Matrix3d* d_roll,
                         Eigen::Matrix3d* d_pitch, Eigen::Matrix3d* d_yaw)
{
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  *d_roll << 0.0, cy * sp * cr + sy * sr, -cy * sp * sr + sy * cr,  //
      0.0, sy * sp * cr - cy * sr, -sy * sp * sr - cy * cr,         //
      0.0, cp * cr, -cp * sr;
  *d_pitch << -cy * sp, cy * cp * sr, cy * cp * cr,  //
      -sy * sp, sy * cp * sr, sy * cp * cr,          //
      -cp, -sp * sr, -sp * cr;
  *d_yaw << -sy * cp, -sy * sp * sr - cy * cr, -sy * sp * cr + cy * sr,  //
      cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,           //
      0.0, 0.0, 0.0;
}

Eigen::Vector3d rpyFromQuaternion(const Eigen::Quaterniond& q_in)
{
  const Eigen::Quaterniond q = q_in.normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double sin_pitch = std::max(-1.0, std::min(1.0, 2.0 * (w * y - z * x)));
  const double pitch = std::asin(sin_pitch);
  const double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return Eigen::Vector3d(roll, pitch, yaw);
}

Eigen::Quaterniond FilterState::orientation() const
{
  return Eigen::Quaterniond(Eigen::AngleAxisd(x(kYaw), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(x(kPitch), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(x(kRoll), Eigen::Vector3d::UnitX()));
}

void FilterState::release(int i, double variance)
{
  P.row(i).setZero();
  P.col(i).setZero();
  P(i, i) = variance;
}

bool isUnknownCovariance(const Eigen::Ref<const Eigen::MatrixXd>& cov)
{
  return cov(0, 0) == -1.0 || (cov.array() == 0.0).all();
}

double stampOf(const Measurement& m)
{
  return std::visit([](const auto& v) { return v.stamp_s; }, m);
}

Input inputOf(const Measurement& m)
{
  return static_cast<Input>(m.index());
}

const char* inputName(Input input)
{
  switch (input)
  {
    case Input::kImu:
      return "imu";
    case Input::kAccel:
      return "accel";
    case Input::kVelocity:
      return "velocity";
    case Input::kSonar:
      return "sonar";
    case Input::kPose:
      return "pose";
    default:
      return "unknown";
  }
}

}  // namespace ardrone_ekf
