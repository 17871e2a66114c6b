#include "ardrone_tools/motion_validation.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <opencv2/core.hpp>

#include "ardrone_sim/world.h"

namespace ardrone_tools
{
namespace
{
constexpr double kRadToDeg = 180.0 / M_PI;

// Mean and sample standard deviation.
std::pair<double, double> meanStd(const std::vector<double>& v)
{
  if (v.empty())
  {
    return {0.0, 0.0};
  }
  double sum = 0.0;
  for (double x : v)
  {
    sum += x;
  }
  const double mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v)
  {
    ss += (x - mean) * (x - mean);
  }
  const double var = v.size() > 1 ? ss / static_cast<double>(v.size() - 1) : 0.0;
  return {mean, std::sqrt(var)};
}

// Least-squares slope of y over t.
double slope(const std::vector<double>& t, const std::vector<double>& y)
{
  if (t.size() < 3)
  {
    return 0.0;
  }
  const auto mt = meanStd(t).first;
  const auto my = meanStd(y).first;
  double num = 0.0;
  double den = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
  {
    num += (t[i] - mt) * (y[i] - my);
    den += (t[i] - mt) * (t[i] - mt);
  }
  return den > 0.0 ? num / den : 0.0;
}

// A flat, featureless floor large enough for every run (the validation needs no texture).
std::shared_ptr<const ardrone_sim::World> flatWorld()
{
  const cv::Mat grey(64, 64, CV_8UC3, cv::Scalar(128, 128, 128));
  auto world = std::make_shared<ardrone_sim::World>(ardrone_sim::makeWorld(grey, 1.0, Eigen::Vector2d(-32.0, -32.0)));
  world->source = "motion validation: flat 64 m x 64 m floor";
  return world;
}

// The simulator for one run: the given model with its own seed, starting at the origin; the
// cameras slowed to 1 frame/s because nothing here looks at them.
std::unique_ptr<ardrone_sim::Simulator> makeSimulator(const ardrone_sim::SimParams& base, uint64_t seed)
{
  ardrone_sim::SimParams p = base;
  p.seed = seed;
  p.initial_pose = ardrone_sim::InitialPose();
  p.bottom_camera.fps = 1.0;
  p.front_camera.fps = 1.0;
  return std::make_unique<ardrone_sim::Simulator>(p, flatWorld());
}

ardrone_sim::PilotCommand hoverCommand()
{
  return ardrone_sim::PilotCommand();
}

ardrone_sim::PilotCommand tiltCommand(double forward)
{
  ardrone_sim::PilotCommand c;
  c.hover = false;
  c.forward = forward;
  return c;
}

void stepFor(ardrone_sim::Simulator* sim, double seconds)
{
  const int steps = static_cast<int>(std::lround(seconds / sim->params().step_s));
  for (int i = 0; i < steps; ++i)
  {
    sim->step();
  }
}

// Flat trim on the ground (as before any real flight), take off, wait for the firmware to report
// hovering (at most 20 s), then hover settle_s.
void takeOffAndSettle(ardrone_sim::Simulator* sim, double settle_s)
{
  sim->setCommand(hoverCommand());
  sim->flatTrim();
  if (!sim->takeoff())
  {
    throw std::runtime_error("motion validation: the simulator refused to take off");
  }
  const double deadline = sim->time() + 20.0;
  while (sim->truth().flight_state != ardrone_sim::FlightState::kHovering && sim->time() < deadline)
  {
    sim->step();
  }
  if (sim->truth().flight_state != ardrone_sim::FlightState::kHovering)
  {
    throw std::runtime_error("motion validation: the simulator did not reach hover 20 s after take-off");
  }
  stepFor(sim, settle_s);
}

std::string fmt(double v, int precision = 4)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

std::string signalKey(double s)
{
  std::ostringstream k;
  k << std::setw(3) << std::setfill('0') << std::lround(s * 100.0);
  return k.str();
}
}  // namespace

