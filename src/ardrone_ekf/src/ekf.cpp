#include "ardrone_ekf/ekf.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <type_traits>

#include <Eigen/Cholesky>

namespace ardrone_ekf
{
static_assert(std::is_same_v<std::variant_alternative_t<static_cast<int>(Input::kPose), Measurement>, PoseMeasurement>,
              "Input must follow the order of the Measurement variant");

namespace
{
constexpr int kMaxMeas = 6;
// With the velocity error as a state, the white part of the velocity noise, as a fraction of the variance.
constexpr double kVelocityWhiteFraction = 0.01;

double sq(double v)
{
  return v * v;
}
using MeasVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMeas, 1>;
using MeasMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeas, kMaxMeas>;
using MeasJac = Eigen::Matrix<double, Eigen::Dynamic, kStateSize, Eigen::RowMajor, kMaxMeas, kStateSize>;
using GainMat = Eigen::Matrix<double, kStateSize, Eigen::Dynamic, 0, kStateSize, kMaxMeas>;

// A component a message may measure: its index in the message covariance, the sigma used when the
// message gives none, and whether it is switched on.
struct Candidate
{
  int index;
  double fallback_sigma;
  bool enabled;
};

// The components of a message that will be fused, and their covariance.
struct Selection
{
  int count = 0;
  std::array<int, kMaxMeas> slot{};  // position of each fused component in the candidate list
  MeasMat R;
};

// Picks the fused components of a message covariance: unknown -> configured sigmas; a variance at or
// above `unused` -> not measured; a zero variance -> configured sigma. Returns "" or the reason the
// covariance is refused (NaN, negative variance, not symmetric positive definite).
std::string selectComponents(const Eigen::Ref<const Eigen::MatrixXd>& cov, std::initializer_list<Candidate> candidates,
                             double unused, Selection* out)
{
  const bool unknown = isUnknownCovariance(cov);
  std::array<Candidate, kMaxMeas> chosen{};
  std::array<bool, kMaxMeas> use_fallback{};
  int n = 0;
  int slot = 0;
  for (const Candidate& c : candidates)
  {
    const int this_slot = slot++;
    if (!c.enabled)
    {
      continue;
    }
    const double v = cov(c.index, c.index);
    if (!unknown)
    {
      for (int k = 0; k < cov.cols(); ++k)
      {
        if (std::isnan(cov(c.index, k)) || std::isnan(cov(k, c.index)))
        {
          return "covariance contains NaN";
        }
      }
      if (v >= unused)
      {
        continue;
      }
      if (v < 0.0)
      {
        std::ostringstream ss;
        ss << "negative variance " << v << " in covariance element (" << c.index << ", " << c.index << ")";
        return ss.str();
      }
    }
    use_fallback[n] = unknown || v == 0.0;
    out->slot[n] = this_slot;
    chosen[n++] = c;
  }
  out->count = n;
  out->R.setZero(n, n);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      if (use_fallback[i] || use_fallback[j])
      {
        out->R(i, j) = i == j ? chosen[i].fallback_sigma * chosen[i].fallback_sigma : 0.0;
      }
      else
      {
        out->R(i, j) = cov(chosen[i].index, chosen[j].index);
      }
    }
  }
  if (n == 0)
  {
    return "";
  }
  if (!out->R.allFinite())
  {
    return "covariance is not finite";
  }
  const double scale = out->R.cwiseAbs().maxCoeff();
  if ((out->R - out->R.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(scale, 1e-12))
  {
    return "covariance is not symmetric";
  }
  Eigen::LLT<MeasMat> llt(out->R);
  if (llt.info() != Eigen::Success)
  {
    return "covariance is not positive definite";
  }
  return "";
}

bool quaternionUsable(const Eigen::Quaterniond& q, std::string* why)
{
  if (!q.coeffs().allFinite())
  {
    *why = "orientation contains NaN or inf";
    return false;
  }
  const double n = q.norm();
  if (n < 0.5 || n > 1.5)
  {
    std::ostringstream ss;
    ss << "orientation quaternion has norm " << n << " (not a rotation)";
    *why = ss.str();
    return false;
  }
  return true;
}

void wrapAngles(StateVector& x)
{
  x(kRoll) = wrapAngle(x(kRoll));
  x(kPitch) = wrapAngle(x(kPitch));
  x(kYaw) = wrapAngle(x(kYaw));
  x(kYawOffset) = wrapAngle(x(kYawOffset));
}

// EKF update with a Mahalanobis gate; the innovation nu is already wrapped. Joseph form keeps P
// symmetric positive definite, and is the covariance of the error for any gain: with consider_heading,
// the heading states (yaw, yaw offset, its drift rate) are "consider" states of a Schmidt-Kalman update
// (their rows of the gain are zero; their covariance with the other states is still carried).
UpdateResult kalmanUpdate(FilterState& s, const MeasVec& nu, const MeasJac& H, const MeasMat& R, double gate_sigma,
                          bool consider_heading = false)
{
  UpdateResult result;
  const GainMat PHt = s.P * H.transpose();
  MeasMat S = H * PHt + R;
  S = 0.5 * (S + S.transpose()).eval();
  Eigen::LLT<MeasMat> llt(S);
  if (llt.info() != Eigen::Success)
  {
    result.outcome = Outcome::kInvalid;
    result.message = "innovation covariance is not positive definite";
    return result;
  }
  result.mahalanobis_sq = nu.dot(llt.solve(nu));
  if (!std::isfinite(result.mahalanobis_sq))
  {
    result.outcome = Outcome::kInvalid;
    result.message = "innovation is not finite";
    return result;
  }
  if (result.mahalanobis_sq > gate_sigma * gate_sigma)
  {
    result.outcome = Outcome::kRejected;
    std::ostringstream ss;
    ss << "Mahalanobis distance " << std::sqrt(result.mahalanobis_sq) << " sigma exceeds the gate of " << gate_sigma;
    result.message = ss.str();
    return result;
  }
  GainMat K = llt.solve(PHt.transpose()).transpose();
  if (consider_heading)
  {
    K.row(kYaw).setZero();
    K.row(kYawOffset).setZero();
    K.row(kYawOffsetRate).setZero();
  }
  s.x += K * nu;
  wrapAngles(s.x);
  StateMatrix IKH = StateMatrix::Identity();
  IKH.noalias() -= K * H;
  StateMatrix P = IKH * s.P * IKH.transpose();
  P.noalias() += K * R * K.transpose();
  s.P = 0.5 * (P + P.transpose());
  result.outcome = Outcome::kApplied;
  return result;
}

// Re-sets state element i to a value computed from the other states (Jacobian J, J(i) = 0) and a
// measurement with variance noise_var, with the covariance that follows from that.
void reinitializeState(FilterState& s, int i, double value, const Eigen::Matrix<double, 1, kStateSize>& J,
                       double noise_var)
{
  const Eigen::Matrix<double, 1, kStateSize> row = J * s.P;
  const double var = row.dot(J) + noise_var;
  s.x(i) = value;
  s.P.row(i) = row;
  s.P.col(i) = row.transpose();
  s.P(i, i) = var;
}
}  // namespace

