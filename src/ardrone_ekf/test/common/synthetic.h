#ifndef ARDRONE_EKF_TEST_COMMON_SYNTHETIC_H
#define ARDRONE_EKF_TEST_COMMON_SYNTHETIC_H

#include <functional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "ardrone_ekf/measurements.h"
#include "ardrone_ekf/params.h"

namespace ardrone_ekf
{
namespace synthetic
{
// True motion of base_link in map at one instant: position, velocity, acceleration (map), attitude as
// roll/pitch/yaw (Z-Y-X) and the body rates a gyro would read.
struct Truth
{
  double t = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
};

using Trajectory = std::function<Truth(double t)>;

// The paper's 8-shape (two 6 m x 2 m loops, Figure 10) with a varying speed, altitude and yaw; the yaw
// swings across +-pi. Analytic derivatives, so the truth is exact at any t. One round = period_s.
Trajectory figureEight(double period_s = 30.0, double yaw_center_rad = M_PI - 0.3);

// Straight flight along map x at speed_mps, at the altitude z_of_t(t) (with its derivatives given by
// the same function through finite differences of 1e-4 s), constant yaw.
Trajectory straightLine(double speed_mps, double yaw_rad, std::function<double(double)> z_of_t);

// Sensor noise, all white Gaussian unless stated. Messages carry these variances as covariances, so the
// filter's measurement model is right; the gyro is an input, its density goes in EkfParams.
struct Noise
{
  bool enabled = false;
  double velocity_sigma_mps = 0.03;
  // Correlation time of the horizontal velocity error (first-order Gauss-Markov; 0 = white).
  double velocity_correlation_s = 0.0;
  double tilt_sigma_rad = 0.004;
  double yaw_sigma_rad = 0.004;
  double gyro_sigma_radps = 0.02;  // per sample
  double accel_sigma_mps2 = 0.8;
  double sonar_sigma_m = 0.01;
  double yaw_offset_drift_radps = 0.002;  // random walk of the onboard yaw origin (rad/sqrt(s))
  double yaw_offset0_rad = 1.0;           // onboard yaw minus map yaw at t = 0
  unsigned seed = 1;
};

struct Rates
{
  double imu_hz = 200.0;  // imu, accel and velocity
  double sonar_hz = 25.0;
};

// Surface height under the drone at (x, y) in map (0 = floor).
using Surface = std::function<double(double x, double y)>;

// Time-ordered measurements of trajectory over [t0, t1]: ImuMeasurement, AccelMeasurement and
// VelocityMeasurement (heading frame) at imu_hz, SonarMeasurement at sonar_hz (exact sonar model of the
// mount in params). truth_out (if given) receives the truth at every imu stamp.
std::vector<Measurement> simulate(const Trajectory& trajectory, double t0, double t1, const Noise& noise,
                                  const EkfParams& params, const Rates& rates = Rates(),
                                  const Surface& surface = Surface(), std::vector<Truth>* truth_out = nullptr);

// A fix of the truth (x, y, yaw with sigma_xy / sigma_yaw; z, roll, pitch unused), with noise drawn
// from rng if it is given.
PoseMeasurement makeFix(const Truth& truth, double sigma_xy_m, double sigma_yaw_rad, std::mt19937* rng);

// Parameters matched to a Noise (measurement fallbacks and gyro density).
EkfParams paramsFor(const Noise& noise, const Rates& rates = Rates());

}  // namespace synthetic
}  // namespace ardrone_ekf

#endif  // ARDRONE_EKF_TEST_COMMON_SYNTHETIC_H
