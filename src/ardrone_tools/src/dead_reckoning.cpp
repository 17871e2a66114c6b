#include "ardrone_tools/dead_reckoning.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>
#include <Eigen/Geometry>

#include "ardrone_autopilot/waypoint_follower.h"
#include "ardrone_ekf/config_yaml.h"
#include "ardrone_ekf/ekf.h"
#include "ardrone_sim/command.h"
#include "ardrone_sim/sim_config.h"
#include "ardrone_sim/world.h"

namespace ardrone_tools
{
namespace
{
double sq(double v)
{
  return v * v;
}

double wrap(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

// The variance of a switchable noise source, as the simulator node reports it.
double noiseVar(bool on, double sigma)
{
  return on ? sigma * sigma : 0.0;
}

Eigen::Quaterniond fromRpy(double roll, double pitch, double yaw)
{
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

// The measurements of one navdata sample as the simulator node publishes them (/ardrone/imu,
// /ardrone/velocity, /ardrone/sonar) and the EKF node converts them.
struct SampleMeasurements
{
  ardrone_ekf::ImuMeasurement imu;
  ardrone_ekf::AccelMeasurement accel;
  ardrone_ekf::VelocityMeasurement velocity;
  bool has_sonar = false;
  ardrone_ekf::SonarMeasurement sonar;
};

SampleMeasurements measurementsOf(const ardrone_sim::SensorSample& s, const ardrone_sim::NoiseParams& n,
                                  const ardrone_sim::SonarParams& sonar)
{
  SampleMeasurements m;
  m.imu.stamp_s = s.time_s;
  m.imu.orientation = fromRpy(s.roll_rad, s.pitch_rad, s.yaw_rad);
  const bool att = n.on(n.attitude.enabled);
  const double tilt_var = noiseVar(att, n.attitude.sigma_rad) + noiseVar(att, n.attitude.trim_sigma_rad);
  const double yaw_var =
      noiseVar(att, n.attitude.sigma_rad) + noiseVar(n.on(n.yaw_drift.enabled), 60.0 * n.yaw_drift.rate_sigma_radps);
  m.imu.orientation_cov = Eigen::Vector3d(tilt_var, tilt_var, yaw_var).asDiagonal();
  m.imu.gyro_radps = s.angular_velocity_radps;
  m.accel.stamp_s = s.time_s;
  m.accel.accel_mps2 = s.linear_acceleration_mps2;
  m.accel.cov = Eigen::Matrix3d::Identity() * noiseVar(n.on(n.imu.enabled), n.imu.accel_sigma_mps2);
  m.velocity.stamp_s = s.time_s;
  m.velocity.velocity_mps = s.velocity_mps;
  const bool vel = n.on(n.velocity.enabled);
  const double vxy_var =
      vel ? 0.5 * (n.velocity.norm_variance_m2ps2 + n.velocity.mean_abs_mps * n.velocity.mean_abs_mps) : 0.0;
  m.velocity.cov = Eigen::Vector3d(vxy_var, vxy_var, noiseVar(vel, n.velocity.vertical_sigma_mps)).asDiagonal();
  if (s.sonar_updated)
  {
    m.has_sonar = true;
    m.sonar.stamp_s = s.sonar_time_s;
    m.sonar.range_m = s.sonar_valid ? s.sonar_range_m : std::numeric_limits<double>::infinity();
    m.sonar.min_range_m = sonar.min_range_m;
    m.sonar.max_range_m = sonar.max_range_m;
  }
  return m;
}

// The range the EKF's sonar model expects over the floor at the true pose (the first echo of a cone
// of that half angle: the height over the cosine of the beam's tilt less the half angle).
double expectedFloorRange(const ardrone_sim::DroneState& truth, const Eigen::Isometry3d& T_base_sonar,
                          double cone_half_angle_rad)
{
  const Eigen::Matrix3d R = truth.rotation();
  const Eigen::Vector3d beam = T_base_sonar.linear() * Eigen::Vector3d::UnitX();
  const double c = -R.row(2).dot(beam);
  const double z = truth.position_m.z() + R.row(2).dot(T_base_sonar.translation());
  const double tilt = std::acos(std::clamp(c, -1.0, 1.0));
  return c > 0.1 ? z / std::cos(std::max(0.0, tilt - cone_half_angle_rad)) : std::numeric_limits<double>::quiet_NaN();
}

ardrone_sim::PilotCommand pilotCommand(const ardrone_autopilot::DriveCommand& c)
{
  if (c.hover)
  {
    return ardrone_sim::PilotCommand();
  }
  // As the autopilot's toTwist() and the simulator's cmd_vel rule: angular.x = 1 means "no hover".
  const ardrone_autopilot::DriveCommand k = c.clamped();
  return ardrone_sim::commandFromTwist(k.tilt_forward, k.tilt_left, k.climb, 1.0, 0.0, k.turn_left).command;
}
}  // namespace

DeadReckoningSetup loadSuiteSetup(const std::string& config_dir, const std::string& world, const std::string& flight,
                                  int rounds)
{
  DeadReckoningSetup setup;
  const std::string sim_yaml = config_dir + "/sim.yaml";
  std::vector<std::string> unknown;
  ardrone_sim::SimConfig sim;
  try
  {
    sim = ardrone_sim::simConfigFromYaml(YAML::LoadFile(sim_yaml), &unknown);
  }
  catch (const YAML::Exception& e)
  {
    throw std::invalid_argument(sim_yaml + ": " + e.what());
  }
  setup.sim = sim.sim;
  setup.world = std::make_shared<ardrone_sim::World>(ardrone_sim::loadWorld(config_dir + "/worlds/" + world + ".yaml"));
  setup.mounts = ardrone_sim::loadSensorMounts(config_dir + "/frames.yaml");
  ardrone_autopilot::applyYaml(YAML::LoadFile(config_dir + "/autopilot.yaml"), &setup.autopilot, false);
  setup.autopilot.rounds = rounds;
  setup.plan = ardrone_autopilot::loadFlightPlan(config_dir + "/flights/" + flight + ".yaml");
  ardrone_autopilot::checkFlightPlan(setup.plan, setup.autopilot.limits);
  setup.ekf = ardrone_ekf::loadConfigYaml(config_dir + "/ekf.yaml", nullptr).ekf;
  setup.rounds = rounds;
  if (!setup.plan.waypoints.empty())
  {
    setup.sim.initial_pose.x_m = setup.plan.waypoints.front().x_m;
    setup.sim.initial_pose.y_m = setup.plan.waypoints.front().y_m;
  }
  setup.sim.initial_pose.yaw_rad = 0.0;
  return setup;
}

FlightResult flyDeadReckoning(const DeadReckoningSetup& setup)
{
  ardrone_sim::SimParams sp = setup.sim;
  // Nothing here looks at images: the slowest frame rate keeps the renderer out of the way.
  sp.bottom_camera.fps = 0.1;
  sp.front_camera.fps = 0.1;
  if (setup.hover_s > 0.0)
  {
    // A long calibration hover outlasts any battery: this one lasts the hover.
    sp.motion.battery_flight_time_s = std::max(sp.motion.battery_flight_time_s, 2.0 * (setup.hover_s + 60.0));
  }
  ardrone_sim::Simulator sim(sp, setup.world, setup.mounts);

  ardrone_ekf::EkfParams ep = setup.ekf;
  const ardrone_sim::DroneState& truth0 = sim.truth();
  ep.initial_pose = {{truth0.position_m.x(), truth0.position_m.y(), truth0.position_m.z(), truth0.yaw_rad}};
  ep.fuse_pose = false;
  // Every measurement arrives in order: the filter mathematics alone (no history) is the Estimator's result.
  const ardrone_ekf::Ekf ekf = [&]()
  {
    ardrone_ekf::Ekf e(ep);
    const Eigen::Isometry3d& T = setup.mounts.T_base_sonar;
    e.setSonarMount(T.translation(), Eigen::Quaterniond(T.linear()));
    return e;
  }();
  const Eigen::Isometry3d& T_bs = setup.mounts.T_base_sonar;
  ardrone_ekf::FilterState filter = ekf.initialState(sim.time());
  const auto process = [&](const ardrone_ekf::Measurement& meas)
  {
    ekf.predictTo(filter, meas);
    ekf.update(filter, meas);
  };

  const bool hover_only = setup.hover_s > 0.0;
  std::unique_ptr<ardrone_autopilot::WaypointFollower> follower;
  if (!hover_only)
  {
    follower = std::make_unique<ardrone_autopilot::WaypointFollower>(
        setup.autopilot.follower, setup.autopilot.controller, setup.plan.expandRounds(setup.rounds));
  }
  const size_t per_round = std::max<size_t>(1, setup.plan.waypoints.size());
  const double tick_s = 1.0 / setup.autopilot.rate_hz;
  const double t_start = sim.time() + setup.start_delay_s;
  const double t_limit = t_start + (hover_only ? setup.hover_s + 30.0 : 150.0 * setup.rounds + 60.0);
  double next_tick = sim.time();
  double next_sample = sim.time();
  double hover_end = -1.0;
  bool started = false;
  FlightResult result;
  result.calibration.source = "in-process simulator flight";
  ardrone_autopilot::FollowerState state = ardrone_autopilot::FollowerState::kIdle;

  while (sim.time() < t_limit)
  {
    sim.step();
    const double t = sim.time();
    const ardrone_sim::DroneState& truth = sim.truth();
    const ardrone_sim::SensorSample& s = sim.sensors();
    const SampleMeasurements m = measurementsOf(s, sp.noise, sp.sensors.sonar);
    if (setup.run_ekf)
    {
      process(m.imu);
      process(m.accel);
      process(m.velocity);
      if (m.has_sonar)
      {
        process(m.sonar);
      }
    }

    const bool flying = truth.flight_state == ardrone_sim::FlightState::kHovering ||
                        truth.flight_state == ardrone_sim::FlightState::kFlying;
    if (flying)
    {
      NavSample ns;
      ns.t_s = t;
      ns.v_reported_mps = s.velocity_mps.head<2>();
      ns.v_true_mps = truth.headingVelocity().head<2>();
      ns.yaw_reported_rad = s.yaw_rad;
      ns.yaw_true_rad = truth.yaw_rad;
      result.calibration.nav.push_back(ns);
      if (m.has_sonar && s.sonar_valid)
      {
        result.calibration.sonar.push_back(
            {s.sonar_time_s, s.sonar_range_m, expectedFloorRange(truth, T_bs, ep.sonar_cone_half_angle_rad)});
      }
    }

    if (t + 1e-9 >= next_tick)
    {
      next_tick += tick_s;
      if (hover_only)
      {
        if (!started && t >= t_start)
        {
          started = true;
          sim.flatTrim();
          sim.takeoff();
        }
        if (started && hover_end < 0.0 && truth.flight_state == ardrone_sim::FlightState::kHovering)
        {
          hover_end = t + setup.hover_s;
        }
        if (hover_end > 0.0 && t >= hover_end)
        {
          result.succeeded = true;
          break;
        }
      }
      else
      {
        ardrone_autopilot::DroneState pose;
        pose.stamp_s = t;
        pose.p_map_m = truth.position_m;
        pose.v_map_mps = truth.velocity_mps;
        pose.yaw_rad = truth.yaw_rad;
        follower->addPose(pose, t);
        using ardrone_autopilot::ReportedFlightState;
        ReportedFlightState reported = ReportedFlightState::kUnknown;
        switch (truth.flight_state)
        {
          case ardrone_sim::FlightState::kLanded:
            reported = ReportedFlightState::kLanded;
            break;
          case ardrone_sim::FlightState::kTakingOff:
            reported = ReportedFlightState::kTakingOff;
            break;
          case ardrone_sim::FlightState::kHovering:
          case ardrone_sim::FlightState::kFlying:
            reported = ReportedFlightState::kFlying;
            break;
          case ardrone_sim::FlightState::kLanding:
            reported = ReportedFlightState::kLanding;
            break;
          default:
            break;
        }
        follower->setReportedState(reported);
        if (!started && t >= t_start)
        {
          started = true;
          result.flight_s = -t;
          follower->start(t);
        }
        const ardrone_autopilot::FollowerOutput out = follower->update(t);
        if (out.action == ardrone_autopilot::DroneAction::kTakeoff)
        {
          sim.takeoff();
        }
        else if (out.action == ardrone_autopilot::DroneAction::kLand)
        {
          sim.land();
        }
        if (out.send_command)
        {
          sim.setCommand(pilotCommand(out.command));
        }
        state = follower->state();
        if (follower->done())
        {
          result.succeeded = follower->succeeded();
          result.failure = follower->failure();
          result.flight_s += t;
          break;
        }
      }
    }

    const bool sampled = hover_only ? hover_end > 0.0
                                    : (state == ardrone_autopilot::FollowerState::kFlying ||
                                       state == ardrone_autopilot::FollowerState::kHolding);
    if (setup.run_ekf && sampled && flying && t + 1e-9 >= next_sample)
    {
      next_sample = t + setup.sample_period_s;
      const ardrone_ekf::FilterState& f = filter;
      ErrorSample e;
      e.t_s = t;
      if (follower)
      {
        const size_t target = follower->targetIndex();
        e.round = std::min<int>(setup.rounds - 1, target == 0 ? 0 : static_cast<int>((target - 1) / per_round));
      }
      e.error_m = f.x.segment<2>(ardrone_ekf::kPx) - truth.position_m.head<2>();
      e.cov_m2 = f.P.block<2, 2>(ardrone_ekf::kPx, ardrone_ekf::kPx);
      e.yaw_error_rad = wrap(f.x(ardrone_ekf::kYaw) - truth.yaw_rad);
      e.yaw_var_rad2 = f.P(ardrone_ekf::kYaw, ardrone_ekf::kYaw);
      result.errors.push_back(e);
    }
  }
  if (!result.succeeded && result.failure.empty())
  {
    result.failure = "the flight did not end within its time limit";
  }
  return result;
}

std::vector<RoundStats> roundStats(const std::vector<std::vector<ErrorSample>>& runs, int rounds)
{
  std::vector<RoundStats> out(rounds);
  std::vector<size_t> in1(rounds, 0), in3(rounds, 0), ends(rounds, 0);
  std::vector<double> nees(rounds, 0.0), yaw_nees(rounds, 0.0), sigma_end(rounds, 0.0), yaw_sigma_end(rounds, 0.0),
      error_end_sq(rounds, 0.0);
  for (const auto& run : runs)
  {
    for (size_t i = 0; i < run.size(); ++i)
    {
      const ErrorSample& e = run[i];
      if (e.round < 0 || e.round >= rounds)
      {
        continue;
      }
      RoundStats& r = out[e.round];
      const double sigma = std::sqrt(e.cov_m2.trace());
      const double err = e.error_m.norm();
      ++r.samples;
      in1[e.round] += err <= sigma ? 1 : 0;
      in3[e.round] += err <= 3.0 * sigma ? 1 : 0;
      nees[e.round] += e.error_m.dot(e.cov_m2.ldlt().solve(e.error_m));
      yaw_nees[e.round] += sq(e.yaw_error_rad) / std::max(e.yaw_var_rad2, 1e-30);
      r.max_error_m = std::max(r.max_error_m, err);
      r.yaw_max_error_rad = std::max(r.yaw_max_error_rad, std::abs(e.yaw_error_rad));
      if (i + 1 == run.size() || run[i + 1].round != e.round)
      {
        sigma_end[e.round] += sigma;
        error_end_sq[e.round] += err * err;
        yaw_sigma_end[e.round] += std::sqrt(e.yaw_var_rad2);
        ++ends[e.round];
      }
    }
  }
  for (int k = 0; k < rounds; ++k)
  {
    RoundStats& r = out[k];
    r.round = k;
    if (r.samples == 0)
    {
      continue;
    }
    const double n = static_cast<double>(r.samples);
    r.within_1sigma = in1[k] / n;
    r.within_3sigma = in3[k] / n;
    r.mean_nees = nees[k] / n;
    r.yaw_mean_nees = yaw_nees[k] / n;
    r.sigma_end_m = ends[k] > 0 ? sigma_end[k] / ends[k] : 0.0;
    r.rms_error_end_m = ends[k] > 0 ? std::sqrt(error_end_sq[k] / ends[k]) : 0.0;
    r.yaw_sigma_end_rad = ends[k] > 0 ? yaw_sigma_end[k] / ends[k] : 0.0;
  }
  return out;
}

std::string formatRoundTable(const std::vector<RoundStats>& stats)
{
  std::ostringstream s;
  const auto row = [&](const char* name, auto value)
  {
    s << "| " << std::left << std::setw(26) << name << std::right;
    for (const RoundStats& r : stats)
    {
      s << " | " << std::setw(5) << value(r);
    }
    s << " |\n";
  };
  s << std::fixed;
  // Shares to a tenth of a percent: the bounds (95 % within 3 sigma, 80 % within 1 sigma)
  // must not be decided by rounding.
  const auto percent1 = [](double share)
  {
    std::ostringstream o;
    o << std::fixed << std::setprecision(1) << 100.0 * share << "%";
    return o.str();
  };
  row("round", [](const RoundStats& r) { return std::to_string(r.round + 1); });
  row("samples within 3 sigma", [&](const RoundStats& r) { return percent1(r.within_3sigma); });
  row("samples within 1 sigma", [&](const RoundStats& r) { return percent1(r.within_1sigma); });
  const auto fixed2 = [](double v)
  {
    std::ostringstream o;
    o << std::fixed << std::setprecision(2) << v;
    return o.str();
  };
  row("largest error (m)", [&](const RoundStats& r) { return fixed2(r.max_error_m); });
  row("sigma at round end (m)", [&](const RoundStats& r) { return fixed2(r.sigma_end_m); });
  row("RMS error at round end (m)", [&](const RoundStats& r) { return fixed2(r.rms_error_end_m); });
  row("2-D NEES, round mean", [&](const RoundStats& r) { return fixed2(r.mean_nees); });
  row("yaw NEES, round mean", [&](const RoundStats& r) { return fixed2(r.yaw_mean_nees); });
  const auto fixed3 = [](double v)
  {
    std::ostringstream o;
    o << std::fixed << std::setprecision(3) << v;
    return o.str();
  };
  row("largest yaw error (rad)", [&](const RoundStats& r) { return fixed3(r.yaw_max_error_rad); });
  row("yaw sigma at round end (rad)", [&](const RoundStats& r) { return fixed3(r.yaw_sigma_end_rad); });
  return s.str();
}

}  // namespace ardrone_tools
