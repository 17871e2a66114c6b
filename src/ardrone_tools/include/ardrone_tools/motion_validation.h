#ifndef ARDRONE_TOOLS_MOTION_VALIDATION_H
#define ARDRONE_TOOLS_MOTION_VALIDATION_H

#include <cstdint>
#include <string>
#include <vector>

#include "ardrone_sim/simulator.h"

namespace ardrone_tools
{
// The paper's motion-model validation (section 4.1), run on ardrone_sim_core without ROS:
// Table 1 (5 s pitch pulses at s = 0.05 .. 0.25), Figure 9 (pulses of 0.1 .. 5 s at s = 0.15,
// forward then backward) and the hover statistics of 4.1.1 (35 s hovers x 10).
struct MotionValidationParams
{
  std::vector<double> table1_signals{0.05, 0.10, 0.15, 0.20, 0.25};
  double table1_pulse_s = 5.0;   // length of each Table 1 pulse
  double table1_window_s = 2.0;  // statistics over the last this-many seconds of the pulse
  double settle_s = 3.0;         // hover after take-off before any experiment starts
  double fig9_signal = 0.15;
  std::vector<double> fig9_pulses_s{0.1, 1.0, 2.0, 3.0, 5.0};
  double fig9_stop_s = 8.0;  // null signal (zero tilt) after each pulse, long enough to stop
  double fig9_sample_period_s = 0.05;
  int hover_runs = 10;
  double hover_s = 35.0;
  uint64_t seed = 1;

  void validate() const;
};

// One column of Table 1: the drone's reported (navdata) forward speed and pitch over the last
// window of a pulse of control signal s: mean of |v| (m/s) and |pitch| (deg) with their standard
// deviations, the true mean speed, and eq. 18's prediction 0.2967 s theta_max.
struct PulseStats
{
  double signal = 0.0;
  double v_mean_mps = 0.0;
  double v_std_mps = 0.0;
  double theta_mean_deg = 0.0;
  double theta_std_deg = 0.0;
  double v_true_mean_mps = 0.0;
  double v_eq18_mps = 0.0;
  size_t samples = 0;
};

// Figure 9: the velocity response over time (t from the first pulse's start).
struct TraceSample
{
  double t_s = 0.0;
  double command = 0.0;  // control signal s, forward positive
  double v_reported_mps = 0.0;
  double v_true_mps = 0.0;
  double pitch_deg = 0.0;  // reported pitch, REP-103 (nose down positive)
};

// Per Figure 9 pulse: peak true speed, and the slopes of the speed-up (from 100 ms after the
// pulse start until 90 % of eq. 18's speed or the pulse end) and of the slow-down after it.
struct PulseResponse
{
  double duration_s = 0.0;
  double direction = 1.0;  // +1 forward, -1 backward
  double peak_speed_mps = 0.0;
  double accel_mps2 = 0.0;
  double decel_mps2 = 0.0;
};

// Section 4.1.1: over every sample of the hovers, the reported horizontal speed (norm of the
// velocity vector; its error, the drone being meant to stand still) as mean and sample variance,
// and the horizontal position obtained by integrating the reported velocity from each hover's
// start (mean absolute error and sample variance). The true position error (the simulator's
// wander) is reported beside it.
struct HoverStats
{
  int runs = 0;
  size_t samples = 0;
  double velocity_mean_abs_mps = 0.0;
  double velocity_var_m2ps2 = 0.0;
  double position_mean_abs_m = 0.0;
  double position_var_m2 = 0.0;
  double true_position_mean_abs_m = 0.0;
};

struct MotionValidationResult
{
  double theta_max_deg = 0.0;
  // Least-squares c of v = c theta through the Table 1 points (the paper: 0.2967 m/s per deg).
  double fitted_c_mps_per_deg = 0.0;
  std::vector<PulseStats> table1;
  std::vector<TraceSample> fig9;
  std::vector<PulseResponse> fig9_pulses;
  HoverStats hover;
};

// The paper's figures, for printing beside the simulator's.
struct PaperFigures
{
  static const std::vector<double>& table1Signals();
  static const std::vector<double>& table1VelocityMps();
  static const std::vector<double>& table1VelocityStdMps();
  static const std::vector<double>& table1ThetaDeg();
  static const std::vector<double>& table1ThetaStdDeg();
  static constexpr double kEq18C = 0.2967;  // m/s per deg
  static constexpr double kPTheta = 0.057;  // rad per m/s
  static constexpr double kHoverVelocityMeanAbsMps = 0.0422;
  static constexpr double kHoverVelocityVarM2ps2 = 0.0012;
  static constexpr double kHoverPositionMeanAbsM = 0.0707;
  static constexpr double kHoverPositionVarM2 = 0.0012;
};

PulseStats runTable1Pulse(const ardrone_sim::SimParams& sim, const MotionValidationParams& params, double signal,
                          uint64_t seed);
std::vector<TraceSample> runFigure9(const ardrone_sim::SimParams& sim, const MotionValidationParams& params,
                                    uint64_t seed, std::vector<PulseResponse>* responses);
HoverStats runHover(const ardrone_sim::SimParams& sim, const MotionValidationParams& params);
// Every experiment; each run gets its own seed derived from params.seed (deterministic).
MotionValidationResult runMotionValidation(const ardrone_sim::SimParams& sim, const MotionValidationParams& params);

// The flat JSON object of the figures (numbers, plus "units" and "description").
std::string toJson(const MotionValidationResult& result);
// The Figure 9 trace as CSV (t_s,command,v_reported_mps,v_true_mps,pitch_deg).
std::string fig9Csv(const MotionValidationResult& result);
// The printed tables, the paper's values beside the simulator's.
std::string summaryTable(const MotionValidationResult& result);

}  // namespace ardrone_tools

#endif  // ARDRONE_TOOLS_MOTION_VALIDATION_H