void MotionValidationParams::validate() const
{
  auto positive = [](double v, const char* name)
  {
    if (!(std::isfinite(v) && v > 0.0))
    {
      throw std::invalid_argument(std::string("motion validation: ") + name + " must be > 0");
    }
  };
  if (table1_signals.empty())
  {
    throw std::invalid_argument("motion validation: table1_signals is empty");
  }
  for (double s : table1_signals)
  {
    if (!(s > 0.0 && s <= 1.0))
    {
      throw std::invalid_argument("motion validation: every table1 signal must be in (0, 1]");
    }
  }
  positive(table1_pulse_s, "table1_pulse_s");
  positive(table1_window_s, "table1_window_s");
  if (table1_window_s > table1_pulse_s)
  {
    throw std::invalid_argument("motion validation: table1_window_s must not exceed table1_pulse_s");
  }
  if (!(settle_s >= 0.0))
  {
    throw std::invalid_argument("motion validation: settle_s must be >= 0");
  }
  if (!(fig9_signal > 0.0 && fig9_signal <= 1.0))
  {
    throw std::invalid_argument("motion validation: fig9_signal must be in (0, 1]");
  }
  for (double d : fig9_pulses_s)
  {
    positive(d, "every fig9 pulse");
  }
  positive(fig9_stop_s, "fig9_stop_s");
  positive(fig9_sample_period_s, "fig9_sample_period_s");
  if (hover_runs < 1)
  {
    throw std::invalid_argument("motion validation: hover_runs must be >= 1");
  }
  positive(hover_s, "hover_s");
}

const std::vector<double>& PaperFigures::table1Signals()
{
  static const std::vector<double> v{0.05, 0.10, 0.15, 0.20, 0.25};
  return v;
}
const std::vector<double>& PaperFigures::table1VelocityMps()
{
  static const std::vector<double> v{0.4044, 0.6284, 1.4427, 1.7587, 2.2094};
  return v;
}
const std::vector<double>& PaperFigures::table1VelocityStdMps()
{
  static const std::vector<double> v{0.096, 0.226, 0.070, 0.126, 0.165};
  return v;
}
const std::vector<double>& PaperFigures::table1ThetaDeg()
{
  static const std::vector<double> v{1.4654, 2.9025, 4.1227, 5.7457, 7.4496};
  return v;
}
const std::vector<double>& PaperFigures::table1ThetaStdDeg()
{
  static const std::vector<double> v{0.455, 0.593, 0.482, 0.552, 0.921};
  return v;
}

PulseStats runTable1Pulse(const ardrone_sim::SimParams& sim_params, const MotionValidationParams& params, double signal,
                          uint64_t seed)
{
  auto sim = makeSimulator(sim_params, seed);
  takeOffAndSettle(sim.get(), params.settle_s);
  sim->setCommand(tiltCommand(signal));
  const double dt = sim->params().step_s;
  const int steps = static_cast<int>(std::lround(params.table1_pulse_s / dt));
  const int window = static_cast<int>(std::lround(params.table1_window_s / dt));
  std::vector<double> v;
  std::vector<double> theta;
  std::vector<double> v_true;
  for (int i = 0; i < steps; ++i)
  {
    sim->step();
    if (i >= steps - window)
    {
      v.push_back(std::abs(sim->sensors().velocity_mps.x()));
      theta.push_back(std::abs(sim->sensors().pitch_rad) * kRadToDeg);
      v_true.push_back(std::abs(sim->truth().headingVelocity().x()));
    }
  }
  PulseStats stats;
  stats.signal = signal;
  std::tie(stats.v_mean_mps, stats.v_std_mps) = meanStd(v);
  std::tie(stats.theta_mean_deg, stats.theta_std_deg) = meanStd(theta);
  stats.v_true_mean_mps = meanStd(v_true).first;
  stats.v_eq18_mps = PaperFigures::kEq18C * signal * sim->params().motion.euler_angle_max_rad * kRadToDeg;
  stats.samples = v.size();
  return stats;
}

