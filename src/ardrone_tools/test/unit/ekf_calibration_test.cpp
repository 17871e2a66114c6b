// calibrate_ekf's fit on simulator data generated in-process (hover, the paper's 4.1.1 procedure with
// ground truth): the default noise and one with the velocity noise x2 and the yaw drift x3.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "ardrone_tools/dead_reckoning.h"
#include "ardrone_tools/ekf_calibration.h"

namespace ardrone_tools
{
namespace
{
DeadReckoningSetup hoverSetup(double hover_s)
{
  DeadReckoningSetup setup = loadSuiteSetup(ARDRONE_TOOLS_CONFIG_DIR, "gym", "eight", 1);
  setup.hover_s = hover_s;
  setup.run_ekf = false;
  return setup;
}

NoiseFit fitHover(const DeadReckoningSetup& setup)
{
  const FlightResult r = flyDeadReckoning(setup);
  EXPECT_TRUE(r.succeeded) << r.failure;
  const NoiseFit fit = fitNoise(r.calibration);
  std::cout << formatFit(fit, setup.ekf);
  return fit;
}

// Per-axis sigma of the simulator's velocity error: E|e|^2 / 2 = (variance + mean^2) / 2 of its norm.
double velocitySigma(const ardrone_sim::NoiseParams::Velocity& v)
{
  return std::sqrt(0.5 * (v.norm_variance_m2ps2 + v.mean_abs_mps * v.mean_abs_mps));
}
}  // namespace

// 20000 s of hover: the yaw drift rate has a correlation time of 60 s, so its standard deviation is
// known to about sqrt(tau / T) = 5 % from T of data (a 20 % tolerance is 4 standard errors). The
// simulator does this in about 8 s of CPU without the EKF.
TEST(CalibrateEkf, RecoversVelocityNoiseTimesTwoAndYawDriftTimesThree)
{
  DeadReckoningSetup setup = hoverSetup(20000.0);
  ardrone_sim::NoiseParams& n = setup.sim.noise;
  n.velocity.mean_abs_mps *= 2.0;
  n.velocity.norm_variance_m2ps2 *= 4.0;
  n.yaw_drift.rate_sigma_radps *= 3.0;
  const NoiseFit fit = fitHover(setup);
  ASSERT_TRUE(fit.velocity_sigma_mps.valid && fit.yaw_rate_sigma_radps.valid && fit.sonar_sigma_m.valid);
  EXPECT_NEAR(fit.velocity_sigma_mps.value, velocitySigma(n.velocity), 0.2 * velocitySigma(n.velocity));
  EXPECT_NEAR(fit.velocity_correlation_s.value, n.velocity.correlation_s, 0.2 * n.velocity.correlation_s);
  EXPECT_NEAR(fit.yaw_rate_sigma_radps.value, n.yaw_drift.rate_sigma_radps, 0.2 * n.yaw_drift.rate_sigma_radps);
  EXPECT_NEAR(fit.yaw_rate_correlation_s.value, n.yaw_drift.correlation_s, 0.35 * n.yaw_drift.correlation_s);
  EXPECT_NEAR(fit.sonar_sigma_m.value, n.sonar.sigma_m, 0.2 * n.sonar.sigma_m);
  // The intervals are honest enough to contain the truth.
  EXPECT_LE(fit.velocity_sigma_mps.low, velocitySigma(n.velocity));
  EXPECT_GE(fit.velocity_sigma_mps.high, velocitySigma(n.velocity));
  EXPECT_LE(fit.yaw_rate_sigma_radps.low, n.yaw_drift.rate_sigma_radps);
  EXPECT_GE(fit.yaw_rate_sigma_radps.high, n.yaw_drift.rate_sigma_radps);
  // The fitted values go into the EKF's parameters, the drift all in the Gauss-Markov rate.
  const ardrone_ekf::EkfParams p = applyFit(fit, setup.ekf);
  EXPECT_DOUBLE_EQ(p.yaw_drift_rate_sigma_radps, fit.yaw_rate_sigma_radps.value);
  EXPECT_DOUBLE_EQ(p.yaw_offset_drift_radps, 0.0);
  EXPECT_NE(fitYaml(fit, "test").find("yaw_drift_correlation_s: "), std::string::npos);
}

TEST(CalibrateEkf, TooLittleDataIsRefused)
{
  CalibrationData data;
  data.source = "a short log";
  for (int i = 0; i < 1000; ++i)
  {
    NavSample s;
    s.t_s = 0.005 * i;
    data.nav.push_back(s);
  }
  EXPECT_THROW(fitNoise(data), std::invalid_argument);
}
}  // namespace ardrone_tools