Ekf::Ekf(const EkfParams& params) : params_(params)
{
  params_.validate();
  heading_velocity_ = params_.velocity_frame == "heading";
  const auto& t = params_.sonar_mount_xyz_m;
  const auto& q = params_.sonar_mount_xyzw;
  setSonarMount(Eigen::Vector3d(t[0], t[1], t[2]), Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
}

void Ekf::setSonarMount(const Eigen::Vector3d& xyz_m, const Eigen::Quaterniond& rotation)
{
  sonar_xyz_m_ = xyz_m;
  sonar_beam_ = rotation.normalized() * Eigen::Vector3d::UnitX();
}

FilterState Ekf::initialState(double stamp_s) const
{
  FilterState s;
  s.stamp_s = stamp_s;
  s.x.setZero();
  s.x(kPx) = params_.initial_pose[0];
  s.x(kPy) = params_.initial_pose[1];
  s.x(kPz) = params_.initial_pose[2];
  s.x(kYaw) = wrapAngle(params_.initial_pose[3]);
  StateVector d;
  d.segment<2>(kPx).setConstant(sq(params_.initial_sigma_xy_m));
  d(kPz) = sq(params_.initial_sigma_z_m);
  d.segment<3>(kVx).setConstant(sq(params_.initial_sigma_velocity_mps));
  d.segment<3>(kAx).setConstant(sq(params_.initial_sigma_accel_mps2));
  d.segment<2>(kRoll).setConstant(sq(params_.initial_sigma_tilt_rad));
  d(kYaw) = sq(params_.initial_sigma_yaw_rad);
  d(kYawOffset) = 1.0;  // replaced when the first onboard yaw arrives
  d(kSurface) = sq(params_.initial_sigma_surface_m);
  // Stationary: the drift rate is unknown (a floor keeps P positive definite when the drift is off).
  d(kYawOffsetRate) = std::max(sq(params_.yaw_drift_rate_sigma_radps), 1e-12);
  // Stationary as well (held at zero with a floor when the velocity error is not a state).
  d.segment<2>(kVelErrX).setConstant(velocityErrorStates() ? sq(params_.velocity_sigma_mps) : 1e-12);
  s.P = d.asDiagonal();
  s.velocity_error_var = -1.0;
  s.gyro_radps.setZero();
  s.yaw_offset_initialized = false;
  return s;
}

Prediction Ekf::predictTo(FilterState& s, const Measurement& m) const
{
  if (const auto* imu = std::get_if<ImuMeasurement>(&m))
  {
    if (imu->gyro_radps.allFinite())
    {
      return predict(s, imu->stamp_s, &imu->gyro_radps);
    }
  }
  return predict(s, stampOf(m));
}

Prediction Ekf::predict(FilterState& s, double stamp_s, const Eigen::Vector3d* gyro_end_radps) const
{
  const double dt = stamp_s - s.stamp_s;
  if (!(dt > 0.0))
  {
    return Prediction::kUnchanged;
  }
  s.stamp_s = stamp_s;
  // Yaw offset driven by its Gauss-Markov rate b (db = -b / tau dt + w): over dt, b' = phi b and the
  // offset gains tau (1 - phi) b; the rate's noise sigma^2 (1 - phi^2) (exact for b), integrated into
  // the offset as for a rate held over the step (dt^2 / 3, dt / 2).
  const double tau_b = params_.yaw_drift_correlation_s;
  const auto driftTransition = [&](double span, StateMatrix* F, StateMatrix* Q)
  {
    const double phi = std::exp(-span / tau_b);
    (*F)(kYawOffset, kYawOffsetRate) = tau_b * (1.0 - phi);
    (*F)(kYawOffsetRate, kYawOffsetRate) = phi;
    const double q = params_.yaw_drift_rate_sigma_radps * params_.yaw_drift_rate_sigma_radps * (1.0 - phi * phi);
    (*Q)(kYawOffsetRate, kYawOffsetRate) = q;
    (*Q)(kYawOffset, kYawOffsetRate) = (*Q)(kYawOffsetRate, kYawOffset) = q * span / 2.0;
    (*Q)(kYawOffset, kYawOffset) =
        q * span * span / 3.0 + params_.yaw_offset_drift_radps * params_.yaw_offset_drift_radps * span;
  };
  if (dt > params_.max_gap_s)
  {
    // Coast over a gap: do not extrapolate the motion, forget velocity and acceleration.
    const double span = std::min(dt, 10.0);
    const double speed = s.x.segment<3>(kVx).norm() + params_.initial_sigma_velocity_mps;
    s.x.segment<6>(kVx).setZero();
    s.P.middleRows<6>(kVx).setZero();
    s.P.middleCols<6>(kVx).setZero();
    for (int i = 0; i < 3; ++i)
    {
      s.P(kVx + i, kVx + i) = params_.initial_sigma_velocity_mps * params_.initial_sigma_velocity_mps;
      s.P(kAx + i, kAx + i) = params_.initial_sigma_accel_mps2 * params_.initial_sigma_accel_mps2;
      s.P(kPx + i, kPx + i) += (speed * span) * (speed * span);
      s.P(kRoll + i, kRoll + i) += params_.gyro_noise_radps * params_.gyro_noise_radps * span;
    }
    StateMatrix F = StateMatrix::Identity();
    StateMatrix Q = StateMatrix::Zero();
    driftTransition(span, &F, &Q);
    s.x = F * s.x;
    const StateMatrix P = F * s.P * F.transpose() + Q;
    s.P = 0.5 * (P + P.transpose());
    s.x(kYawOffset) = wrapAngle(s.x(kYawOffset));
    s.P(kSurface, kSurface) += params_.surface_drift_mps * params_.surface_drift_mps * span;
    if (velocityErrorStates())
    {
      // Far beyond its correlation time: the velocity error is a fresh draw.
      s.x.segment<2>(kVelErrX).setZero();
      s.P.middleRows<2>(kVelErrX).setZero();
      s.P.middleCols<2>(kVelErrX).setZero();
      const double var = s.velocity_error_var > 0.0 ? s.velocity_error_var : sq(params_.velocity_sigma_mps);
      s.P(kVelErrX, kVelErrX) = s.P(kVelErrY, kVelErrY) = var;
    }
    s.gyro_radps.setZero();
    return Prediction::kCoasted;
  }

  const double dt2 = dt * dt;
  StateMatrix F = StateMatrix::Identity();
  for (int i = 0; i < 3; ++i)
  {
    F(kPx + i, kVx + i) = dt;
    F(kPx + i, kAx + i) = 0.5 * dt2;
    F(kVx + i, kAx + i) = dt;
  }

  // Attitude kinematics: d(rpy)/dt = E(roll, pitch) * gyro.
  const double r = s.x(kRoll), p = s.x(kPitch);
  const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p);
  const double tp = sp / cp;
  const Eigen::Vector3d w =
      gyro_end_radps != nullptr ? Eigen::Vector3d(0.5 * (s.gyro_radps + *gyro_end_radps)) : s.gyro_radps;
  const double a = sr * w.y() + cr * w.z();  // d a / d roll = b
  const double b = cr * w.y() - sr * w.z();
  const Eigen::Vector3d rpy_rate(w.x() + tp * a, b, a / cp);
  const Eigen::Vector3d d_roll(tp * b, -a, b / cp);
  const Eigen::Vector3d d_pitch(a / (cp * cp), 0.0, a * sp / (cp * cp));
  F.block<3, 1>(kRoll, kRoll) += dt * d_roll;
  F.block<3, 1>(kRoll, kPitch) += dt * d_pitch;
  Eigen::Matrix3d E;
  E << 1.0, sr * tp, cr * tp, 0.0, cr, -sr, 0.0, sr / cp, cr / cp;

  // Eq. 3 for p, v (a constant), attitude by the gyro.
  const Eigen::Vector3d v = s.x.segment<3>(kVx);
  const Eigen::Vector3d acc = s.x.segment<3>(kAx);
  s.x.segment<3>(kPx) += v * dt + 0.5 * acc * dt2;
  s.x.segment<3>(kVx) += acc * dt;
  s.x.segment<3>(kRoll) += rpy_rate * dt;

  StateMatrix Q = StateMatrix::Zero();
  driftTransition(dt, &F, &Q);
  s.x(kYawOffset) += F(kYawOffset, kYawOffsetRate) * s.x(kYawOffsetRate);
  s.x(kYawOffsetRate) *= F(kYawOffsetRate, kYawOffsetRate);
  wrapAngles(s.x);
  if (velocityErrorStates())
  {
    // Gauss-Markov velocity error: e' = phi e, with the noise that keeps its variance stationary.
    const double phi = std::exp(-dt / params_.velocity_xy_correlation_s);
    const double var = s.velocity_error_var > 0.0 ? s.velocity_error_var : sq(params_.velocity_sigma_mps);
    for (int i = kVelErrX; i <= kVelErrY; ++i)
    {
      F(i, i) = phi;
      Q(i, i) = var * (1.0 - phi * phi);
      s.x(i) *= phi;
    }
  }

  for (int i = 0; i < 3; ++i)
  {
    const double q = i < 2 ? params_.jerk_noise_xy_mps3 * params_.jerk_noise_xy_mps3
                           : params_.jerk_noise_z_mps3 * params_.jerk_noise_z_mps3;
    const int pi = kPx + i, vi = kVx + i, ai = kAx + i;
    Q(pi, pi) = q * dt2 * dt2 * dt / 20.0;
    Q(pi, vi) = Q(vi, pi) = q * dt2 * dt2 / 8.0;
    Q(pi, ai) = Q(ai, pi) = q * dt2 * dt / 6.0;
    Q(vi, vi) = q * dt2 * dt / 3.0;
    Q(vi, ai) = Q(ai, vi) = q * dt2 / 2.0;
    Q(ai, ai) = q * dt;
  }
  if (!params_.heading_from_motion)
  {
    // The velocity and the accelerometer are measured in the heading (or body) frame, so the motion is
    // known in the frame of the estimated yaw: a yaw error turns the displacement by itself, p' = p +
    // Rz(yaw) (v_h dt + a_h dt^2 / 2). That is where the heading enters the dead reckoning (the motion
    // updates do not see it, see updateVelocity()).
    const Eigen::Vector3d step = v * dt + 0.5 * acc * dt2;
    F(kPx, kYaw) = -step.y();
    F(kPy, kYaw) = step.x();
  }
  Q.block<3, 3>(kRoll, kRoll) = E * E.transpose() * (params_.gyro_noise_radps * params_.gyro_noise_radps * dt);
  Q(kSurface, kSurface) = params_.surface_drift_mps * params_.surface_drift_mps * dt;

  StateMatrix P = F * s.P * F.transpose();
  P += Q;
  s.P = 0.5 * (P + P.transpose());
  return Prediction::kPredicted;
}