std::vector<TraceSample> runFigure9(const ardrone_sim::SimParams& sim_params, const MotionValidationParams& params,
                                    uint64_t seed, std::vector<PulseResponse>* responses)
{
  auto sim = makeSimulator(sim_params, seed);
  takeOffAndSettle(sim.get(), params.settle_s);
  const double dt = sim->params().step_s;
  const double s = params.fig9_signal;
  const double v_eq18 = PaperFigures::kEq18C * s * sim->params().motion.euler_angle_max_rad * kRadToDeg;
  const double t0 = sim->time();
  std::vector<TraceSample> trace;
  const int64_t sample_every = std::max<int64_t>(1, std::llround(params.fig9_sample_period_s / dt));
  int64_t step_index = 0;

  // Runs one phase (a pulse or a stop) and returns the true forward speed at every step.
  // A null signal (command 0) is zero tilt, not the firmware's hover.
  auto phase = [&](double command, double seconds, std::vector<double>* t_out, std::vector<double>* v_out)
  {
    sim->setCommand(tiltCommand(command));
    const int steps = static_cast<int>(std::lround(seconds / dt));
    for (int i = 0; i < steps; ++i)
    {
      sim->step();
      const double t = sim->time() - t0;
      const double v_true = sim->truth().headingVelocity().x();
      t_out->push_back(t);
      v_out->push_back(v_true);
      if (step_index++ % sample_every == 0)
      {
        TraceSample sample;
        sample.t_s = t;
        sample.command = command;
        sample.v_reported_mps = sim->sensors().velocity_mps.x();
        sample.v_true_mps = v_true;
        sample.pitch_deg = sim->sensors().pitch_rad * kRadToDeg;
        trace.push_back(sample);
      }
    }
  };

  for (double duration : params.fig9_pulses_s)
  {
    for (double direction : {1.0, -1.0})
    {
      std::vector<double> t_pulse;
      std::vector<double> v_pulse;
      std::vector<double> t_stop;
      std::vector<double> v_stop;
      phase(direction * s, duration, &t_pulse, &v_pulse);
      phase(0.0, params.fig9_stop_s, &t_stop, &v_stop);

      PulseResponse r;
      r.duration_s = duration;
      r.direction = direction;
      std::vector<double> ta;
      std::vector<double> va;
      const double t_start = t_pulse.front() - dt;
      for (size_t i = 0; i < t_pulse.size(); ++i)
      {
        const double speed = direction * v_pulse[i];
        r.peak_speed_mps = std::max(r.peak_speed_mps, speed);
        if (t_pulse[i] >= t_start + 0.1 && speed < 0.9 * v_eq18)
        {
          ta.push_back(t_pulse[i]);
          va.push_back(speed);
        }
      }
      for (double v : v_stop)
      {
        r.peak_speed_mps = std::max(r.peak_speed_mps, direction * v);
      }
      r.accel_mps2 = slope(ta, va);
      std::vector<double> td;
      std::vector<double> vd;
      const double v_end = direction * v_pulse.back();
      for (size_t i = 0; i < t_stop.size(); ++i)
      {
        const double speed = direction * v_stop[i];
        if (t_stop[i] >= t_stop.front() + 0.1 && speed > 0.1 * v_end)
        {
          td.push_back(t_stop[i]);
          vd.push_back(speed);
        }
      }
      r.decel_mps2 = -slope(td, vd);
      if (responses)
      {
        responses->push_back(r);
      }
    }
  }
  return trace;
}

