// Whole-filter tests on a synthetic 8-shape (paper, Figure 10) flown for 60 s with varying speed,
// altitude and a yaw that swings across +-pi: exactness without noise, consistency (NEES) with noise,
// and the value of applying a late fix at its own stamp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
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

// Feeds sensor measurements in stamp order and fixes when they "arrive" (stamp + latency), calling
// observe(truth, estimator) after every velocity measurement.
template <class Observe>
void fly(Estimator& est, const std::vector<Measurement>& ms, const std::vector<Truth>& truth,
         std::vector<PoseMeasurement> fixes, double latency_s, Observe&& observe)
{
  size_t next_fix = 0, k = 0;
  for (const Measurement& m : ms)
  {
    while (next_fix < fixes.size() && fixes[next_fix].stamp_s + latency_s <= stampOf(m) + 1e-9)
    {
      est.process(fixes[next_fix++]);
    }
    est.process(m);
    if (std::holds_alternative<VelocityMeasurement>(m))
    {
      observe(truth[k++], est);
    }
  }
}
}  // namespace

TEST(FigureEight, NoiseFreeInputsTrackThePathWithinOneMillimetre)
{
  const auto traj = synthetic::figureEight();
  Noise noise;  // disabled: exact readings; these sigmas only set the message covariances
  noise.velocity_sigma_mps = 1e-3;
  noise.tilt_sigma_rad = 1e-4;
  noise.yaw_sigma_rad = 1e-4;
  noise.gyro_sigma_radps = 1e-3;
  noise.sonar_sigma_m = 1e-3;
  EkfParams params = synthetic::paramsFor(noise);
  const Truth start = traj(kT0);
  params.initial_pose = {{start.p.x(), start.p.y(), start.p.z(), start.rpy(2)}};
  params.initial_sigma_velocity_mps = 1.0;
  params.initial_sigma_accel_mps2 = 1.0;
  std::vector<Truth> truth;
  const auto ms = synthetic::simulate(traj, kT0, kT0 + 60.0, noise, params, {}, {}, &truth);
  Estimator est(params);
  double max_pos_err = 0.0, max_yaw_err = 0.0, min_yaw = 0.0, max_yaw = 0.0;
  fly(est, ms, truth, {}, 0.0,
      [&](const Truth& tr, const Estimator& e)
      {
        max_pos_err = std::max(max_pos_err, (e.latest().position() - tr.p).norm());
        max_yaw_err = std::max(max_yaw_err, std::abs(wrapAngle(e.latest().x(kYaw) - tr.rpy(2))));
        min_yaw = std::min(min_yaw, e.latest().x(kYaw));
        max_yaw = std::max(max_yaw, e.latest().x(kYaw));
      });
  std::printf("noise-free 60 s 8-shape: max position error %.3g mm, max yaw error %.3g mrad\n", max_pos_err * 1e3,
              max_yaw_err * 1e3);
  EXPECT_LT(max_pos_err, 1e-3);
  EXPECT_LT(max_yaw_err, 1e-3);
  // The yaw really crossed +-pi on the way.
  EXPECT_LT(min_yaw, -3.0);
  EXPECT_GT(max_yaw, 3.0);
  for (Input in : {Input::kImu, Input::kAccel, Input::kVelocity, Input::kSonar})
  {
    EXPECT_EQ(est.stats(in).rejected, 0u) << inputName(in) << ": " << est.stats(in).last_problem;
  }
}

