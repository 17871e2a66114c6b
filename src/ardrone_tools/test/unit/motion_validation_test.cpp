#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ardrone_sim/sim_config.h"
#include "ardrone_tools/motion_validation.h"

namespace ardrone_tools
{
namespace
{
constexpr double kRadToDeg = 180.0 / M_PI;

// One full run with the simulator as shipped (config/sim.yaml), shared by the tests below.
const MotionValidationResult& result()
{
  static const MotionValidationResult r = []
  {
    std::vector<std::string> unknown;
    const ardrone_sim::SimConfig config =
        ardrone_sim::simConfigFromYaml(YAML::LoadFile(ARDRONE_TOOLS_SIM_CONFIG), &unknown);
    return runMotionValidation(config.sim, MotionValidationParams());
  }();
  return r;
}

TEST(MotionValidation, Table1VelocityFollowsEq18)
{
  const MotionValidationResult& r = result();
  ASSERT_EQ(r.table1.size(), 5u);
  for (const PulseStats& p : r.table1)
  {
    const double eq18 = 0.2967 * p.signal * r.theta_max_deg;
    EXPECT_NEAR(p.v_eq18_mps, eq18, 1e-12);
    // The reported speed at the end of a 5 s pulse is within 5 % of eq. 18.
    EXPECT_NEAR(p.v_mean_mps, eq18, 0.05 * eq18) << "s = " << p.signal;
    EXPECT_NEAR(p.v_true_mean_mps, eq18, 0.05 * eq18) << "s = " << p.signal;
    EXPECT_EQ(p.samples, 400u);  // 2 s at 200 Hz
  }
}

TEST(MotionValidation, Table1PitchIsTheAngleOfAttack)
{
  for (const PulseStats& p : result().table1)
  {
    // theta = P_theta v with P_theta = 0.057 rad per m/s, within 0.5 deg.
    EXPECT_NEAR(p.theta_mean_deg, 0.057 * p.v_mean_mps * kRadToDeg, 0.5) << "s = " << p.signal;
  }
}

TEST(MotionValidation, Table1IsCloseToThePaper)
{
  // The simulator reproduces the real drone's Table 1 within the paper's own scatter: speeds
  // within 0.3 m/s (the paper's s = 0.10 point lies 0.26 m/s below eq. 18), pitch within 0.5 deg.
  const MotionValidationResult& r = result();
  for (size_t i = 0; i < r.table1.size(); ++i)
  {
    EXPECT_NEAR(r.table1[i].v_mean_mps, PaperFigures::table1VelocityMps()[i], 0.3) << "s = " << r.table1[i].signal;
    EXPECT_NEAR(r.table1[i].theta_mean_deg, PaperFigures::table1ThetaDeg()[i], 0.5) << "s = " << r.table1[i].signal;
  }
  // The least-squares c of v = c theta: 1 / (P_theta in deg) = 0.306 for the model, 0.2967 in the paper.
  EXPECT_NEAR(r.fitted_c_mps_per_deg, 1.0 / (0.057 * kRadToDeg), 0.01);
}

TEST(MotionValidation, Figure9PulsesRiseAndStop)
{
  const MotionValidationResult& r = result();
  ASSERT_EQ(r.fig9_pulses.size(), 10u);  // 5 durations, forward and backward
  const double plateau = 0.2967 * 0.15 * r.theta_max_deg;
  double previous_peak = 0.0;
  for (size_t i = 0; i < r.fig9_pulses.size(); i += 2)
  {
    const PulseResponse& fwd = r.fig9_pulses[i];
    const PulseResponse& back = r.fig9_pulses[i + 1];
    EXPECT_EQ(fwd.direction, 1.0);
    EXPECT_EQ(back.direction, -1.0);
    // Longer pulses reach higher speeds, never beyond the eq. 18 plateau (+5 %). The 0.1 s
    // pulse (about 0.05 m/s) drowns in the hover wander of the true motion (about 0.03 m/s).
    EXPECT_GT(fwd.peak_speed_mps, previous_peak);
    EXPECT_LT(fwd.peak_speed_mps, 1.05 * plateau);
    previous_peak = fwd.peak_speed_mps;
    if (fwd.duration_s >= 1.0)
    {
      EXPECT_NEAR(back.peak_speed_mps, fwd.peak_speed_mps, 0.1 * fwd.peak_speed_mps + 0.05);
      // Speeding up is limited by the tilt: at most g tan(s theta_max).
      EXPECT_GT(fwd.accel_mps2, 0.2);
      EXPECT_LT(fwd.accel_mps2, 9.81 * std::tan(0.15 * r.theta_max_deg / kRadToDeg) * 1.05);
      EXPECT_GT(fwd.decel_mps2, 0.1);
    }
  }
  // The 5 s pulse plateaus at eq. 18.
  EXPECT_NEAR(r.fig9_pulses[8].peak_speed_mps, plateau, 0.05 * plateau);
  // The trace is sampled at 20 Hz over the whole maneuver and ends at rest.
  ASSERT_GT(r.fig9.size(), 1000u);
  EXPECT_NEAR(r.fig9[1].t_s - r.fig9[0].t_s, 0.05, 1e-6);
  EXPECT_LT(std::abs(r.fig9.back().v_true_mps), 0.05);
}

TEST(MotionValidation, HoverStatisticsMatchThePaper)
{
  const HoverStats& h = result().hover;
  EXPECT_EQ(h.runs, 10);
  EXPECT_EQ(h.samples, 10u * 7000u);  // 35 s at 200 Hz, 10 times (the paper: 60k samples)
  // The simulator's velocity noise is calibrated to 4.1.1: within 25 % of the paper's figures.
  EXPECT_NEAR(h.velocity_mean_abs_mps, PaperFigures::kHoverVelocityMeanAbsMps, 0.25 * 0.0422);
  EXPECT_NEAR(h.velocity_var_m2ps2, PaperFigures::kHoverVelocityVarM2ps2, 0.25 * 0.0012);
  // The integrated position drifts about as far as the paper's 0.07 m (factor 2).
  EXPECT_GT(h.position_mean_abs_m, 0.5 * PaperFigures::kHoverPositionMeanAbsM);
  EXPECT_LT(h.position_mean_abs_m, 2.0 * PaperFigures::kHoverPositionMeanAbsM);
}

TEST(MotionValidation, OutputsCarryEveryFigure)
{
  const std::string json = toJson(result());
  for (const char* key :
       {"\"table1_s005_v_mps\"", "\"table1_s025_paper_theta_deg\"", "\"hover_velocity_mean_abs_mps\"",
        "\"paper_hover_position_var_m2\"", "\"fig9_fwd_5000ms_accel_mps2\"", "\"units\"", "\"description\""})
  {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  EXPECT_EQ(json.find("nan"), std::string::npos);
  const std::string csv = fig9Csv(result());
  EXPECT_EQ(csv.rfind("t_s,command,v_reported_mps,v_true_mps,pitch_deg\n", 0), 0u);
  EXPECT_NE(summaryTable(result()).find("Table 1"), std::string::npos);
}

TEST(MotionValidation, RefusesBadParameters)
{
  MotionValidationParams p;
  p.table1_window_s = 6.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  MotionValidationParams q;
  q.hover_runs = 0;
  EXPECT_THROW(runMotionValidation(ardrone_sim::SimParams(), q), std::invalid_argument);
}

}  // namespace
}  // namespace ardrone_tools
