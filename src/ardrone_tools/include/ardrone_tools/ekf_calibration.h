#ifndef ARDRONE_TOOLS_EKF_CALIBRATION_H
#define ARDRONE_TOOLS_EKF_CALIBRATION_H

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardrone_ekf/params.h"

namespace ardrone_tools
{
// One airborne navdata sample beside the truth (or, for the hover procedure without ground truth,
// beside "at rest": true velocity zero, true yaw constant). Velocities in the heading frame (x
// forward, y left, rotated by the true yaw), as /ardrone/velocity reports them.
struct NavSample
{
  double t_s = 0.0;
  Eigen::Vector2d v_reported_mps = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_true_mps = Eigen::Vector2d::Zero();
  double yaw_reported_rad = 0.0;  // onboard yaw (arbitrary origin)
  double yaw_true_rad = 0.0;
};

// One sonar echo and, where known, the range the EKF's sonar model expects at the true pose over the
// floor (NaN without ground truth).
struct SonarSample
{
  double t_s = 0.0;
  double range_m = 0.0;
  double expected_m = 0.0;
};

struct CalibrationData
{
  std::vector<NavSample> nav;  // time-ordered; a gap longer than 0.1 s starts a new segment
  std::vector<SonarSample> sonar;
  std::string source;
};

// A fitted value with an approximate 95 % interval; valid = false when the data do not allow it.
struct Estimate
{
  double value = 0.0;
  double low = 0.0;
  double high = 0.0;
  bool valid = false;
};

// The EKF's noise parameters as fitted from data (the keys of config/ekf.yaml they set):
// - velocity_sigma_mps: per-axis standard deviation of the horizontal velocity error;
// - velocity_xy_correlation_s: its correlation time, fitted so that the integrated error (what
//   dead reckoning accumulates) has the variance the EKF's inflation (1 + phi) / (1 - phi) assumes;
// - yaw_drift_rate_sigma_radps / yaw_drift_correlation_s: the Gauss-Markov rate of the onboard
//   yaw's drift, from the structure function of (onboard yaw - true yaw);
// - sonar_sigma_m: the echo's error against the EKF's sonar model at the true pose (robust: box
//   steps are outliers), or from second differences of the echo without ground truth.
struct NoiseFit
{
  Estimate velocity_sigma_mps;
  Estimate velocity_correlation_s;
  Estimate yaw_rate_sigma_radps;
  Estimate yaw_rate_correlation_s;
  Estimate yaw_noise_sigma_rad;  // short-term onboard-yaw noise (not an EKF key: reported only)
  Estimate sonar_sigma_m;
  double nav_duration_s = 0.0;
  size_t nav_samples = 0;
  size_t sonar_samples = 0;
  bool sonar_from_truth = false;
};

struct FitOptions
{
  double velocity_window_s = 2.0;  // integration window of the velocity error
  int blocks = 8;                  // contiguous blocks for the spread of the velocity and sonar fits
  double max_lag_fraction = 0.25;  // yaw structure function up to this fraction of the longest segment
};

// Fits the noise parameters. Throws std::invalid_argument when there are too few samples (fewer than
// 20 s of navdata).
NoiseFit fitNoise(const CalibrationData& data, const FitOptions& options = FitOptions());

// The fitted values written into a copy of `current`.
ardrone_ekf::EkfParams applyFit(const NoiseFit& fit, const ardrone_ekf::EkfParams& current);

// A table of fitted vs current values with the 95 % intervals.
std::string formatFit(const NoiseFit& fit, const ardrone_ekf::EkfParams& current);

// The YAML to load on top of config/ekf.yaml (only the fitted keys, each with its interval).
std::string fitYaml(const NoiseFit& fit, const std::string& source);

}  // namespace ardrone_tools

#endif  // ARDRONE_TOOLS_EKF_CALIBRATION_H