UpdateResult Ekf::update(FilterState& s, const Measurement& m) const
{
  const Input input = inputOf(m);
  const double gates[] = {params_.gate_attitude_sigma, params_.gate_accel_sigma, params_.gate_velocity_sigma,
                          params_.gate_sonar_sigma, params_.gate_pose_sigma};
  const double gate = gates[static_cast<int>(input)];
  double* rejected_since = input == Input::kPose ? nullptr : &s.rejected_since_s[static_cast<int>(input)];
  const bool force =
      rejected_since != nullptr && *rejected_since >= 0.0 && s.stamp_s - *rejected_since >= params_.gate_recovery_s;
  const double used_gate = force ? std::numeric_limits<double>::infinity() : gate;
  UpdateResult r = std::visit(
      [&](const auto& v) -> UpdateResult
      {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, ImuMeasurement>)
        {
          return updateImu(s, v, used_gate);
        }
        else if constexpr (std::is_same_v<T, AccelMeasurement>)
        {
          return updateAccel(s, v, used_gate);
        }
        else if constexpr (std::is_same_v<T, VelocityMeasurement>)
        {
          return updateVelocity(s, v, used_gate);
        }
        else if constexpr (std::is_same_v<T, SonarMeasurement>)
        {
          return updateSonar(s, v, used_gate);
        }
        else
        {
          return updatePose(s, v, used_gate);
        }
      },
      m);
  if (rejected_since == nullptr)
  {
    return r;
  }
  if (r.outcome == Outcome::kRejected)
  {
    if (*rejected_since < 0.0)
    {
      *rejected_since = s.stamp_s;
    }
  }
  else if (r.outcome == Outcome::kApplied || r.outcome == Outcome::kSurfaceStep)
  {
    if (force && r.mahalanobis_sq > gate * gate)
    {
      r.forced = true;
      std::ostringstream ss;
      ss << "fused without its gate (" << std::sqrt(r.mahalanobis_sq) << " sigma) after " << s.stamp_s - *rejected_since
         << " s of rejections";
      r.message = ss.str();
    }
    else
    {
      *rejected_since = -1.0;
    }
  }
  return r;
}

