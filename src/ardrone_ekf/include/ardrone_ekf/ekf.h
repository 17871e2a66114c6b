#ifndef ARDRONE_EKF_EKF_H
#define ARDRONE_EKF_EKF_H

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ardrone_ekf/measurements.h"
#include "ardrone_ekf/params.h"
#include "ardrone_ekf/state.h"

namespace ardrone_ekf
{
// What one update did with a measurement.
enum class Outcome
{
  kApplied,      // fused
  kRejected,     // beyond its Mahalanobis gate, dropped
  kSurfaceStep,  // sonar: the surface under the drone changed (the surface state was re-set)
  kInvalid,      // NaN, bad covariance, out-of-range reading: refused
  kSkipped       // nothing to fuse (all components unused or switched off)
};

// What one prediction did.
enum class Prediction
{
  kUnchanged,  // the stamp is not after the state's: nothing to do
  kPredicted,  // propagated by the motion model
  kCoasted     // a gap longer than max_gap_s: velocity and acceleration forgotten, uncertainty inflated
};

struct UpdateResult
{
  Outcome outcome = Outcome::kSkipped;
  // Squared Mahalanobis distance of the innovation (0 if not computed).
  double mahalanobis_sq = 0.0;
  // Fused without its gate (gate recovery, see EkfParams::gate_recovery_s).
  bool forced = false;
  std::string message;
};

// The filter mathematics of section 3.2: prediction by eq. 3 and one measurement model per input.
// Stateless apart from its parameters: it works on a FilterState passed in, so the history
// (Estimator) can restore and replay states. All quantities in map / base_link, SI units.
class Ekf
{
public:
  // Throws std::invalid_argument if the parameters do not validate.
  explicit Ekf(const EkfParams& params);

  const EkfParams& params() const
  {
    return params_;
  }

  // Sonar mount in base_link: translation (m) and rotation; the beam is +x of the sonar frame.
  void setSonarMount(const Eigen::Vector3d& xyz_m, const Eigen::Quaterniond& rotation);

  // State at the initial pose of the parameters (roll = pitch = 0, at rest, surface = floor).
  FilterState initialState(double stamp_s) const;

  // Propagates to stamp_s by eq. 3 (p += v dt + a dt^2 / 2, v += a dt), attitude by the gyro rate
  // (the held one, or its mean with gyro_end_radps, the rate read at stamp_s, when given), with
  // white-jerk process noise; the yaw offset with its Gauss-Markov drift rate. A step longer than
  // max_gap_s coasts instead.
  Prediction predict(FilterState& s, double stamp_s, const Eigen::Vector3d* gyro_end_radps = nullptr) const;

  // predict() to the measurement's stamp, using an IMU measurement's own gyro as gyro_end_radps.
  Prediction predictTo(FilterState& s, const Measurement& m) const;

  // Fuses one measurement into s, which must already be predicted to the measurement's stamp. A
  // refused measurement (kInvalid) leaves s untouched.
  UpdateResult update(FilterState& s, const Measurement& m) const;

  // Sonar model: expected range along the beam for state s, and the cosine of the beam to the vertical.
  double expectedRange(const FilterState& s, double* beam_cos) const;

private:
  UpdateResult updateImu(FilterState& s, const ImuMeasurement& m, double gate_sigma) const;
  UpdateResult updateAccel(FilterState& s, const AccelMeasurement& m, double gate_sigma) const;
  UpdateResult updateVelocity(FilterState& s, const VelocityMeasurement& m, double gate_sigma) const;
  UpdateResult updateSonar(FilterState& s, const SonarMeasurement& m, double gate_sigma) const;
  UpdateResult updatePose(FilterState& s, const PoseMeasurement& m, double gate_sigma) const;

  EkfParams params_;
  Eigen::Vector3d sonar_xyz_m_;
  Eigen::Vector3d sonar_beam_;  // unit beam direction in base_link
  bool heading_velocity_ = true;
  bool velocityErrorStates() const
  {
    return params_.velocity_error_state && params_.velocity_xy_correlation_s > 0.0;
  }
};

}  // namespace ardrone_ekf

#endif  // ARDRONE_EKF_EKF_H
