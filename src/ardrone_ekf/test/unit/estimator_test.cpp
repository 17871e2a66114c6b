// Tests of the history (late measurements, replay), gating counters, refusals, resets and the sonar
// surface-step logic, on synthetic flights generated in code.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "../common/synthetic.h"
#include "ardrone_ekf/estimator.h"

namespace ardrone_ekf
{
namespace
{
using synthetic::Noise;
using synthetic::Truth;

// First stamp of every synthetic flight (stamp 0 means "unset" and is refused).
constexpr double kT0 = 1.0;

EkfParams paramsAt(const Truth& start, const Noise& noise)
{
  EkfParams p = synthetic::paramsFor(noise);
  p.initial_sigma_velocity_mps = 1.0;  // the flights start in motion
  p.initial_sigma_accel_mps2 = 1.0;
  p.initial_pose = {{start.p.x(), start.p.y(), start.p.z(), start.rpy(2)}};
  return p;
}

void runAll(Estimator& est, const std::vector<Measurement>& ms)
{
  for (const Measurement& m : ms)
  {
    est.process(m);
  }
}
}  // namespace

TEST(History, LateFixGivesTheSameStateAsInOrderProcessing)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  noise.enabled = true;
  const EkfParams params = paramsAt(traj(kT0), noise);
  std::vector<Truth> truth;
  const auto ms = synthetic::simulate(traj, kT0, 6.0, noise, params, {}, {}, &truth);
  std::mt19937 rng(7);
  const PoseMeasurement fix = synthetic::makeFix(traj(4.0), 0.03, 0.02, &rng);

  // In order: the fix enters the stream at its own stamp.
  Estimator in_order(params);
  bool inserted = false;
  for (const Measurement& m : ms)
  {
    if (!inserted && stampOf(m) > fix.stamp_s)
    {
      ASSERT_EQ(in_order.process(fix).status, Status::kApplied);
      inserted = true;
    }
    in_order.process(m);
  }
  // Late: the fix arrives 150 ms after its stamp.
  Estimator late(params);
  inserted = false;
  for (const Measurement& m : ms)
  {
    if (!inserted && stampOf(m) > fix.stamp_s + 0.150)
    {
      const ProcessResult r = late.process(fix);
      ASSERT_EQ(r.status, Status::kApplied) << r.message;
      EXPECT_TRUE(r.late);
      inserted = true;
    }
    late.process(m);
  }
  EXPECT_EQ(late.stats(Input::kPose).late, 1u);
  EXPECT_GT(late.replayedMeasurements(), 60u);  // 150 ms of 200 Hz imu + accel + velocity, 25 Hz sonar
  EXPECT_NEAR(late.latest().stamp_s, in_order.latest().stamp_s, 1e-12);
  EXPECT_LT((late.latest().x - in_order.latest().x).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((late.latest().P - in_order.latest().P).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(History, MeasurementOlderThanTheHistoryIsRefusedWithAMessage)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  EkfParams params = paramsAt(traj(kT0), noise);
  params.history_length_s = 2.0;
  Estimator est(params);
  runAll(est, synthetic::simulate(traj, kT0, 5.0, noise, params));
  const FilterState before = est.latest();
  PoseMeasurement fix = synthetic::makeFix(traj(2.5), 0.03, 0.02, nullptr);  // 2.5 s late > 2 s history
  const ProcessResult r = est.process(fix);
  EXPECT_EQ(r.status, Status::kTooOld);
  EXPECT_NE(r.message.find("beyond the history"), std::string::npos) << r.message;
  EXPECT_EQ(est.stats(Input::kPose).too_old, 1u);
  EXPECT_EQ(est.latest().x, before.x);
  // Inside the history it is fine.
  fix = synthetic::makeFix(traj(3.5), 0.03, 0.02, nullptr);
  EXPECT_EQ(est.process(fix).status, Status::kApplied);
}

TEST(History, HistoryIsBoundedByItsLength)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  EkfParams params = paramsAt(traj(kT0), noise);
  params.history_length_s = 0.5;
  Estimator est(params);
  runAll(est, synthetic::simulate(traj, kT0, 5.0, noise, params));
  // 0.5 s of 200 Hz imu + accel + velocity and 25 Hz sonar, plus the entry at the boundary.
  EXPECT_LE(est.historySize(), static_cast<size_t>(0.5 * 200 * 3 + 0.5 * 25 + 4));
  EXPECT_GE(est.historySize(), static_cast<size_t>(0.5 * 200 * 3));
}

TEST(Gating, FiveMetreOutlierFixIsRejectedAndCounted)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  noise.enabled = true;
  const EkfParams params = paramsAt(traj(kT0), noise);
  Estimator est(params);
  const auto ms = synthetic::simulate(traj, kT0, 10.0, noise, params);
  std::mt19937 rng(3);
  size_t i = 0;
  for (; i < ms.size() && stampOf(ms[i]) <= 5.0; ++i)
  {
    est.process(ms[i]);
  }
  PoseMeasurement outlier = synthetic::makeFix(traj(4.9), 0.03, 0.02, &rng);
  outlier.position_m.x() += 5.0;
  const FilterState before = est.latest();
  const ProcessResult r = est.process(outlier);
  EXPECT_EQ(r.status, Status::kRejected);
  EXPECT_NE(r.message.find("Mahalanobis"), std::string::npos) << r.message;
  EXPECT_EQ(est.stats(Input::kPose).rejected, 1u);
  EXPECT_EQ(est.stats(Input::kPose).applied, 0u);
  EXPECT_LT((est.latest().position() - before.position()).norm(), 1e-9);
  // A good fix right after is applied.
  EXPECT_EQ(est.process(synthetic::makeFix(traj(4.95), 0.03, 0.02, &rng)).status, Status::kApplied);
  EXPECT_EQ(est.stats(Input::kPose).applied, 1u);
}