UpdateResult Ekf::updateImu(FilterState& s, const ImuMeasurement& m, double gate_sigma) const
{
  UpdateResult result;
  std::string why;
  if (!quaternionUsable(m.orientation, &why) || !m.gyro_radps.allFinite())
  {
    result.outcome = Outcome::kInvalid;
    result.message = why.empty() ? "angular velocity contains NaN or inf" : why;
    return result;
  }
  const Eigen::Vector3d rpy = rpyFromQuaternion(m.orientation);
  Selection sel;
  why = selectComponents(m.orientation_cov,
                         {{0, params_.tilt_sigma_rad, params_.fuse_tilt},
                          {1, params_.tilt_sigma_rad, params_.fuse_tilt},
                          {2, params_.imu_yaw_sigma_rad, params_.fuse_imu_yaw}},
                         params_.unused_variance, &sel);
  if (!why.empty())
  {
    result.outcome = Outcome::kInvalid;
    result.message = "orientation " + why;
    return result;
  }
  s.gyro_radps = m.gyro_radps;

  const bool yaw_selected = sel.count > 0 && sel.slot[sel.count - 1] == 2;
  if (yaw_selected && !params_.imu_yaw_sigma_from_message)
  {
    // The drift is in the yaw-offset states: the measurement noise is the white part only.
    const int k = sel.count - 1;
    sel.R.row(k).setZero();
    sel.R.col(k).setZero();
    sel.R(k, k) = params_.imu_yaw_sigma_rad * params_.imu_yaw_sigma_rad;
  }
  if (yaw_selected && !s.yaw_offset_initialized)
  {
    // The onboard yaw origin is arbitrary: the first one defines the offset to the map yaw.
    Eigen::Matrix<double, 1, kStateSize> J = Eigen::Matrix<double, 1, kStateSize>::Zero();
    J(kYaw) = -1.0;
    const int k = sel.count - 1;
    reinitializeState(s, kYawOffset, wrapAngle(rpy(2) - s.x(kYaw)), J, sel.R(k, k));
    s.yaw_offset_initialized = true;
    sel.count = k;
    sel.R.conservativeResize(k, k);
    result.message = "yaw offset initialised from the onboard yaw";
  }
  if (sel.count == 0)
  {
    result.outcome = result.message.empty() ? Outcome::kSkipped : Outcome::kApplied;
    return result;
  }
  MeasVec nu(sel.count);
  MeasJac H = MeasJac::Zero(sel.count, kStateSize);
  for (int i = 0; i < sel.count; ++i)
  {
    const int c = sel.slot[i];
    if (c == 2)
    {
      nu(i) = wrapAngle(rpy(2) - (s.x(kYaw) + s.x(kYawOffset)));
      H(i, kYaw) = 1.0;
      H(i, kYawOffset) = 1.0;
    }
    else
    {
      nu(i) = wrapAngle(rpy(c) - s.x(kRoll + c));
      H(i, kRoll + c) = 1.0;
    }
  }
  UpdateResult r = kalmanUpdate(s, nu, H, sel.R, gate_sigma);
  if (r.message.empty())
  {
    r.message = result.message;
  }
  return r;
}