HoverStats runHover(const ardrone_sim::SimParams& sim_params, const MotionValidationParams& params)
{
  std::vector<double> speed;
  std::vector<double> position;
  double true_position_sum = 0.0;
  for (int run = 0; run < params.hover_runs; ++run)
  {
    auto sim = makeSimulator(sim_params, params.seed * 1000 + 100 + static_cast<uint64_t>(run));
    takeOffAndSettle(sim.get(), params.settle_s);
    const double dt = sim->params().step_s;
    const int steps = static_cast<int>(std::lround(params.hover_s / dt));
    const Eigen::Vector2d true_start = sim->truth().position_m.head<2>();
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    for (int i = 0; i < steps; ++i)
    {
      sim->step();
      const ardrone_sim::SensorSample& s = sim->sensors();
      const Eigen::Vector2d v_heading = s.velocity_mps.head<2>();
      const double c = std::cos(s.yaw_rad);
      const double sn = std::sin(s.yaw_rad);
      p += Eigen::Vector2d(c * v_heading.x() - sn * v_heading.y(), sn * v_heading.x() + c * v_heading.y()) * dt;
      speed.push_back(v_heading.norm());
      position.push_back(p.norm());
      true_position_sum += (sim->truth().position_m.head<2>() - true_start).norm();
    }
  }
  HoverStats h;
  h.runs = params.hover_runs;
  h.samples = speed.size();
  const auto sv = meanStd(speed);
  const auto pv = meanStd(position);
  h.velocity_mean_abs_mps = sv.first;
  h.velocity_var_m2ps2 = sv.second * sv.second;
  h.position_mean_abs_m = pv.first;
  h.position_var_m2 = pv.second * pv.second;
  h.true_position_mean_abs_m = true_position_sum / static_cast<double>(speed.size());
  return h;
}

MotionValidationResult runMotionValidation(const ardrone_sim::SimParams& sim, const MotionValidationParams& params)
{
  params.validate();
  sim.validate();
  MotionValidationResult r;
  r.theta_max_deg = sim.motion.euler_angle_max_rad * kRadToDeg;
  double num = 0.0;
  double den = 0.0;
  for (size_t i = 0; i < params.table1_signals.size(); ++i)
  {
    const PulseStats p = runTable1Pulse(sim, params, params.table1_signals[i], params.seed * 1000 + 1 + i);
    num += p.v_mean_mps * p.theta_mean_deg;
    den += p.theta_mean_deg * p.theta_mean_deg;
    r.table1.push_back(p);
  }
  r.fitted_c_mps_per_deg = den > 0.0 ? num / den : 0.0;
  r.fig9 = runFigure9(sim, params, params.seed * 1000 + 50, &r.fig9_pulses);
  r.hover = runHover(sim, params);
  return r;
}

