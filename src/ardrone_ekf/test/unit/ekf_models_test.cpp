// Unit tests of the filter mathematics: angles, prediction (eq. 3), each measurement model, covariance
// handling. Exact answers are derived by hand in the comments.
#include <cmath>

#include <gtest/gtest.h>

#include "ardrone_ekf/ekf.h"

namespace ardrone_ekf
{
namespace
{
Eigen::Quaterniond quat(double roll, double pitch, double yaw)
{
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

EkfParams baseParams()
{
  EkfParams p;
  p.initial_pose = {{1.0, 2.0, 0.8, 0.3}};
  return p;
}

ImuMeasurement imuAt(double t, double roll, double pitch, double yaw)
{
  ImuMeasurement m;
  m.stamp_s = t;
  m.orientation = quat(roll, pitch, yaw);
  m.orientation_cov = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();
  return m;
}
}  // namespace

TEST(Angles, WrapToHalfOpenInterval)
{
  EXPECT_NEAR(wrapAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-3.0 * M_PI / 2.0), M_PI / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-15);
  EXPECT_NEAR(wrapAngle(2.0 * M_PI + 0.1), 0.1, 1e-12);
}

TEST(Angles, RotationMatchesEigenAndDerivativesMatchFiniteDifferences)
{
  const double r = 0.3, p = -0.2, y = 2.9;
  const Eigen::Matrix3d R = rotationFromRpy(r, p, y);
  EXPECT_TRUE(R.isApprox(quat(r, p, y).toRotationMatrix(), 1e-12));
  Eigen::Matrix3d dr, dp, dy;
  rotationDerivatives(r, p, y, &dr, &dp, &dy);
  const double h = 1e-6;
  EXPECT_TRUE(dr.isApprox((rotationFromRpy(r + h, p, y) - rotationFromRpy(r - h, p, y)) / (2 * h), 1e-8));
  EXPECT_TRUE(dp.isApprox((rotationFromRpy(r, p + h, y) - rotationFromRpy(r, p - h, y)) / (2 * h), 1e-8));
  EXPECT_TRUE(dy.isApprox((rotationFromRpy(r, p, y + h) - rotationFromRpy(r, p, y - h)) / (2 * h), 1e-8));
  const Eigen::Vector3d rpy = rpyFromQuaternion(quat(r, p, y));
  EXPECT_NEAR(rpy(0), r, 1e-12);
  EXPECT_NEAR(rpy(1), p, 1e-12);
  EXPECT_NEAR(rpy(2), y, 1e-12);
}

TEST(Predict, ConstantAccelerationFollowsEquation3Exactly)
{
  Ekf ekf(baseParams());
  FilterState s = ekf.initialState(10.0);
  s.x.segment<3>(kVx) << 0.5, -0.2, 0.1;
  s.x.segment<3>(kAx) << 0.3, 0.4, -0.1;
  const Eigen::Vector3d p0 = s.position(), v0 = s.velocity(), a0 = s.x.segment<3>(kAx);
  ASSERT_EQ(ekf.predict(s, 10.4), Prediction::kPredicted);
  const double dt = 0.4;
  EXPECT_TRUE(s.position().isApprox(p0 + v0 * dt + 0.5 * a0 * dt * dt, 1e-14));
  EXPECT_TRUE(s.velocity().isApprox(v0 + a0 * dt, 1e-14));
  EXPECT_DOUBLE_EQ(s.stamp_s, 10.4);
  // The covariance stays symmetric positive definite and grows.
  EXPECT_LT((s.P - s.P.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(Eigen::LLT<StateMatrix>(s.P).info(), Eigen::Success);
  EXPECT_GT(s.P(kPx, kPx), ekf.initialState(0).P(kPx, kPx));
}

// The yaw offset integrates a Gauss-Markov drift rate: without measurements its variance after t is
// 2 sigma^2 tau^2 (t / tau - 1 + exp(-t / tau)) + q^2 t, from (sigma t)^2 early to a random walk late.
TEST(Predict, YawOffsetVarianceFollowsTheGaussMarkovDriftIntegral)
{
  EkfParams params = baseParams();
  params.yaw_drift_rate_sigma_radps = 0.0005;
  params.yaw_drift_correlation_s = 60.0;
  params.yaw_offset_drift_radps = 0.001;
  Ekf ekf(params);
  FilterState s = ekf.initialState(0.0);
  const double p0 = s.P(kYawOffset, kYawOffset);
  const double sig = params.yaw_drift_rate_sigma_radps, tau = params.yaw_drift_correlation_s;
  double t = 0.0;
  for (double check : {1.0, 10.0, 60.0, 600.0})
  {
    while (t < check - 1e-9)
    {
      t += 0.005;
      ASSERT_EQ(ekf.predict(s, t), Prediction::kPredicted);
    }
    const double expected = 2.0 * sig * sig * tau * tau * (t / tau - 1.0 + std::exp(-t / tau)) +
                            params.yaw_offset_drift_radps * params.yaw_offset_drift_radps * t;
    EXPECT_NEAR(s.P(kYawOffset, kYawOffset) - p0, expected, 1e-3 * expected) << "t = " << t;
    EXPECT_NEAR(s.P(kYawOffsetRate, kYawOffsetRate), sig * sig, 1e-12);
  }
  // A known drift rate decays with tau and moves the offset by its integral.
  s.x(kYawOffsetRate) = 0.001;
  s.x(kYawOffset) = 0.0;
  ekf.predict(s, t + 30.0 * 0.1);
  EXPECT_NEAR(s.x(kYawOffsetRate), 0.001 * std::exp(-3.0 / tau), 1e-12);
  EXPECT_NEAR(s.x(kYawOffset), 0.001 * tau * (1.0 - std::exp(-3.0 / tau)), 1e-12);
  // Coasting over a gap propagates the drift the same way.
  FilterState g = ekf.initialState(0.0);
  const double before = g.P(kYawOffset, kYawOffset);
  EXPECT_EQ(ekf.predict(g, 5.0), Prediction::kCoasted);
  EXPECT_NEAR(g.P(kYawOffset, kYawOffset) - before,
              2.0 * sig * sig * tau * tau * (5.0 / tau - 1.0 + std::exp(-5.0 / tau)) +
                  params.yaw_offset_drift_radps * params.yaw_offset_drift_radps * 5.0,
              2e-3 * (sig * sig * 25.0));
}

TEST(Predict, YawErrorTurnsTheDisplacement)
{
  // The motion is measured in the frame of the estimated yaw: a yaw error turns the displacement, so
  // the position-yaw covariance comes from the prediction, J v t var(yaw) (J: a quarter turn).
  EkfParams params = baseParams();
  params.initial_sigma_yaw_rad = 0.1;
  Ekf ekf(params);
  FilterState s = ekf.initialState(0.0);
  const double yaw = params.initial_pose[3];
  s.x(kVx) = std::cos(yaw);
  s.x(kVy) = std::sin(yaw);
  for (int i = 1; i <= 200; ++i)
  {
    ASSERT_EQ(ekf.predict(s, 0.005 * i), Prediction::kPredicted);
  }
  const double var = 0.1 * 0.1;
  EXPECT_NEAR(s.P(kPx, kYaw), -std::sin(yaw) * var, 0.03 * var);
  EXPECT_NEAR(s.P(kPy, kYaw), std::cos(yaw) * var, 0.03 * var);
  // With the heading corrected by the motion updates instead, the prediction has no such term.
  params.heading_from_motion = true;
  const Ekf from_motion(params);
  FilterState m = from_motion.initialState(0.0);
  m.x = s.x;
  m.x.segment<3>(kPx) = Eigen::Vector3d(1.0, 2.0, 0.8);
  for (int i = 1; i <= 200; ++i)
  {
    ASSERT_EQ(from_motion.predict(m, 0.005 * i), Prediction::kPredicted);
  }
  EXPECT_NEAR(m.P(kPy, kYaw), 0.0, 1e-12);
}

TEST(Velocity, MotionUpdatesDoNotDependOnTheYawUncertainty)
{
  // The velocity and accelerometer models have no yaw column: how uncertain the heading is must not
  // change what they do to the other states (the heading is unobservable from them; a yaw column
  // evaluated at moving estimates made it look observable and moved the position).
  FilterState after[2];
  for (int k = 0; k < 2; ++k)
  {
    EkfParams params = baseParams();
    params.initial_sigma_yaw_rad = k == 0 ? 0.001 : 0.2;
    params.velocity_error_state = true;
    Ekf ekf(params);
    FilterState s = ekf.initialState(0.0);
    s.x(kVx) = 1.0;
    for (int i = 1; i <= 100; ++i)
    {
      ASSERT_EQ(ekf.predict(s, 0.005 * i), Prediction::kPredicted);
      VelocityMeasurement v;
      v.stamp_s = 0.005 * i;
      v.velocity_mps = Eigen::Vector3d(std::cos(0.3) + 0.05, -std::sin(0.3) + 0.04, 0.0);
      v.cov = Eigen::Vector3d(1e-3, 1e-3, 1e-4).asDiagonal();
      ASSERT_EQ(ekf.update(s, v).outcome, Outcome::kApplied);
      AccelMeasurement a;
      a.stamp_s = v.stamp_s;
      a.accel_mps2 = Eigen::Vector3d(0.3, -0.2, params.gravity_mps2);
      ASSERT_EQ(ekf.update(s, a).outcome, Outcome::kApplied);
    }
    after[k] = s;
  }
  for (int i : {kPx, kPy, kVx, kVy, kAx, kAy, kVelErrX, kVelErrY})
  {
    EXPECT_NEAR(after[0].x(i), after[1].x(i), 1e-7) << "state " << i;
    if (i != kPx && i != kPy)
    {
      EXPECT_NEAR(after[0].P(i, i), after[1].P(i, i), 1e-7 * after[0].P(i, i)) << "state " << i;
    }
  }
  // The yaw uncertainty still reaches the position, through the prediction.
  EXPECT_GT(after[1].P(kPy, kPy), after[0].P(kPy, kPy) + 1e-4);
}

TEST(Predict, GyroRotatesAttitudeAndWrapsYaw)
{
  Ekf ekf(baseParams());
  FilterState s = ekf.initialState(0.0);
  s.x(kYaw) = M_PI - 0.05;
  s.gyro_radps << 0.0, 0.0, 1.0;  // level: yaw rate = gyro z
  ekf.predict(s, 0.1);
  EXPECT_NEAR(s.x(kYaw), -M_PI + 0.05, 1e-12);
}

TEST(Predict, LongGapCoastsInsteadOfExtrapolating)
{
  EkfParams params = baseParams();
  params.max_gap_s = 1.0;
  Ekf ekf(params);
  FilterState s = ekf.initialState(0.0);
  s.x(kVx) = 1.0;
  EXPECT_EQ(ekf.predict(s, 1e6), Prediction::kCoasted);
  EXPECT_DOUBLE_EQ(s.x(kPx), 1.0);
  EXPECT_DOUBLE_EQ(s.x(kVx), 0.0);
  EXPECT_TRUE(s.P.allFinite());
  EXPECT_GT(s.P(kPx, kPx), 1.0);
}

TEST(Velocity, HeadingFrameIsRotatedByYaw)
{
  // Yaw 0.3 rad: a heading-frame velocity (1, 0) is (cos 0.3, sin 0.3) in map.
  EkfParams params = baseParams();
  params.initial_sigma_velocity_mps = 1.0;
  Ekf ekf(params);
  FilterState s = ekf.initialState(0.0);
  VelocityMeasurement m;
  m.velocity_mps << 1.0, 0.0, 0.0;
  m.cov = Eigen::Matrix3d::Identity() * 1e-8;
  ASSERT_EQ(ekf.update(s, m).outcome, Outcome::kApplied);
  EXPECT_NEAR(s.x(kVx), std::cos(0.3), 1e-4);
  EXPECT_NEAR(s.x(kVy), std::sin(0.3), 1e-4);
  EXPECT_NEAR(s.x(kVz), 0.0, 1e-6);
}

TEST(Velocity, CorrelatedErrorStateIsGaussMarkovAndExplainsTheReading)
{
  EkfParams params = baseParams();
  params.velocity_error_state = true;
  params.velocity_xy_correlation_s = 0.05;
  params.velocity_sigma_mps = 0.04;
  Ekf ekf(params);
  FilterState s = ekf.initialState(0.0);
  // Stationary at the configured sigma; a known error decays with the correlation time.
  EXPECT_NEAR(s.P(kVelErrX, kVelErrX), 0.04 * 0.04, 1e-15);
  s.x(kVelErrX) = 0.02;
  ASSERT_EQ(ekf.predict(s, 0.1), Prediction::kPredicted);
  EXPECT_NEAR(s.x(kVelErrX), 0.02 * std::exp(-0.1 / 0.05), 1e-12);
  EXPECT_NEAR(s.P(kVelErrY, kVelErrY), 0.04 * 0.04, 1e-12);
  // The reading is velocity plus error: the innovation is shared between them by their variances, and
  // the message's horizontal variance becomes the error's stationary variance.
  VelocityMeasurement m;
  m.stamp_s = 0.1;
  m.velocity_mps = Eigen::Vector3d(0.1, 0.0, 0.0);
  m.cov = Eigen::Vector3d(0.03 * 0.03, 0.03 * 0.03, 1e-4).asDiagonal();
  FilterState before = s;
  ASSERT_EQ(ekf.update(s, m).outcome, Outcome::kApplied);
  EXPECT_NEAR(s.velocity_error_var, 0.03 * 0.03, 1e-15);
  const double dv = s.x(kVx) - before.x(kVx), de = s.x(kVelErrX) - before.x(kVelErrX);
  EXPECT_GT(dv, 0.0);
  EXPECT_GT(de, 0.0);
  // Predicted reading after the update is close to the measurement (white part: 1 % of the variance).
  const double c = std::cos(s.x(kYaw)), sn = std::sin(s.x(kYaw));
  EXPECT_NEAR(c * s.x(kVx) + sn * s.x(kVy) + s.x(kVelErrX), 0.1, 0.02);
  // Off (the default): the states stay at zero.
  FilterState off = Ekf(baseParams()).initialState(0.0);
  EXPECT_LT(off.P(kVelErrX, kVelErrX), 1e-11);
}

TEST(Velocity, BodyFrameIsRotatedByTheFullAttitude)
{
  // Pitch 0.2 (nose down with REP-103 pitch > 0): body x forward (1, 0, 0) is (cos 0.2, 0, -sin 0.2) in map.
  EkfParams params = baseParams();
  params.initial_pose = {{0.0, 0.0, 1.0, 0.0}};
  params.velocity_frame = "body";
  params.initial_sigma_velocity_mps = 1.0;
  params.initial_sigma_tilt_rad = 1e-4;
  Ekf ekf(params);
  FilterState s = ekf.initialState(0.0);
  s.x(kPitch) = 0.2;
  VelocityMeasurement m;
  m.velocity_mps << 1.0, 0.0, 0.0;
  m.cov = Eigen::Matrix3d::Identity() * 1e-8;
  ASSERT_EQ(ekf.update(s, m).outcome, Outcome::kApplied);
  EXPECT_NEAR(s.x(kVx), std::cos(0.2), 1e-3);
  EXPECT_NEAR(s.x(kVz), -std::sin(0.2), 1e-3);
}

TEST(Velocity, UnknownCovarianceUsesConfiguredSigma)
{
  EkfParams params = baseParams();
  params.velocity_sigma_mps = 0.1;
  Ekf ekf(params);
  VelocityMeasurement unknown;
  unknown.velocity_mps << 0.2, 0.0, 0.0;
  VelocityMeasurement minus_one = unknown;
  minus_one.cov(0, 0) = -1.0;
  VelocityMeasurement explicit_cov = unknown;
  explicit_cov.cov = Eigen::Matrix3d::Identity() * 0.01;
  FilterState a = ekf.initialState(0.0), b = a, c = a;
  ASSERT_EQ(ekf.update(a, unknown).outcome, Outcome::kApplied);
  ASSERT_EQ(ekf.update(b, minus_one).outcome, Outcome::kApplied);
  ASSERT_EQ(ekf.update(c, explicit_cov).outcome, Outcome::kApplied);
  EXPECT_TRUE(a.x.isApprox(c.x, 1e-12));
  EXPECT_TRUE(a.P.isApprox(c.P, 1e-12));
  EXPECT_TRUE(b.P.isApprox(c.P, 1e-12));
}

TEST(Velocity, NanAndBadCovarianceAreRefusedWithAReason)
{
  Ekf ekf(baseParams());
  FilterState s = ekf.initialState(0.0);
  const FilterState before = s;
  VelocityMeasurement nan;
  nan.velocity_mps << std::nan(""), 0.0, 0.0;
  UpdateResult r = ekf.update(s, nan);
  EXPECT_EQ(r.outcome, Outcome::kInvalid);
  EXPECT_NE(r.message.find("NaN"), std::string::npos) << r.message;

  VelocityMeasurement not_pd;
  not_pd.cov << 0.01, 0.02, 0.0, 0.02, 0.01, 0.0, 0.0, 0.0, 0.01;  // eigenvalue -0.01
  r = ekf.update(s, not_pd);
  EXPECT_EQ(r.outcome, Outcome::kInvalid);
  EXPECT_NE(r.message.find("positive definite"), std::string::npos) << r.message;

  VelocityMeasurement negative;
  negative.cov = Eigen::Matrix3d::Identity() * 0.01;
  negative.cov(1, 1) = -0.01;
  r = ekf.update(s, negative);
  EXPECT_EQ(r.outcome, Outcome::kInvalid);
  EXPECT_NE(r.message.find("negative variance"), std::string::npos) << r.message;
  EXPECT_EQ(s.x, before.x);
  EXPECT_EQ(s.P, before.P);
}

TEST(Velocity, VerticalStepDoesNotHoldUpTheHorizontalPart)
{
  // At touchdown the vertical speed stops within a sample: that part is rejected, the horizontal fused.
  Ekf ekf(baseParams());
  FilterState s = ekf.initialState(0.0);
  s.x(kVz) = -0.4;
  VelocityMeasurement m;
  m.velocity_mps << 0.05, 0.0, 0.0;
  m.cov = Eigen::Matrix3d::Identity() * 1e-4;
  const UpdateResult r = ekf.update(s, m);
  EXPECT_EQ(r.outcome, Outcome::kRejected);
  EXPECT_NE(r.message.find("vertical"), std::string::npos) << r.message;
  EXPECT_DOUBLE_EQ(s.x(kVz), -0.4);
  EXPECT_GT(s.x(kVx), 0.01);
}

TEST(Imu, FirstOnboardYawDefinesTheOffsetThenTiltIsFused)
{
  EkfParams p = baseParams();
  p.imu_yaw_sigma_from_message = true;  // the message's yaw variance, 1e-6
  Ekf ekf(p);
  FilterState s = ekf.initialState(0.0);
  // Onboard yaw = map yaw (0.3) + an arbitrary origin of 2.0 rad.
  ImuMeasurement m = imuAt(0.0, 0.05, -0.04, 2.3);
  const UpdateResult r = ekf.update(s, m);
  ASSERT_EQ(r.outcome, Outcome::kApplied);
  EXPECT_TRUE(s.yaw_offset_initialized);
  EXPECT_NEAR(s.x(kYawOffset), 2.0, 1e-9);
  EXPECT_NEAR(s.x(kYaw), 0.3, 1e-9);
  EXPECT_NEAR(s.x(kRoll), 0.05, 1e-3);
  EXPECT_NEAR(s.x(kPitch), -0.04, 1e-3);
  // 0.1 s later the onboard yaw has turned by 0.01: the gyro noise (0.02^2 * 0.1 rad^2) makes that a turn
  // of the drone, not of the onboard origin (drift 0.002^2 * 0.1 rad^2): the map yaw takes 94% of it.
  ekf.predict(s, 0.1);
  ASSERT_EQ(ekf.update(s, imuAt(0.1, 0.05, -0.04, 2.31)).outcome, Outcome::kApplied);
  // Prior of yaw + offset: gyro 4e-5 / cos^2(pitch) + drift 4e-7 + the first reading's 1e-6; this one's 1e-6.
  const double turn_var = 4e-5 / (std::cos(0.04) * std::cos(0.04));
  EXPECT_NEAR(s.x(kYaw), 0.3 + 0.01 * turn_var / (turn_var + 4e-7 + 2e-6), 1e-5);
  EXPECT_NEAR(s.x(kYawOffset), 2.0, 1e-3);
}

// By default the message's yaw variance (the publisher's whole uncertainty, drift included) is replaced
// by imu_yaw_sigma_rad: the drift is the filter's own yaw-offset state.
TEST(Imu, MessageYawVarianceIsReplacedByTheWhiteNoiseSigma)
{
  EkfParams p = baseParams();
  p.imu_yaw_sigma_rad = 0.02;
  Ekf ekf(p);
  FilterState s = ekf.initialState(0.0);
  const double yaw_var = s.P(kYaw, kYaw);
  ImuMeasurement m = imuAt(0.0, 0.0, 0.0, 1.5);
  m.orientation_cov(2, 2) = 0.09;  // 0.3 rad, as if a long drift were included
  ASSERT_EQ(ekf.update(s, m).outcome, Outcome::kApplied);
  EXPECT_NEAR(s.P(kYawOffset, kYawOffset), yaw_var + 0.02 * 0.02, 1e-12);
}

TEST(Imu, HugeYawVarianceMeansYawIsNotMeasured)
{
  Ekf ekf(baseParams());
  FilterState s = ekf.initialState(0.0);
  ImuMeasurement m = imuAt(0.0, 0.0, 0.0, 1.5);
  m.orientation_cov(2, 2) = 1e5;  // ardrone_autonomy's habit
  ASSERT_EQ(ekf.update(s, m).outcome, Outcome::kApplied);
  EXPECT_FALSE(s.yaw_offset_initialized);
  EXPECT_NEAR(s.x(kYaw), 0.3, 1e-12);
}

TEST(Accel, LevelHoverReadingGravityLeavesAccelerationZero)
{
  Ekf ekf(baseParams());
  FilterState s = ekf.initialState(0.0);
  AccelMeasurement m;
  m.accel_mps2 << 0.0, 0.0, 9.80665;
  ASSERT_EQ(ekf.update(s, m).outcome, Outcome::kApplied);
  EXPECT_NEAR(s.x.segment<3>(kAx).norm(), 0.0, 1e-12);
  // An accelerometer reading of 1 m/s^2 forward moves the acceleration state only a little: its
  // variance (1.5^2) is large against the prior (0.5^2), and a pitch of the prior (0.05^2, seen through
  // g) explains part of it: gain 0.25 / (0.25 + g^2 0.0025 + 2.25) along the heading (yaw 0.3).
  m.accel_mps2 << 1.0, 0.0, 9.80665;
  FilterState t = ekf.initialState(0.0);
  ASSERT_EQ(ekf.update(t, m).outcome, Outcome::kApplied);
  const double gain = 0.25 / (0.25 + 9.80665 * 9.80665 * 0.0025 + 2.25);
  EXPECT_NEAR(t.x(kAx), gain * std::cos(0.3), 1e-9);
  EXPECT_NEAR(t.x(kAy), gain * std::sin(0.3), 1e-9);
  // A message claiming a precise accelerometer (0.1 m/s^2) still gets the 1.5 m/s^2 floor.
  AccelMeasurement precise = m;
  precise.cov = Eigen::Matrix3d::Identity() * 0.01;
  FilterState u = ekf.initialState(0.0);
  ASSERT_EQ(ekf.update(u, precise).outcome, Outcome::kApplied);
  EXPECT_NEAR(u.x(kAx), gain * std::cos(0.3), 1e-9);
}

TEST(Sonar, TiltedBeamAndMountAreCompensated)
{
  // Roll 0.2: the sonar (0.03 m below base_link) sits at z - 0.03 cos 0.2; its beam is tilted 0.2
  // from the vertical, so a floor at 0 is seen at range (z - 0.03 cos 0.2) / cos 0.2.
  EkfParams params = baseParams();
  params.initial_pose = {{0.0, 0.0, 1.0, 0.0}};
  Ekf ekf(params);
  FilterState s = ekf.initialState(0.0);
  s.x(kRoll) = 0.2;
  double c = 0.0;
  const double expected = (1.0 - 0.03 * std::cos(0.2)) / std::cos(0.2);
  EXPECT_NEAR(ekf.expectedRange(s, &c), expected, 1e-12);
  EXPECT_NEAR(c, std::cos(0.2), 1e-12);
  // A reading 2 cm longer raises z by about 2 cm cos 0.2 (z prior 1 cm against sonar 2 cm).
  SonarMeasurement m;
  m.range_m = expected + 0.02;
  m.min_range_m = 0.05;
  m.max_range_m = 6.0;
  ASSERT_EQ(ekf.update(s, m).outcome, Outcome::kApplied);
  EXPECT_GT(s.x(kPz), 1.0);
  EXPECT_NEAR(ekf.expectedRange(s, nullptr), expected + 0.02, 0.02);
}

TEST(Sonar, OutOfRangeIsRefused)
{
  Ekf ekf(baseParams());
  FilterState s = ekf.initialState(0.0);
  SonarMeasurement m;
  m.range_m = 6.0;
  m.min_range_m = 0.05;
  m.max_range_m = 6.0;
  EXPECT_EQ(ekf.update(s, m).outcome, Outcome::kInvalid);
  m.range_m = 0.01;
  EXPECT_EQ(ekf.update(s, m).outcome, Outcome::kInvalid);
}

TEST(Pose, YawInnovationWrapsAcrossPi)
{
  // State yaw 3.00, fix yaw -3.10: the innovation is 2 pi - 6.1 = +0.183 rad, not -6.1.
  EkfParams params = baseParams();
  params.initial_pose = {{0.0, 0.0, 0.8, 3.00}};
  params.initial_sigma_yaw_rad = 0.1;
  Ekf ekf(params);
  FilterState s = ekf.initialState(0.0);
  PoseMeasurement fix;
  fix.orientation = quat(0.0, 0.0, -3.10);
  fix.cov.diagonal() << 0.01, 0.01, 1e6, 1e6, 1e6, 0.01;
  const UpdateResult r = ekf.update(s, fix);
  ASSERT_EQ(r.outcome, Outcome::kApplied) << r.message;
  // Gain 0.01 / (0.01 + 0.01) = 0.5 on the innovation 2 pi - 6.1.
  const double innovation = 2.0 * M_PI - 6.10;
  EXPECT_NEAR(s.x(kYaw), 3.00 + 0.5 * innovation, 1e-9);
  EXPECT_GT(std::abs(s.x(kYaw)), 3.0);
  EXPECT_LE(s.x(kYaw), M_PI);
  EXPECT_GT(s.x(kYaw), -M_PI);
}

TEST(Pose, OutlierIsRejectedAndUnusedComponentsIgnored)
{
  Ekf ekf(baseParams());
  FilterState s = ekf.initialState(0.0);
  const FilterState before = s;
  PoseMeasurement fix;
  fix.position_m << 6.0, 2.0, 0.8;  // 5 m from the state (1, 2), sigma_xy 0.01 + 0.05
  fix.orientation = quat(0.0, 0.0, 0.3);
  fix.cov.diagonal() << 0.0025, 0.0025, 1e6, 1e6, 1e6, 1e6;
  const UpdateResult r = ekf.update(s, fix);
  EXPECT_EQ(r.outcome, Outcome::kRejected);
  EXPECT_GT(std::sqrt(r.mahalanobis_sq), 50.0);
  EXPECT_EQ(s.x, before.x);
  // Only the yaw has a usable variance here: x and y are not touched.
  PoseMeasurement yaw_only;
  yaw_only.position_m << 6.0, 2.0, 0.8;
  yaw_only.orientation = quat(0.0, 0.0, 0.32);
  yaw_only.cov.diagonal() << 1e6, 1e6, 1e6, 1e6, 1e6, 1e-4;
  ASSERT_EQ(ekf.update(s, yaw_only).outcome, Outcome::kApplied);
  EXPECT_DOUBLE_EQ(s.x(kPx), 1.0);
  EXPECT_NEAR(s.x(kYaw), 0.3 + 0.02 * 1e-4 / (1e-4 + 1e-4), 1e-9);
}

TEST(Params, ValidateNamesTheBadField)
{
  EkfParams p;
  p.gate_pose_sigma = 0.0;
  try
  {
    p.validate();
    FAIL() << "validate() accepted gate_pose_sigma = 0";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("gate_pose_sigma"), std::string::npos) << e.what();
  }
  EkfParams q;
  q.velocity_frame = "world";
  EXPECT_THROW(q.validate(), std::invalid_argument);
  EkfParams r;
  r.sonar_mount_xyzw = {{0.0, 0.0, 0.0, 2.0}};
  EXPECT_THROW(r.validate(), std::invalid_argument);
  NodeParams n;
  n.odom_frame = "map";
  EXPECT_THROW(n.validate(), std::invalid_argument);
  EXPECT_NO_THROW(EkfParams().validate());
  EXPECT_NO_THROW(NodeParams().validate());
}

}  // namespace ardrone_ekf
