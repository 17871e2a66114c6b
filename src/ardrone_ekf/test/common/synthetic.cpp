#include "synthetic.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "ardrone_ekf/state.h"

namespace ardrone_ekf
{
namespace synthetic
{
namespace
{
// Body rates from Euler angles and their rates (inverse of the attitude kinematics).
Eigen::Vector3d bodyRates(const Eigen::Vector3d& rpy, const Eigen::Vector3d& rpy_rate)
{
  const double cr = std::cos(rpy(0)), sr = std::sin(rpy(0));
  const double cp = std::cos(rpy(1)), sp = std::sin(rpy(1));
  Eigen::Matrix3d e_inv;
  e_inv << 1.0, 0.0, -sp, 0.0, cr, sr * cp, 0.0, -sr, cr * cp;
  return e_inv * rpy_rate;
}

Eigen::Quaterniond quaternionFromRpy(const Eigen::Vector3d& rpy)
{
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy(2), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy(1), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy(0), Eigen::Vector3d::UnitX()));
}
}  // namespace

Trajectory figureEight(double period_s, double yaw_center_rad)
{
  return [period_s, yaw_center_rad](double t)
  {
    const double w = 2.0 * M_PI / period_s;
    const double w2 = 2.0 * M_PI / 7.0;
    const double eps = 0.25 * w / w2;
    const double s = w * t + eps * std::sin(w2 * t);
    const double s1 = w + eps * w2 * std::cos(w2 * t);
    const double s2 = -eps * w2 * w2 * std::sin(w2 * t);
    const double ax = 3.0, ay = 1.0;
    Truth tr;
    tr.t = t;
    tr.p << ax * std::sin(s), ay * std::sin(2.0 * s), 0.0;
    tr.v << ax * std::cos(s) * s1, 2.0 * ay * std::cos(2.0 * s) * s1, 0.0;
    tr.a << -ax * std::sin(s) * s1 * s1 + ax * std::cos(s) * s2,
        -4.0 * ay * std::sin(2.0 * s) * s1 * s1 + 2.0 * ay * std::cos(2.0 * s) * s2, 0.0;
    const double wz = 2.0 * M_PI / 20.0;
    tr.p.z() = 0.8 + 0.1 * std::sin(wz * t);
    tr.v.z() = 0.1 * wz * std::cos(wz * t);
    tr.a.z() = -0.1 * wz * wz * std::sin(wz * t);
    const double wr = 2.0 * M_PI / 3.1, wp = 2.0 * M_PI / 4.3, wy = 2.0 * M_PI / 13.0;
    const Eigen::Vector3d rpy(0.08 * std::sin(wr * t), 0.1 * std::sin(wp * t + 0.5),
                              yaw_center_rad + 0.6 * std::sin(wy * t));
    const Eigen::Vector3d rpy_rate(0.08 * wr * std::cos(wr * t), 0.1 * wp * std::cos(wp * t + 0.5),
                                   0.6 * wy * std::cos(wy * t));
    tr.rpy << rpy(0), rpy(1), wrapAngle(rpy(2));
    tr.gyro = bodyRates(rpy, rpy_rate);
    return tr;
  };
}

Trajectory straightLine(double speed_mps, double yaw_rad, std::function<double(double)> z_of_t)
{
  return [speed_mps, yaw_rad, z = std::move(z_of_t)](double t)
  {
    const double h = 1e-4;
    Truth tr;
    tr.t = t;
    tr.p << speed_mps * t * std::cos(yaw_rad), speed_mps * t * std::sin(yaw_rad), z(t);
    tr.v << speed_mps * std::cos(yaw_rad), speed_mps * std::sin(yaw_rad), (z(t + h) - z(t - h)) / (2.0 * h);
    tr.a << 0.0, 0.0, (z(t + h) - 2.0 * z(t) + z(t - h)) / (h * h);
    tr.rpy << 0.0, 0.0, yaw_rad;
    return tr;
  };
}