std::string toJson(const MotionValidationResult& r)
{
  std::vector<std::pair<std::string, std::pair<double, std::string>>> values;
  auto add = [&values](const std::string& key, double value, const std::string& unit) {
    values.push_back({key, {value, unit}});
  };
  add("theta_max_deg", r.theta_max_deg, "deg");
  add("eq18_c_fitted_mps_per_deg", r.fitted_c_mps_per_deg, "m/s per deg");
  add("eq18_c_paper_mps_per_deg", PaperFigures::kEq18C, "m/s per deg");
  const auto& ps = PaperFigures::table1Signals();
  for (const PulseStats& p : r.table1)
  {
    const std::string k = "table1_s" + signalKey(p.signal) + "_";
    add(k + "signal", p.signal, "fraction of theta_max");
    add(k + "v_mps", p.v_mean_mps, "m/s");
    add(k + "v_std_mps", p.v_std_mps, "m/s");
    add(k + "theta_deg", p.theta_mean_deg, "deg");
    add(k + "theta_std_deg", p.theta_std_deg, "deg");
    add(k + "v_true_mps", p.v_true_mean_mps, "m/s");
    add(k + "v_eq18_mps", p.v_eq18_mps, "m/s");
    add(k + "v_rel_error_vs_eq18", p.v_eq18_mps > 0.0 ? (p.v_mean_mps - p.v_eq18_mps) / p.v_eq18_mps : 0.0, "fraction");
    add(k + "theta_p_theta_model_deg", PaperFigures::kPTheta * p.v_mean_mps * kRadToDeg, "deg");
    for (size_t i = 0; i < ps.size(); ++i)
    {
      if (std::abs(ps[i] - p.signal) < 1e-9)
      {
        add(k + "paper_v_mps", PaperFigures::table1VelocityMps()[i], "m/s");
        add(k + "paper_v_std_mps", PaperFigures::table1VelocityStdMps()[i], "m/s");
        add(k + "paper_theta_deg", PaperFigures::table1ThetaDeg()[i], "deg");
        add(k + "paper_theta_std_deg", PaperFigures::table1ThetaStdDeg()[i], "deg");
      }
    }
  }
  for (const PulseResponse& p : r.fig9_pulses)
  {
    const std::string k = std::string("fig9_") + (p.direction > 0 ? "fwd_" : "back_") +
                          std::to_string(std::lround(p.duration_s * 1000.0)) + "ms_";
    add(k + "peak_speed_mps", p.peak_speed_mps, "m/s");
    if (p.duration_s >= 1.0)
    {
      add(k + "accel_mps2", p.accel_mps2, "m/s^2");
      add(k + "decel_mps2", p.decel_mps2, "m/s^2");
    }
  }
  add("hover_runs", r.hover.runs, "count");
  add("hover_samples", static_cast<double>(r.hover.samples), "count");
  add("hover_velocity_mean_abs_mps", r.hover.velocity_mean_abs_mps, "m/s");
  add("hover_velocity_var_m2ps2", r.hover.velocity_var_m2ps2, "m^2/s^2");
  add("hover_position_mean_abs_m", r.hover.position_mean_abs_m, "m");
  add("hover_position_var_m2", r.hover.position_var_m2, "m^2");
  add("hover_true_position_mean_abs_m", r.hover.true_position_mean_abs_m, "m");
  add("paper_hover_velocity_mean_abs_mps", PaperFigures::kHoverVelocityMeanAbsMps, "m/s");
  add("paper_hover_velocity_var_m2ps2", PaperFigures::kHoverVelocityVarM2ps2, "m^2/s^2");
  add("paper_hover_position_mean_abs_m", PaperFigures::kHoverPositionMeanAbsM, "m");
  add("paper_hover_position_var_m2", PaperFigures::kHoverPositionVarM2, "m^2");

  std::ostringstream j;
  j << "{\n  \"description\": \"Motion-model validation of the simulator against Dijkshoorn and Visser (2011) "
       "section 4.1: Table 1 (5 s pulses, mean/std of reported |v| and |pitch| over the last 2 s), Figure 9 "
       "(pulse responses at s = 0.15) and the hover statistics of 4.1.1 (reported velocity and integrated "
       "position). paper_* keys are the paper's values.\",\n";
  for (const auto& v : values)
  {
    j << "  \"" << v.first << "\": " << std::setprecision(9) << v.second.first << ",\n";
  }
  j << "  \"units\": {";
  for (size_t i = 0; i < values.size(); ++i)
  {
    j << (i ? ", " : "") << "\"" << values[i].first << "\": \"" << values[i].second.second << "\"";
  }
  j << "}\n}\n";
  return j.str();
}

std::string fig9Csv(const MotionValidationResult& r)
{
  std::ostringstream c;
  c << "t_s,command,v_reported_mps,v_true_mps,pitch_deg\n";
  for (const TraceSample& s : r.fig9)
  {
    c << fmt(s.t_s, 3) << "," << fmt(s.command, 3) << "," << fmt(s.v_reported_mps, 5) << "," << fmt(s.v_true_mps, 5)
      << "," << fmt(s.pitch_deg, 4) << "\n";
  }
  return c.str();
}