TEST(Refusal, NanNonPositiveDefiniteAndBadStampAreRefusedWithMessages)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  const EkfParams params = paramsAt(traj(kT0), noise);
  Estimator est(params);
  runAll(est, synthetic::simulate(traj, kT0, 2.0, noise, params));
  const FilterState before = est.latest();

  PoseMeasurement nan_fix = synthetic::makeFix(traj(1.9), 0.03, 0.02, nullptr);
  nan_fix.position_m.y() = std::nan("");
  ProcessResult r = est.process(nan_fix);
  EXPECT_EQ(r.status, Status::kInvalid);
  EXPECT_NE(r.message.find("NaN"), std::string::npos) << r.message;

  PoseMeasurement bad_cov = synthetic::makeFix(traj(1.9), 0.03, 0.02, nullptr);
  bad_cov.cov(0, 1) = bad_cov.cov(1, 0) = 0.01;  // |rho| > 1 with variances 9e-4
  r = est.process(bad_cov);
  EXPECT_EQ(r.status, Status::kInvalid);
  EXPECT_NE(r.message.find("positive definite"), std::string::npos) << r.message;

  PoseMeasurement asym = synthetic::makeFix(traj(1.9), 0.03, 0.02, nullptr);
  asym.cov(0, 1) = 1e-4;
  r = est.process(asym);
  EXPECT_EQ(r.status, Status::kInvalid);
  EXPECT_NE(r.message.find("symmetric"), std::string::npos) << r.message;

  VelocityMeasurement zero_stamp;
  r = est.process(zero_stamp);
  EXPECT_EQ(r.status, Status::kInvalid);
  EXPECT_NE(r.message.find("not a valid time"), std::string::npos) << r.message;

  ImuMeasurement bad_quat;
  bad_quat.stamp_s = 1.95;
  bad_quat.orientation.coeffs() << 0.0, 0.0, 0.0, 0.0;
  r = est.process(bad_quat);
  EXPECT_EQ(r.status, Status::kInvalid);
  EXPECT_NE(r.message.find("norm"), std::string::npos) << r.message;

  EXPECT_EQ(est.stats(Input::kPose).invalid, 3u);
  EXPECT_EQ(est.stats(Input::kVelocity).invalid, 1u);
  EXPECT_EQ(est.stats(Input::kImu).invalid, 1u);
  EXPECT_EQ(est.latest().x, before.x);
  EXPECT_EQ(est.latest().P, before.P);
}