UpdateResult Ekf::updateAccel(FilterState& s, const AccelMeasurement& m, double gate_sigma) const
{
  UpdateResult result;
  if (!m.accel_mps2.allFinite())
  {
    result.outcome = Outcome::kInvalid;
    result.message = "linear acceleration contains NaN or inf";
    return result;
  }
  Selection sel;
  const std::string why = selectComponents(m.cov,
                                           {{0, params_.accel_sigma_mps2, params_.fuse_accel},
                                            {1, params_.accel_sigma_mps2, params_.fuse_accel},
                                            {2, params_.accel_sigma_mps2, params_.fuse_accel}},
                                           params_.unused_variance, &sel);
  if (!why.empty())
  {
    result.outcome = Outcome::kInvalid;
    result.message = "linear acceleration " + why;
    return result;
  }
  if (sel.count == 0)
  {
    return result;
  }
  // The accelerometer is unreliable (paper, 3.2): whatever the message claims, its variance is at least
  // accel_sigma_mps2^2 (an onboard tilt error of a few mrad alone makes g look like 0.05 m/s^2 of motion).
  for (int i = 0; i < sel.count; ++i)
  {
    sel.R(i, i) = std::max(sel.R(i, i), params_.accel_sigma_mps2 * params_.accel_sigma_mps2);
  }
  // Specific force in base_link: f = R^T (a + g z).
  const double r = s.x(kRoll), p = s.x(kPitch), y = s.x(kYaw);
  const Eigen::Matrix3d R = rotationFromRpy(r, p, y);
  Eigen::Matrix3d dr, dp, dy;
  rotationDerivatives(r, p, y, &dr, &dp, &dy);
  const Eigen::Vector3d f_world = s.x.segment<3>(kAx) + Eigen::Vector3d(0.0, 0.0, params_.gravity_mps2);
  const Eigen::Vector3d f_pred = R.transpose() * f_world;
  Eigen::Matrix<double, 3, kStateSize> Hfull = Eigen::Matrix<double, 3, kStateSize>::Zero();
  Hfull.block<3, 3>(0, kAx) = R.transpose();
  Hfull.col(kRoll) = dr.transpose() * f_world;
  Hfull.col(kPitch) = dp.transpose() * f_world;
  if (params_.heading_from_motion)
  {
    Hfull.col(kYaw) = dy.transpose() * f_world;
  }
  MeasVec nu(sel.count);
  MeasJac H(sel.count, kStateSize);
  for (int i = 0; i < sel.count; ++i)
  {
    const int c = sel.slot[i];
    nu(i) = m.accel_mps2(c) - f_pred(c);
    H.row(i) = Hfull.row(c);
  }
  return kalmanUpdate(s, nu, H, sel.R, gate_sigma, !params_.heading_from_motion);
}