// NEES of the position (x, y, z: 3 dof) over N = 20 Monte-Carlo runs of 60 s with noisy sensors and
// fixes every second, 150 ms late. If the filter is consistent, N times the run-average NEES at one
// instant is chi-square with 3N = 60 dof, whose two-sided 95% interval is [40.48, 83.30]: the average
// must lie in [2.02, 4.17] (band of the N-run average). We check the time-mean of the average, and that
// at least 90% of the 0.5 s checkpoints fall inside the band (95% expected).
TEST(FigureEight, NoisyRunsAreConsistentNeesInsideTheChiSquareBand)
{
  constexpr int kRuns = 20;
  const double lo = 40.48 / kRuns, hi = 83.30 / kRuns;
  const auto traj = synthetic::figureEight();
  const Truth start = traj(kT0);
  std::vector<double> nees_sum;
  for (int run = 0; run < kRuns; ++run)
  {
    Noise noise;
    noise.enabled = true;
    noise.seed = 1000 + run;
    EkfParams params = synthetic::paramsFor(noise);
    params.initial_sigma_velocity_mps = 1.0;
    params.initial_sigma_accel_mps2 = 1.0;
    // Start from a pose drawn from the initial covariance, so the truth is a sample of the prior.
    std::mt19937 rng(run);
    std::normal_distribution<double> unit(0.0, 1.0);
    params.initial_pose = {
        {start.p.x() + params.initial_sigma_xy_m * unit(rng), start.p.y() + params.initial_sigma_xy_m * unit(rng),
         start.p.z() + params.initial_sigma_z_m * unit(rng), start.rpy(2) + params.initial_sigma_yaw_rad * unit(rng)}};
    // The floor under the drone is known to initial_sigma_surface_m: draw its true height from that
    // prior too (and keep it still: no surface drift in truth or model).
    params.surface_drift_mps = 0.0;
    const double floor_m = params.initial_sigma_surface_m * unit(rng);
    std::vector<Truth> truth;
    const auto ms = synthetic::simulate(
        traj, kT0, kT0 + 60.0, noise, params, {}, [floor_m](double, double) { return floor_m; }, &truth);
    std::vector<PoseMeasurement> fixes;
    for (int t = 1; t < 60; ++t)
    {
      fixes.push_back(synthetic::makeFix(traj(t), 0.03, 0.02, &rng));
    }
    Estimator est(params);
    size_t sample = 0, checkpoint = 0;
    fly(est, ms, truth, fixes, 0.150,
        [&](const Truth& tr, const Estimator& e)
        {
          if (sample++ % 100 != 0 || tr.t < kT0 + 1.0)
          {
            return;
          }
          const Eigen::Vector3d err = e.latest().position() - tr.p;
          const Eigen::Matrix3d P = e.latest().P.block<3, 3>(kPx, kPx);
          if (nees_sum.size() <= checkpoint)
          {
            nees_sum.push_back(0.0);
          }
          nees_sum[checkpoint++] += err.dot(P.ldlt().solve(err));
        });
    EXPECT_EQ(est.stats(Input::kPose).applied, fixes.size()) << "run " << run;
    EXPECT_EQ(est.stats(Input::kPose).late, fixes.size()) << "run " << run;
  }
  double mean = 0.0;
  int inside = 0;
  for (double s : nees_sum)
  {
    const double avg = s / kRuns;
    mean += avg;
    inside += avg >= lo && avg <= hi ? 1 : 0;
  }
  mean /= nees_sum.size();
  if (std::getenv("EKF_NEES_PROFILE") != nullptr)
  {
    for (size_t i = 0; i < nees_sum.size(); ++i)
    {
      std::printf("%zu %.3f\n", i, nees_sum[i] / kRuns);
    }
  }
  const double fraction = static_cast<double>(inside) / nees_sum.size();
  std::printf(
      "position NEES over %d runs: time-mean of the run average %.3f (3 dof expects 3; band [%.2f, %.2f]), "
      "%.1f%% of %zu checkpoints inside\n",
      kRuns, mean, lo, hi, 100.0 * fraction, nees_sum.size());
  EXPECT_GE(mean, lo);
  EXPECT_LE(mean, hi);
  EXPECT_GE(fraction, 0.90);
}

// Dead reckoning with a correlated velocity error (first-order Gauss-Markov, tau = 50 ms, as the onboard
// optical-flow estimate): with velocity_xy_correlation_s = tau the horizontal position NEES (2 dof) over
// N = 20 runs of 30 s stays in its 95% band [24.43, 59.34] / 20 = [1.22, 2.97]; treating the same
// noise as white makes the filter overconfident by about the factor 2 tau / dt = 20 (3x above the band).
TEST(FigureEight, CorrelatedVelocityNoiseIsAccountedFor)
{
  constexpr int kRuns = 20;
  const double lo = 24.43 / kRuns, hi = 59.34 / kRuns;
  const auto traj = synthetic::figureEight();
  const Truth start = traj(kT0);
  const auto meanNees = [&](double filter_tau_s)
  {
    double sum = 0.0;
    int count = 0;
    for (int run = 0; run < kRuns; ++run)
    {
      Noise noise;
      noise.enabled = true;
      noise.seed = 2000 + run;
      noise.velocity_correlation_s = 0.05;
      EkfParams params = synthetic::paramsFor(noise);
      params.velocity_xy_correlation_s = filter_tau_s;
      params.initial_sigma_velocity_mps = 1.0;
      params.initial_sigma_accel_mps2 = 1.0;
      params.initial_sigma_xy_m = 1e-3;
      params.initial_pose = {{start.p.x(), start.p.y(), start.p.z(), start.rpy(2)}};
      std::vector<Truth> truth;
      const auto ms = synthetic::simulate(traj, kT0, kT0 + 30.0, noise, params, {}, {}, &truth);
      Estimator est(params);
      size_t sample = 0;
      fly(est, ms, truth, {}, 0.0,
          [&](const Truth& tr, const Estimator& e)
          {
            if (sample++ % 200 != 0 || tr.t < kT0 + 5.0)
            {
              return;
            }
            const Eigen::Vector2d err = (e.latest().position() - tr.p).head<2>();
            const Eigen::Matrix2d P = e.latest().P.block<2, 2>(kPx, kPx);
            sum += err.dot(P.ldlt().solve(err));
            ++count;
          });
    }
    return sum / count;
  };
  const double matched = meanNees(0.05), white = meanNees(0.0);
  std::printf(
      "dead reckoning, velocity error correlated over 50 ms: horizontal NEES %.2f with the correlation "
      "modelled (band [%.2f, %.2f]), %.1f if it is taken as white\n",
      matched, lo, hi, white);
  EXPECT_GE(matched, lo);
  EXPECT_LE(matched, hi);
  EXPECT_GT(white, 3.0 * hi);
}