TEST(TimeJump, StampEarlierThanTheHistoryResetsTheFilter)
{
  // A bag played with -l: after 10 s of flight, the stamps start again at 1 s.
  const auto traj = synthetic::figureEight();
  Noise noise;
  const EkfParams params = paramsAt(traj(kT0), noise);
  Estimator est(params);
  runAll(est, synthetic::simulate(traj, kT0, 10.0, noise, params));
  ASSERT_GT((est.latest().position() - traj(kT0).p).norm(), 1.0);
  VelocityMeasurement again;
  again.stamp_s = 1.0;
  again.cov = Eigen::Matrix3d::Identity() * 1e-4;
  const ProcessResult r = est.process(again);
  EXPECT_EQ(r.status, Status::kResetTimeJump);
  EXPECT_NE(r.message.find("time went backwards"), std::string::npos) << r.message;
  EXPECT_EQ(est.timeJumpResets(), 1u);
  EXPECT_DOUBLE_EQ(est.latest().stamp_s, 1.0);
  EXPECT_LT((est.latest().position() - traj(kT0).p).norm(), 1e-9);
  EXPECT_EQ(est.historySize(), 1u);
  // Without the reset option the same stamp is refused instead.
  EkfParams no_reset = params;
  no_reset.reset_on_time_jump = false;
  Estimator est2(no_reset);
  runAll(est2, synthetic::simulate(traj, kT0, 10.0, noise, params));
  EXPECT_EQ(est2.process(again).status, Status::kTooOld);
}

TEST(Reset, ResetAndSetPoseReinitialise)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  const EkfParams params = paramsAt(traj(kT0), noise);
  Estimator est(params);
  const auto ms = synthetic::simulate(traj, kT0, 4.0, noise, params);
  runAll(est, ms);
  est.reset();
  EXPECT_LT((est.latest().position() - traj(kT0).p).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(est.latest().stamp_s, 4.0);
  // Measurements from before the reset are refused; later ones flow.
  VelocityMeasurement old_vel;
  old_vel.stamp_s = 3.9;
  EXPECT_EQ(est.process(old_vel).status, Status::kBeforeStart);

  Eigen::Matrix4d cov = Eigen::Vector4d(1e-4, 1e-4, 1e-4, 1e-4).asDiagonal();
  est.setPose(4.0, Eigen::Vector4d(-2.0, 0.5, 1.2, -3.0), cov);
  EXPECT_NEAR(est.latest().x(kPx), -2.0, 1e-12);
  EXPECT_NEAR(est.latest().x(kPy), 0.5, 1e-12);
  EXPECT_NEAR(est.latest().x(kPz), 1.2, 1e-12);
  EXPECT_NEAR(est.latest().x(kYaw), -3.0, 1e-12);
  EXPECT_FALSE(est.latest().yaw_offset_initialized);
  EXPECT_DOUBLE_EQ(est.latest().P(kPx, kPx), 1e-4);
  Eigen::Matrix4d bad = cov;
  bad(0, 0) = -1.0;
  EXPECT_THROW(est.setPose(4.0, Eigen::Vector4d::Zero(), bad), std::invalid_argument);
  // The onboard yaw after set_pose defines a new offset: yaw stays at -3.0.
  ImuMeasurement imu;
  imu.stamp_s = 4.005;
  imu.orientation = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  imu.orientation_cov = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();
  EXPECT_EQ(est.process(imu).status, Status::kApplied);
  EXPECT_NEAR(est.latest().x(kYaw), -3.0, 1e-9);
  EXPECT_NEAR(est.latest().x(kYawOffset), wrapAngle(0.7 + 3.0), 1e-9);
}

TEST(Sonar, BoxUnderTheDroneStepsTheSurfaceNotTheAltitude)
{
  // Level flight at 0.8 m and 0.5 m/s over a 0.35 m box from x = 2.0 to 2.6 m.
  const auto traj = synthetic::straightLine(0.5, 0.0, [](double) { return 0.8; });
  Noise noise;
  noise.enabled = true;
  noise.sonar_sigma_m = 0.005;
  const EkfParams params = paramsAt(traj(kT0), noise);
  const auto box = [](double x, double) { return x >= 2.0 && x <= 2.6 ? 0.35 : 0.0; };
  std::vector<Truth> truth;
  const auto ms = synthetic::simulate(traj, kT0, 8.0, noise, params, {}, box, &truth);
  Estimator est(params);
  double max_z_err = 0.0, surface_on_box = 0.0, surface_after = 1.0;
  for (const Measurement& m : ms)
  {
    est.process(m);
    const FilterState& s = est.latest();
    max_z_err = std::max(max_z_err, std::abs(s.x(kPz) - 0.8));
    if (s.x(kPx) > 2.2 && s.x(kPx) < 2.5)
    {
      surface_on_box = s.x(kSurface);
    }
    if (s.x(kPx) > 3.0)
    {
      surface_after = s.x(kSurface);
    }
  }
  EXPECT_LT(max_z_err, 0.01);
  EXPECT_NEAR(surface_on_box, 0.35, 0.01);
  EXPECT_NEAR(surface_after, 0.0, 3e-3);
  EXPECT_EQ(est.stats(Input::kSonar).surface_steps, 2u);  // onto the box, back to the floor
  EXPECT_EQ(est.stats(Input::kSonar).rejected, 0u);
}