std::string summaryTable(const MotionValidationResult& r)
{
  std::ostringstream t;
  t << "Table 1: 5 s pulses, mean over the last 2 s (theta_max = " << fmt(r.theta_max_deg, 1) << " deg)\n";
  t << "     s |  paper v (m/s)   sd | sim v (m/s)   sd | eq.18 v  err % | paper theta (deg)   sd | sim theta (deg)"
       "   sd | 0.057 v (deg)\n";
  const auto& ps = PaperFigures::table1Signals();
  for (const PulseStats& p : r.table1)
  {
    size_t i = 0;
    while (i < ps.size() && std::abs(ps[i] - p.signal) > 1e-9)
    {
      ++i;
    }
    const bool paper = i < ps.size();
    t << std::setw(6) << fmt(p.signal, 2) << " | " << std::setw(14)
      << (paper ? fmt(PaperFigures::table1VelocityMps()[i]) : "-") << std::setw(6)
      << (paper ? fmt(PaperFigures::table1VelocityStdMps()[i], 3) : "-") << " | " << std::setw(11) << fmt(p.v_mean_mps)
      << std::setw(6) << fmt(p.v_std_mps, 3) << " | " << std::setw(7) << fmt(p.v_eq18_mps) << std::setw(7)
      << fmt(100.0 * (p.v_mean_mps - p.v_eq18_mps) / p.v_eq18_mps, 2) << " | " << std::setw(17)
      << (paper ? fmt(PaperFigures::table1ThetaDeg()[i]) : "-") << std::setw(6)
      << (paper ? fmt(PaperFigures::table1ThetaStdDeg()[i], 3) : "-") << " | " << std::setw(15) << fmt(p.theta_mean_deg)
      << std::setw(6) << fmt(p.theta_std_deg, 3) << " | " << std::setw(13)
      << fmt(PaperFigures::kPTheta * p.v_mean_mps * kRadToDeg) << "\n";
  }
  t << "Least-squares v = c theta: c = " << fmt(r.fitted_c_mps_per_deg) << " m/s per deg (paper "
    << fmt(PaperFigures::kEq18C) << ")\n\n";
  t << "Figure 9: pulses at s = 0.15 (true speed)\n";
  t << "  pulse (s)  dir | peak (m/s) | accel (m/s^2) | decel (m/s^2)\n";
  for (const PulseResponse& p : r.fig9_pulses)
  {
    t << std::setw(11) << fmt(p.duration_s, 1) << std::setw(5) << (p.direction > 0 ? "fwd" : "back") << " | "
      << std::setw(10) << fmt(p.peak_speed_mps, 3) << " | " << std::setw(13)
      << (p.duration_s >= 1.0 ? fmt(p.accel_mps2, 3) : "-") << " | " << std::setw(13)
      << (p.duration_s >= 1.0 ? fmt(p.decel_mps2, 3) : "-") << "\n";
  }
  t << "\nHover (section 4.1.1): " << r.hover.runs << " x 35 s, " << r.hover.samples << " samples\n";
  t << "                                        paper   simulator\n";
  t << "  velocity mean abs error (m/s)      " << std::setw(8) << fmt(PaperFigures::kHoverVelocityMeanAbsMps)
    << std::setw(12) << fmt(r.hover.velocity_mean_abs_mps) << "\n";
  t << "  velocity variance (m^2/s^2)        " << std::setw(8) << fmt(PaperFigures::kHoverVelocityVarM2ps2)
    << std::setw(12) << fmt(r.hover.velocity_var_m2ps2) << "\n";
  t << "  position mean abs error (m)        " << std::setw(8) << fmt(PaperFigures::kHoverPositionMeanAbsM)
    << std::setw(12) << fmt(r.hover.position_mean_abs_m) << "\n";
  t << "  position variance (m^2)            " << std::setw(8) << fmt(PaperFigures::kHoverPositionVarM2)
    << std::setw(12) << fmt(r.hover.position_var_m2) << "\n";
  t << "  true position mean abs error (m)   " << std::setw(8) << "-" << std::setw(12)
    << fmt(r.hover.true_position_mean_abs_m) << "\n";
  return t.str();
}

}  // namespace ardrone_tools