UpdateResult Ekf::updateVelocity(FilterState& s, const VelocityMeasurement& m, double gate_sigma) const
{
  UpdateResult result;
  if (!m.velocity_mps.allFinite())
  {
    result.outcome = Outcome::kInvalid;
    result.message = "velocity contains NaN or inf";
    return result;
  }
  Selection sel;
  const std::string why = selectComponents(m.cov,
                                           {{0, params_.velocity_sigma_mps, true},
                                            {1, params_.velocity_sigma_mps, true},
                                            {2, params_.velocity_sigma_mps, params_.fuse_velocity_z}},
                                           params_.unused_variance, &sel);
  if (!why.empty())
  {
    result.outcome = Outcome::kInvalid;
    result.message = "velocity " + why;
    return result;
  }
  if (sel.count == 0)
  {
    return result;
  }
  // Correlated horizontal error: inflate to the white noise of the same low-frequency power.
  const double interval_s = s.last_velocity_stamp_s >= 0.0 && s.stamp_s > s.last_velocity_stamp_s
                                ? std::min(0.1, std::max(1e-3, s.stamp_s - s.last_velocity_stamp_s))
                                : 0.005;
  s.last_velocity_stamp_s = s.stamp_s;
  // Sum of the autocorrelation of a first-order Gauss-Markov error sampled every interval_s:
  // (1 + phi) / (1 - phi), phi = exp(-interval / tau), about 1 + 2 tau / interval.
  const double phi =
      params_.velocity_xy_correlation_s > 0.0 ? std::exp(-interval_s / params_.velocity_xy_correlation_s) : 0.0;
  double inflation = (1.0 + phi) / (1.0 - phi);
  if (velocityErrorStates())
  {
    // The correlated error is the velocity_error states (stationary variance: the message's); what is
    // left as white measurement noise is a small floor (1 % of the variance) that keeps S well conditioned.
    double var = 0.0;
    int n_xy = 0;
    for (int i = 0; i < sel.count; ++i)
    {
      if (sel.slot[i] < 2)
      {
        var += sel.R(i, i);
        ++n_xy;
      }
    }
    if (n_xy > 0)
    {
      s.velocity_error_var = var / n_xy;
    }
    inflation = kVelocityWhiteFraction;
  }
  for (int i = 0; i < sel.count; ++i)
  {
    for (int j = 0; j < sel.count; ++j)
    {
      const double fi = sel.slot[i] < 2 ? inflation : 1.0, fj = sel.slot[j] < 2 ? inflation : 1.0;
      sel.R(i, j) *= std::sqrt(fi * fj);
    }
  }
  // Expected measurement and its Jacobian at the current state.
  const auto model = [this](const FilterState& st, Eigen::Vector3d* v_pred, Eigen::Matrix<double, 3, kStateSize>* Hfull)
  {
    const Eigen::Vector3d v = st.x.segment<3>(kVx);
    Hfull->setZero();
    if (heading_velocity_)
    {
      // Horizontal body frame: rotated by yaw only.
      const double c = std::cos(st.x(kYaw)), sn = std::sin(st.x(kYaw));
      *v_pred << c * v.x() + sn * v.y(), -sn * v.x() + c * v.y(), v.z();
      (*Hfull)(0, kVx) = c;
      (*Hfull)(0, kVy) = sn;
      (*Hfull)(0, kYaw) = v_pred->y();
      (*Hfull)(1, kVx) = -sn;
      (*Hfull)(1, kVy) = c;
      (*Hfull)(1, kYaw) = -v_pred->x();
      (*Hfull)(2, kVz) = 1.0;
    }
    else
    {
      const double r = st.x(kRoll), p = st.x(kPitch), y = st.x(kYaw);
      const Eigen::Matrix3d R = rotationFromRpy(r, p, y);
      Eigen::Matrix3d dr, dp, dy;
      rotationDerivatives(r, p, y, &dr, &dp, &dy);
      *v_pred = R.transpose() * v;
      Hfull->block<3, 3>(0, kVx) = R.transpose();
      Hfull->col(kRoll) = dr.transpose() * v;
      Hfull->col(kPitch) = dp.transpose() * v;
      Hfull->col(kYaw) = dy.transpose() * v;
    }
    if (!params_.heading_from_motion)
    {
      // The heading is not corrected by motion; the motion is then known in the frame of the estimated
      // yaw, and the yaw error enters where the motion is integrated (predict()). A yaw column here,
      // evaluated at estimates that every update moves, makes the unobservable rotation of the whole track
      // look observable: with the heading a consider state that spurious information still went into the
      // position, through the position-yaw covariance (ardrone_ekf README, "Consistency").
      Hfull->col(kYaw).setZero();
    }
    if (velocityErrorStates())
    {
      // The reported velocity carries its correlated error on top of the motion.
      v_pred->x() += st.x(kVelErrX);
      v_pred->y() += st.x(kVelErrY);
      (*Hfull)(0, kVelErrX) = 1.0;
      (*Hfull)(1, kVelErrY) = 1.0;
    }
  };
  // The horizontal and the vertical parts are gated separately: a vertical step (the touchdown) must not
  // hold up the horizontal dead reckoning.
  UpdateResult combined;
  for (int part = 0; part < 2; ++part)
  {
    std::array<int, 3> rows{};
    int n = 0;
    for (int i = 0; i < sel.count; ++i)
    {
      if ((sel.slot[i] == 2) == (part == 1))
      {
        rows[n++] = i;
      }
    }
    if (n == 0)
    {
      continue;
    }
    Eigen::Vector3d v_pred;
    Eigen::Matrix<double, 3, kStateSize> Hfull;
    model(s, &v_pred, &Hfull);
    MeasVec nu(n);
    MeasJac H(n, kStateSize);
    MeasMat R(n, n);
    for (int a = 0; a < n; ++a)
    {
      const int c = sel.slot[rows[a]];
      nu(a) = m.velocity_mps(c) - v_pred(c);
      H.row(a) = Hfull.row(c);
      for (int b = 0; b < n; ++b)
      {
        R(a, b) = sel.R(rows[a], rows[b]);
      }
    }
    const UpdateResult r = kalmanUpdate(s, nu, H, R, gate_sigma, !params_.heading_from_motion);
    combined.mahalanobis_sq = std::max(combined.mahalanobis_sq, r.mahalanobis_sq);
    if (r.outcome == Outcome::kInvalid || r.outcome == Outcome::kRejected)
    {
      combined.outcome = r.outcome;
      combined.message = (part == 0 ? "horizontal " : "vertical ") + r.message;
      if (r.outcome == Outcome::kInvalid)
      {
        return combined;
      }
    }
    else if (combined.outcome != Outcome::kRejected)
    {
      combined.outcome = Outcome::kApplied;
    }
  }
  return combined;
}