TEST(Sonar, RealClimbMovesZWithoutSurfaceSteps)
{
  // Climb from 0.8 m to 1.4 m at up to 0.6 m/s (smooth), with the vertical velocity not fused: only the
  // sonar tells the filter about it.
  const auto z_of_t = [](double t)
  {
    const double u = std::min(1.0, std::max(0.0, (t - 2.0) / 2.0));
    return 0.8 + 0.6 * (u - std::sin(2.0 * M_PI * u) / (2.0 * M_PI));
  };
  const auto traj = synthetic::straightLine(0.3, 0.5, z_of_t);
  Noise noise;
  noise.enabled = true;
  EkfParams params = paramsAt(traj(kT0), noise);
  params.fuse_velocity_z = false;
  std::vector<Truth> truth;
  const auto ms = synthetic::simulate(traj, kT0, 7.0, noise, params, {}, {}, &truth);
  Estimator est(params);
  double max_err = 0.0;
  for (const Measurement& m : ms)
  {
    est.process(m);
    const double t = est.latest().stamp_s;
    max_err = std::max(max_err, std::abs(est.latest().x(kPz) - z_of_t(t)));
  }
  EXPECT_NEAR(est.latest().x(kPz), 1.4, 0.02);
  EXPECT_LT(max_err, 0.05);
  EXPECT_EQ(est.stats(Input::kSonar).surface_steps, 0u);
  EXPECT_NEAR(est.latest().x(kSurface), 0.0, 0.01);
}

TEST(Gap, LongSilenceCoastsAndIsCounted)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  const EkfParams params = paramsAt(traj(kT0), noise);
  Estimator est(params);
  runAll(est, synthetic::simulate(traj, kT0, 2.0, noise, params));
  runAll(est, synthetic::simulate(traj, 5.0, 6.0, noise, params));
  EXPECT_EQ(est.gaps(), 1u);
  EXPECT_TRUE(est.latest().x.allFinite());
  EXPECT_TRUE(est.latest().P.allFinite());
}

namespace
{
// Flies the 8-shape from kT0 to t1 with noise, delivering one fix per second (stamps kT0 + 1, + 2, ...)
// 100 ms late; fix k is made by make_fix(k, truth at its stamp). Returns each fix's status.
template <class MakeFix>
std::vector<Status> flyWithFixes(Estimator& est, const EkfParams& params, double t1, MakeFix&& make_fix)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  noise.enabled = true;
  const auto ms = synthetic::simulate(traj, kT0, t1, noise, params);
  std::vector<Status> statuses;
  int k = 1;
  for (const Measurement& m : ms)
  {
    if (kT0 + k < t1 - 0.2 && stampOf(m) > kT0 + k + 0.1)
    {
      statuses.push_back(est.process(make_fix(k, traj(kT0 + k))).status);
      ++k;
    }
    est.process(m);
  }
  return statuses;
}

double yawError(const Estimator& est, const Truth& truth)
{
  return std::abs(wrapAngle(est.latest().x(kYaw) - truth.rpy(2)));
}
}  // namespace

TEST(Recovery, WrongInitialPoseIsReanchoredOnConsistentFixes)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  noise.enabled = true;
  EkfParams params = paramsAt(traj(kT0), noise);
  // Launched 1.8 m and 0.3 rad away from where the drone is, with the default 1 cm confidence.
  params.initial_pose[0] += 1.5;
  params.initial_pose[1] -= 1.0;
  params.initial_pose[3] += 0.3;
  Estimator est(params);
  std::mt19937 rng(11);
  const auto statuses =
      flyWithFixes(est, params, 20.0, [&](int, const Truth& t) { return synthetic::makeFix(t, 0.03, 0.02, &rng); });
  ASSERT_EQ(statuses.size(), 18u);
  EXPECT_EQ(statuses[0], Status::kRejected);
  EXPECT_EQ(statuses[1], Status::kRejected);
  EXPECT_EQ(statuses[2], Status::kReanchored);
  for (size_t i = 3; i < statuses.size(); ++i)
  {
    EXPECT_EQ(statuses[i], Status::kApplied) << "fix " << i;
  }
  EXPECT_EQ(est.reanchors(), 1u);
  EXPECT_EQ(est.stats(Input::kPose).forced, 1u);
  EXPECT_NE(est.stats(Input::kPose).last_problem.find("re-anchored"), std::string::npos);
  const Truth end = traj(est.latest().stamp_s);
  EXPECT_LT((est.latest().position() - end.p).head<2>().norm(), 0.05);
  EXPECT_LT(yawError(est, end), 0.02);
}