std::vector<Measurement> simulate(const Trajectory& trajectory, double t0, double t1, const Noise& noise,
                                  const EkfParams& params, const Rates& rates, const Surface& surface,
                                  std::vector<Truth>* truth_out)
{
  std::mt19937 rng(noise.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const auto n = [&](double sigma) { return noise.enabled ? sigma * unit(rng) : 0.0; };
  const double dt = 1.0 / rates.imu_hz;
  const int sonar_every = std::max(1, static_cast<int>(std::llround(rates.imu_hz / rates.sonar_hz)));
  const Eigen::Vector3d mount(params.sonar_mount_xyz_m[0], params.sonar_mount_xyz_m[1], params.sonar_mount_xyz_m[2]);
  const Eigen::Quaterniond mount_q(params.sonar_mount_xyzw[3], params.sonar_mount_xyzw[0], params.sonar_mount_xyzw[1],
                                   params.sonar_mount_xyzw[2]);
  const Eigen::Vector3d beam = mount_q.normalized() * Eigen::Vector3d::UnitX();
  const auto sq = [](double v) { return v * v; };

  std::vector<Measurement> out;
  double yaw_offset = noise.yaw_offset0_rad;
  // Horizontal velocity error: first-order Gauss-Markov with the stationary sigma (white if tau = 0).
  const double phi = noise.velocity_correlation_s > 0.0 ? std::exp(-dt / noise.velocity_correlation_s) : 0.0;
  Eigen::Vector2d velocity_error = Eigen::Vector2d::Zero();
  const int64_t steps = std::llround((t1 - t0) / dt);
  for (int64_t k = 0; k <= steps; ++k)
  {
    const double t = t0 + k * dt;
    if (k > 0)
    {
      yaw_offset += n(noise.yaw_offset_drift_radps * std::sqrt(dt));
    }
    const Truth tr = trajectory(t);
    if (truth_out != nullptr)
    {
      truth_out->push_back(tr);
    }
    const Eigen::Matrix3d R = rotationFromRpy(tr.rpy(0), tr.rpy(1), tr.rpy(2));

    ImuMeasurement imu;
    imu.stamp_s = t;
    imu.orientation =
        quaternionFromRpy(Eigen::Vector3d(tr.rpy(0) + n(noise.tilt_sigma_rad), tr.rpy(1) + n(noise.tilt_sigma_rad),
                                          tr.rpy(2) + yaw_offset + n(noise.yaw_sigma_rad)));
    imu.orientation_cov =
        Eigen::Vector3d(sq(noise.tilt_sigma_rad), sq(noise.tilt_sigma_rad), sq(noise.yaw_sigma_rad)).asDiagonal();
    imu.gyro_radps =
        tr.gyro + Eigen::Vector3d(n(noise.gyro_sigma_radps), n(noise.gyro_sigma_radps), n(noise.gyro_sigma_radps));
    out.emplace_back(imu);

    AccelMeasurement acc;
    acc.stamp_s = t;
    acc.accel_mps2 = R.transpose() * (tr.a + Eigen::Vector3d(0.0, 0.0, params.gravity_mps2)) +
                     Eigen::Vector3d(n(noise.accel_sigma_mps2), n(noise.accel_sigma_mps2), n(noise.accel_sigma_mps2));
    acc.cov = Eigen::Matrix3d::Identity() * sq(noise.accel_sigma_mps2);
    out.emplace_back(acc);

    VelocityMeasurement vel;
    vel.stamp_s = t;
    const double c = std::cos(tr.rpy(2)), s = std::sin(tr.rpy(2));
    for (int i = 0; i < 2; ++i)
    {
      velocity_error(i) = k == 0 ? n(noise.velocity_sigma_mps)
                                 : phi * velocity_error(i) + std::sqrt(1.0 - phi * phi) * n(noise.velocity_sigma_mps);
    }
    vel.velocity_mps << c * tr.v.x() + s * tr.v.y() + velocity_error(0),
        -s * tr.v.x() + c * tr.v.y() + velocity_error(1), tr.v.z() + n(noise.velocity_sigma_mps);
    vel.cov = Eigen::Matrix3d::Identity() * sq(noise.velocity_sigma_mps);
    out.emplace_back(vel);

    if (k % sonar_every == 0)
    {
      SonarMeasurement sonar;
      sonar.stamp_s = t;
      const double floor_h = surface ? surface(tr.p.x(), tr.p.y()) : 0.0;
      const double cos_beam = -R.row(2).dot(beam);
      sonar.range_m = (tr.p.z() + R.row(2).dot(mount) - floor_h) / cos_beam + n(noise.sonar_sigma_m);
      sonar.min_range_m = 0.01;
      sonar.max_range_m = 6.0;
      out.emplace_back(sonar);
    }
  }
  return out;
}

PoseMeasurement makeFix(const Truth& truth, double sigma_xy_m, double sigma_yaw_rad, std::mt19937* rng)
{
  std::normal_distribution<double> unit(0.0, 1.0);
  const auto n = [&](double sigma) { return rng != nullptr ? sigma * unit(*rng) : 0.0; };
  PoseMeasurement fix;
  fix.stamp_s = truth.t;
  fix.position_m << truth.p.x() + n(sigma_xy_m), truth.p.y() + n(sigma_xy_m), truth.p.z();
  fix.orientation = quaternionFromRpy(Eigen::Vector3d(0.0, 0.0, truth.rpy(2) + n(sigma_yaw_rad)));
  fix.cov.setZero();
  fix.cov.diagonal() << sigma_xy_m * sigma_xy_m, sigma_xy_m * sigma_xy_m, 1e6, 1e6, 1e6, sigma_yaw_rad * sigma_yaw_rad;
  return fix;
}

EkfParams paramsFor(const Noise& noise, const Rates& rates)
{
  EkfParams p;
  p.velocity_sigma_mps = noise.velocity_sigma_mps;
  p.velocity_xy_correlation_s = noise.velocity_correlation_s;
  p.tilt_sigma_rad = noise.tilt_sigma_rad;
  p.imu_yaw_sigma_rad = noise.yaw_sigma_rad;
  p.accel_sigma_mps2 = noise.accel_sigma_mps2;
  p.sonar_sigma_m = noise.sonar_sigma_m;
  p.gyro_noise_radps = noise.gyro_sigma_radps * std::sqrt(1.0 / rates.imu_hz);
  p.yaw_offset_drift_radps = noise.yaw_offset_drift_radps;
  return p;
}

}  // namespace synthetic
}  // namespace ardrone_ekf