namespace
{
// The cosine that turns the sonar's height above the surface into its first echo's range: of the
// beam's tilt less the cone's half angle, 1 while the cone contains the vertical; and its derivative
// by the beam's cosine.
double sonarConeCos(double beam_cos, double cone_half_angle_rad, double* derivative)
{
  const double tilt = std::acos(std::clamp(beam_cos, -1.0, 1.0));
  if (tilt <= cone_half_angle_rad)
  {
    if (derivative != nullptr)
    {
      *derivative = 0.0;
    }
    return 1.0;
  }
  // cos(tilt - alpha) = c cos(alpha) + sin(tilt) sin(alpha), sin(tilt) = sqrt(1 - c^2).
  const double s = std::sqrt(std::max(1.0 - beam_cos * beam_cos, 1e-12));
  const double ca = std::cos(cone_half_angle_rad), sa = std::sin(cone_half_angle_rad);
  if (derivative != nullptr)
  {
    *derivative = ca - beam_cos * sa / s;
  }
  return beam_cos * ca + s * sa;
}
}  // namespace

double Ekf::expectedRange(const FilterState& s, double* beam_cos) const
{
  const Eigen::Matrix3d R = rotationFromRpy(s.x(kRoll), s.x(kPitch), s.x(kYaw));
  const double c = -R.row(2).dot(sonar_beam_);
  const double z_sonar = s.x(kPz) + R.row(2).dot(sonar_xyz_m_);
  if (beam_cos != nullptr)
  {
    *beam_cos = c;
  }
  return (z_sonar - s.x(kSurface)) / sonarConeCos(c, params_.sonar_cone_half_angle_rad, nullptr);
}

