#ifndef ARDRONE_TOOLS_DEAD_RECKONING_H
#define ARDRONE_TOOLS_DEAD_RECKONING_H

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardrone_autopilot/autopilot_config.h"
#include "ardrone_autopilot/flight_plan.h"
#include "ardrone_ekf/params.h"
#include "ardrone_sim/simulator.h"
#include "ardrone_tools/ekf_calibration.h"

namespace ardrone_tools
{
// A flight of the simulator core flown by the waypoint follower on ground truth, with the EKF core
// dead-reckoning on the simulated sensors (no fixes) in the same process: what
// `sim.launch localization:=false` does, without ROS and at full speed. The EKF gets the
// measurements the simulator node publishes (same covariances, see ardrone_sim's ros/conversions.cpp).
struct DeadReckoningSetup
{
  ardrone_sim::SimParams sim;
  std::shared_ptr<const ardrone_sim::World> world;
  ardrone_sim::SensorMounts mounts = ardrone_sim::SensorMounts::defaults();
  ardrone_autopilot::AutopilotConfig autopilot;
  ardrone_autopilot::FlightPlan plan;
  ardrone_ekf::EkfParams ekf;
  int rounds = 1;
  double sample_period_s = 0.1;  // error samples (s of simulated time)
  double start_delay_s = 2.0;    // on the ground before take-off
  double hover_s = 0.0;          // > 0: take off and hover this long instead of flying the plan
  bool run_ekf = true;           // false: only the calibration data (no error samples)
};

// The suite's shipped configuration: config/sim.yaml with the given world (gym, concrete), frames.yaml,
// autopilot.yaml, the flight (config/flights/<flight>.yaml) and config/ekf.yaml, take-off at the
// plan's first waypoint heading +x (as sim.launch). Throws std::invalid_argument / std::runtime_error
// naming the file at fault.
DeadReckoningSetup loadSuiteSetup(const std::string& config_dir, const std::string& world, const std::string& flight,
                                  int rounds);

// One sample of the horizontal error of the EKF against the truth, with its covariance.
struct ErrorSample
{
  double t_s = 0.0;
  int round = 0;  // 0-based round of the flight the drone is in
  Eigen::Vector2d error_m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_m2 = Eigen::Matrix2d::Zero();
  double yaw_error_rad = 0.0;
  double yaw_var_rad2 = 0.0;
};

struct FlightResult
{
  bool succeeded = false;
  std::string failure;
  double flight_s = 0.0;
  std::vector<ErrorSample> errors;  // airborne, from take-off to the start of the landing
  CalibrationData calibration;      // the airborne sensor samples beside the truth
};

FlightResult flyDeadReckoning(const DeadReckoningSetup& setup);

// Per-round consistency figures of a set of error samples (pooled over runs).
struct RoundStats
{
  int round = 0;
  size_t samples = 0;
  double within_1sigma = 0.0;  // fraction with |e| <= sigma, sigma = sqrt(var_x + var_y)
  double within_3sigma = 0.0;
  double mean_nees = 0.0;  // 2-D NEES e' P^-1 e averaged over the round (2 if consistent)
  double max_error_m = 0.0;
  double sigma_end_m = 0.0;      // sigma at the round's last sample (mean over runs)
  double rms_error_end_m = 0.0;  // RMS over runs of the error at the round's last sample
  double yaw_mean_nees = 0.0;    // 1-D NEES of the yaw
  double yaw_max_error_rad = 0.0;
  double yaw_sigma_end_rad = 0.0;
};

std::vector<RoundStats> roundStats(const std::vector<std::vector<ErrorSample>>& runs, int rounds);

// The table of the issue: samples within 3 sigma, largest error, sigma at the round's end (+ 1 sigma, NEES).
std::string formatRoundTable(const std::vector<RoundStats>& stats);

}  // namespace ardrone_tools

#endif  // ARDRONE_TOOLS_DEAD_RECKONING_H