// A fix describing the drone 150 ms ago, applied at its own stamp (replaying the history), against the
// same fix applied when it arrives, as if it described the present.
TEST(FigureEight, DelayedFixAppliedAtItsStampBeatsApplyingItAtArrival)
{
  const auto traj = synthetic::figureEight();
  Noise noise;
  noise.enabled = true;
  noise.seed = 42;
  EkfParams params = synthetic::paramsFor(noise);
  const Truth start = traj(kT0);
  // The filter starts 0.5 m off, so the fix has something to correct.
  params.initial_pose = {{start.p.x() + 0.4, start.p.y() - 0.3, start.p.z(), start.rpy(2)}};
  params.initial_sigma_xy_m = 0.5;
  params.initial_sigma_velocity_mps = 1.0;
  std::vector<Truth> truth;
  const auto ms = synthetic::simulate(traj, kT0, 12.0, noise, params, {}, {}, &truth);
  const double latency = 0.150;
  const PoseMeasurement fix = synthetic::makeFix(traj(10.0), 0.01, 0.01, nullptr);
  PoseMeasurement at_arrival = fix;
  at_arrival.stamp_s = fix.stamp_s + latency;

  const auto errorAfterFix = [&](const PoseMeasurement& f, double* at_arrival_err)
  {
    Estimator est(params);
    double sum = 0.0;
    int n = 0;
    *at_arrival_err = -1.0;
    fly(est, ms, truth, {f}, f.stamp_s < 10.0 + 1e-9 ? latency : 0.0,
        [&](const Truth& tr, const Estimator& e)
        {
          if (tr.t >= 10.0 + latency - 1e-9 && tr.t <= 11.0)
          {
            const double err = (e.latest().position() - tr.p).head<2>().norm();
            if (*at_arrival_err < 0.0)
            {
              *at_arrival_err = err;
            }
            sum += err;
            ++n;
          }
        });
    EXPECT_EQ(est.stats(Input::kPose).applied, 1u);
    return sum / n;
  };
  double first_stamp = 0.0, first_arrival = 0.0, first_none = 0.0;
  const double err_stamp = errorAfterFix(fix, &first_stamp);
  const double err_arrival = errorAfterFix(at_arrival, &first_arrival);
  Estimator no_fix(params);
  double sum = 0.0;
  int n = 0;
  fly(no_fix, ms, truth, {}, 0.0,
      [&](const Truth& tr, const Estimator& e)
      {
        if (tr.t >= 10.0 + latency - 1e-9 && tr.t <= 11.0)
        {
          sum += (e.latest().position() - tr.p).head<2>().norm();
          ++n;
        }
      });
  first_none = sum / n;
  const Eigen::Vector3d v10 = traj(10.0).v;
  std::printf(
      "fix 150 ms late, speed %.2f m/s: mean horizontal error over the next 0.85 s %.1f mm applied at its "
      "stamp, %.1f mm applied at arrival, %.1f mm without the fix\n",
      v10.head<2>().norm(), err_stamp * 1e3, err_arrival * 1e3, first_none * 1e3);
  EXPECT_LT(err_stamp, 0.02);
  EXPECT_GT(err_arrival, 3.0 * err_stamp);
  EXPECT_GT(first_none, 0.3);
}

}  // namespace ardrone_ekf