UpdateResult Ekf::updateSonar(FilterState& s, const SonarMeasurement& m, double gate_sigma) const
{
  UpdateResult result;
  if (!std::isfinite(m.range_m) || !std::isfinite(m.min_range_m) || !std::isfinite(m.max_range_m))
  {
    result.outcome = Outcome::kInvalid;
    result.message = "range or its limits are NaN or inf";
    return result;
  }
  if (m.range_m < m.min_range_m || m.range_m >= m.max_range_m || m.range_m <= 0.0)
  {
    std::ostringstream ss;
    ss << "range " << m.range_m << " m outside the sensor's interval [" << m.min_range_m << ", " << m.max_range_m
       << ")";
    result.outcome = Outcome::kInvalid;
    result.message = ss.str();
    return result;
  }
  const double r = s.x(kRoll), p = s.x(kPitch), y = s.x(kYaw);
  const Eigen::Matrix3d R = rotationFromRpy(r, p, y);
  Eigen::Matrix3d dr, dp, dy;
  rotationDerivatives(r, p, y, &dr, &dp, &dy);
  // Sonar height above map z = 0 and the cosine of the beam to the vertical (positive = looking down).
  const double z_sonar = s.x(kPz) + R.row(2).dot(sonar_xyz_m_);
  const double beam_cos = -R.row(2).dot(sonar_beam_);
  if (beam_cos < std::cos(params_.sonar_max_tilt_rad))
  {
    result.outcome = Outcome::kSkipped;
    result.message = "sonar beam tilted beyond sonar_max_tilt_rad";
    return result;
  }
  const double dz_dr = dr.row(2).dot(sonar_xyz_m_), dz_dp = dp.row(2).dot(sonar_xyz_m_);
  // The first echo comes from the part of the cone nearest the vertical: the range is the height over
  // the cosine of the beam's tilt less the cone's half angle (1 while the cone contains the vertical).
  double dcone_dc = 0.0;
  const double c = sonarConeCos(beam_cos, params_.sonar_cone_half_angle_rad, &dcone_dc);
  const double dc_dr = -dr.row(2).dot(sonar_beam_) * dcone_dc, dc_dp = -dp.row(2).dot(sonar_beam_) * dcone_dc;
  const double sigma2 = params_.sonar_sigma_m * params_.sonar_sigma_m;

  // r = (z_sonar - surface) / c, c the cone's cosine.
  const auto jacobian = [&](double height)
  {
    MeasJac H = MeasJac::Zero(1, kStateSize);
    H(0, kPz) = 1.0 / c;
    H(0, kSurface) = -1.0 / c;
    H(0, kRoll) = (dz_dr * c - height * dc_dr) / (c * c);
    H(0, kPitch) = (dz_dp * c - height * dc_dp) / (c * c);
    return H;
  };
  MeasMat Rm(1, 1);
  Rm(0, 0) = sigma2;
  MeasVec nu(1);
  nu(0) = m.range_m - (z_sonar - s.x(kSurface)) / c;
  const MeasJac H = jacobian(z_sonar - s.x(kSurface));
  result = kalmanUpdate(s, nu, H, Rm, gate_sigma);
  if (result.outcome != Outcome::kRejected || std::abs(nu(0)) < params_.sonar_step_min_m)
  {
    return result;
  }

  // A step of the reading: the surface under the drone changed (a box), not the altitude.
  if (params_.sonar_floor_snap)
  {
    FilterState floor = s;
    floor.x(kSurface) = 0.0;
    floor.release(kSurface, params_.initial_sigma_surface_m * params_.initial_sigma_surface_m);
    MeasVec nu0(1);
    nu0(0) = m.range_m - z_sonar / c;
    const UpdateResult r0 = kalmanUpdate(floor, nu0, jacobian(z_sonar), Rm, gate_sigma);
    if (r0.outcome == Outcome::kApplied)
    {
      s = floor;
      result.outcome = Outcome::kSurfaceStep;
      result.mahalanobis_sq = r0.mahalanobis_sq;
      std::ostringstream ss;
      ss << "sonar step of " << nu(0) << " m: surface back to the floor";
      result.message = ss.str();
      return result;
    }
  }
  Eigen::Matrix<double, 1, kStateSize> J = Eigen::Matrix<double, 1, kStateSize>::Zero();
  J(kPz) = 1.0;
  J(kRoll) = dz_dr - m.range_m * dc_dr;
  J(kPitch) = dz_dp - m.range_m * dc_dp;
  const double surface = z_sonar - m.range_m * c;
  const double step = surface - s.x(kSurface);
  reinitializeState(s, kSurface, surface, J, c * c * sigma2);
  result.outcome = Outcome::kSurfaceStep;
  std::ostringstream ss;
  ss << "sonar step: surface under the drone changed by " << step << " m to " << surface << " m";
  result.message = ss.str();
  return result;
}

UpdateResult Ekf::updatePose(FilterState& s, const PoseMeasurement& m, double gate_sigma) const
{
  UpdateResult result;
  std::string why;
  if (!m.position_m.allFinite())
  {
    result.outcome = Outcome::kInvalid;
    result.message = "position contains NaN or inf";
    return result;
  }
  if (!quaternionUsable(m.orientation, &why))
  {
    result.outcome = Outcome::kInvalid;
    result.message = why;
    return result;
  }
  Selection sel;
  why = selectComponents(
      m.cov,
      {{0, params_.pose_sigma_xy_m, true}, {1, params_.pose_sigma_xy_m, true}, {5, params_.pose_sigma_yaw_rad, true}},
      params_.unused_variance, &sel);
  if (!why.empty())
  {
    result.outcome = Outcome::kInvalid;
    result.message = "pose " + why;
    return result;
  }
  if (sel.count == 0)
  {
    result.message = "fix has no component with a variance below unused_variance";
    return result;
  }
  const double yaw = rpyFromQuaternion(m.orientation)(2);
  MeasVec nu(sel.count);
  MeasJac H = MeasJac::Zero(sel.count, kStateSize);
  for (int i = 0; i < sel.count; ++i)
  {
    switch (sel.slot[i])
    {
      case 0:
        nu(i) = m.position_m.x() - s.x(kPx);
        H(i, kPx) = 1.0;
        break;
      case 1:
        nu(i) = m.position_m.y() - s.x(kPy);
        H(i, kPy) = 1.0;
        break;
      default:
        nu(i) = wrapAngle(yaw - s.x(kYaw));
        H(i, kYaw) = 1.0;
        break;
    }
  }
  return kalmanUpdate(s, nu, H, sel.R, gate_sigma);
}

}  // namespace ardrone_ekf