TEST(Recovery, ReplayThroughTheAnchoringFixKeepsTheAnchor)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  noise.enabled = true;
  EkfParams params = paramsAt(traj(kT0), noise);
  params.initial_pose[0] += 1.5;
  params.initial_pose[3] += 0.3;
  Estimator est(params);
  std::mt19937 rng(12);
  // Fix 3 (stamp kT0 + 3) re-anchors; fix 4 then arrives stamped just before it (kT0 + 2.95, 1.15 s
  // late), so the history is replayed through the anchoring fix.
  const auto statuses = flyWithFixes(est, params, 6.5,
                                     [&](int k, const Truth& t)
                                     {
                                       const Truth at = k == 4 ? traj(kT0 + 2.95) : t;
                                       return synthetic::makeFix(at, 0.03, 0.02, &rng);
                                     });
  ASSERT_EQ(statuses.size(), 5u);
  EXPECT_EQ(statuses[2], Status::kReanchored);
  EXPECT_EQ(statuses[3], Status::kRejected);  // judged against the state before the anchor
  EXPECT_GT(est.replayedMeasurements(), 100u);
  // Anchored on fixes 3 and 5 (sigma 3 cm, 0.02 rad); a replay that lost the anchor would be 1.5 m off.
  const Truth end = traj(est.latest().stamp_s);
  EXPECT_LT((est.latest().position() - end.p).head<2>().norm(), 0.1)
      << "the replay lost the anchor: " << est.latest().position().transpose() << " vs " << end.p.transpose();
  EXPECT_LT(yawError(est, end), 0.06);
}

TEST(Recovery, ScatteredOutliersNeverReanchor)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  noise.enabled = true;
  const EkfParams params = paramsAt(traj(kT0), noise);
  Estimator est(params);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> distance(1.0, 4.0);
  // Fixes 1-8 are wrong matches: 1-4 m off in random directions; then good ones.
  const auto statuses = flyWithFixes(est, params, 14.0,
                                     [&](int k, const Truth& t)
                                     {
                                       PoseMeasurement fix = synthetic::makeFix(t, 0.03, 0.02, &rng);
                                       if (k <= 8)
                                       {
                                         const double a = angle(rng);
                                         const double d = distance(rng);
                                         fix.position_m += Eigen::Vector3d(d * std::cos(a), d * std::sin(a), 0.0);
                                       }
                                       return fix;
                                     });
  ASSERT_EQ(statuses.size(), 12u);
  for (size_t i = 0; i < 8; ++i)
  {
    EXPECT_EQ(statuses[i], Status::kRejected) << "outlier " << i;
  }
  for (size_t i = 8; i < statuses.size(); ++i)
  {
    EXPECT_EQ(statuses[i], Status::kApplied) << "fix " << i;
  }
  EXPECT_EQ(est.reanchors(), 0u);
  EXPECT_LT((est.latest().position() - traj(est.latest().stamp_s).p).head<2>().norm(), 0.05);
}

TEST(Recovery, ZeroFixesSwitchesRecoveryOff)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  noise.enabled = true;
  EkfParams params = paramsAt(traj(kT0), noise);
  params.initial_pose[0] += 1.5;
  params.pose_recovery_fixes = 0.0;
  Estimator est(params);
  std::mt19937 rng(14);
  const auto statuses =
      flyWithFixes(est, params, 8.0, [&](int, const Truth& t) { return synthetic::makeFix(t, 0.03, 0.02, &rng); });
  ASSERT_EQ(statuses.size(), 6u);
  for (Status st : statuses)
  {
    EXPECT_EQ(st, Status::kRejected);
  }
  EXPECT_EQ(est.reanchors(), 0u);
}

}  // namespace ardrone_ekf
