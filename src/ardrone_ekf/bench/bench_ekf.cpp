// Benchmark of the EKF core: microseconds per prediction and per update of each input, per late fix
// with the replay of 150 ms of 200 Hz history, and the CPU share of the node's two estimators (map and
// odom) on the AR.Drone's stream: 200 Hz imu (attitude + accelerometer) and velocity, 25 Hz sonar, 1 Hz
// fixes 150 ms late. ROS message handling is not included. Prints a table and writes DIR/ekf.json.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "../test/common/synthetic.h"
#include "ardrone_ekf/estimator.h"

namespace
{
using ardrone_ekf::Estimator;
using ardrone_ekf::FilterState;
using ardrone_ekf::Measurement;
using ardrone_ekf::PoseMeasurement;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double cpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

ardrone_ekf::EkfParams benchParams(const ardrone_ekf::synthetic::Trajectory& traj,
                                   const ardrone_ekf::synthetic::Noise& noise)
{
  ardrone_ekf::EkfParams p = ardrone_ekf::synthetic::paramsFor(noise);
  const auto start = traj(1.0);
  p.initial_pose = {{start.p.x(), start.p.y(), start.p.z(), start.rpy(2)}};
  p.initial_sigma_velocity_mps = 1.0;
  p.initial_sigma_accel_mps2 = 1.0;
  return p;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string out_dir = ".";
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc)
    {
      out_dir = argv[++i];
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--out DIR]\n", argv[0]);
      return 2;
    }
  }

  namespace syn = ardrone_ekf::synthetic;
  const auto traj = syn::figureEight();
  syn::Noise noise;
  noise.enabled = true;
  const ardrone_ekf::EkfParams params = benchParams(traj, noise);
  std::vector<syn::Truth> truth;
  const std::vector<Measurement> stream = syn::simulate(traj, 1.0, 61.0, noise, params, {}, {}, &truth);
  std::vector<std::pair<std::string, double>> figures;
  double checksum = 0.0;

  // Prediction and single updates on a converged state.
  Estimator warm(params);
  for (size_t i = 0; i < 4000; ++i)
  {
    warm.process(stream[i]);
  }
  const ardrone_ekf::Ekf& ekf = warm.ekf();
  {
    const int n = 200000;
    FilterState s = warm.latest();
    const double t0s = s.stamp_s;
    auto t0 = Clock::now();
    for (int i = 0; i < n; ++i)
    {
      ekf.predict(s, t0s + 0.005 * (i + 1));
    }
    figures.emplace_back("predict_us", 1e6 * secondsSince(t0) / n);
    checksum += s.x(0);
  }
  const char* names[] = {"update_imu_us", "update_accel_us", "update_velocity_us", "update_sonar_us", "update_pose_us"};
  for (int input = 0; input < static_cast<int>(ardrone_ekf::Input::kCount); ++input)
  {
    Measurement m;
    if (input == static_cast<int>(ardrone_ekf::Input::kPose))
    {
      PoseMeasurement fix = syn::makeFix(traj(warm.latest().stamp_s), 0.03, 0.02, nullptr);
      m = fix;
    }
    else
    {
      for (size_t i = 4000; i > 0; --i)
      {
        if (static_cast<int>(ardrone_ekf::inputOf(stream[i - 1])) == input)
        {
          m = stream[i - 1];
          break;
        }
      }
    }
    const int n = 100000;
    FilterState s = warm.latest();
    auto t0 = Clock::now();
    for (int i = 0; i < n; ++i)
    {
      ekf.update(s, m);
    }
    figures.emplace_back(names[input], 1e6 * secondsSince(t0) / n);
    checksum += s.x(0);
  }

  // In-order processing through the history (predict + update + history bookkeeping).
  {
    Estimator est(params);
    auto t0 = Clock::now();
    for (const Measurement& m : stream)
    {
      est.process(m);
    }
    figures.emplace_back("process_in_order_us", 1e6 * secondsSince(t0) / stream.size());
    checksum += est.latest().x(0);
  }

  // A fix 150 ms late: inserted in the history, the 150 ms after it replayed.
  {
    Estimator est(params);
    double late_s = 0.0;
    int fixes = 0;
    size_t k = 0;
    const uint64_t replayed0 = est.replayedMeasurements();
    for (const Measurement& m : stream)
    {
      est.process(m);
      if (std::holds_alternative<ardrone_ekf::VelocityMeasurement>(m))
      {
        const syn::Truth& tr = truth[k++];
        // Every 0.5 s, once 2 s of history exist: a fix of the drone 150 ms ago.
        if (tr.t > 3.0 && k % 100 == 0)
        {
          const PoseMeasurement fix = syn::makeFix(traj(tr.t - 0.150), 0.03, 0.02, nullptr);
          auto t0 = Clock::now();
          est.process(fix);
          late_s += secondsSince(t0);
          ++fixes;
        }
      }
    }
    figures.emplace_back("late_fix_150ms_replay_us", 1e6 * late_s / fixes);
    figures.emplace_back("late_fix_replayed_measurements",
                         static_cast<double>(est.replayedMeasurements() - replayed0) / fixes);
    figures.emplace_back("history_entries", static_cast<double>(est.historySize()));
    checksum += est.latest().x(0);
  }

  // The node's load: map and odom estimators on 60 s of the stream, 1 Hz fixes 150 ms late.
  {
    std::vector<PoseMeasurement> fixes;
    for (int t = 2; t < 61; ++t)
    {
      fixes.push_back(syn::makeFix(traj(t), 0.03, 0.02, nullptr));
    }
    ardrone_ekf::EkfParams odom_params = params;
    odom_params.fuse_pose = false;
    Estimator map_filter(params), odom_filter(odom_params);
    size_t next_fix = 0;
    const double c0 = cpuSeconds();
    for (const Measurement& m : stream)
    {
      const double t = ardrone_ekf::stampOf(m);
      while (next_fix < fixes.size() && fixes[next_fix].stamp_s + 0.150 <= t)
      {
        map_filter.process(fixes[next_fix++]);
      }
      map_filter.process(m);
      odom_filter.process(m);
      if (std::holds_alternative<ardrone_ekf::VelocityMeasurement>(m))
      {
        checksum += map_filter.stateAt(t).x(0) + odom_filter.stateAt(t).x(0);
      }
    }
    const double cpu = cpuSeconds() - c0;
    const double simulated = 60.0;
    figures.emplace_back("core_ms_per_simulated_s", 1e3 * cpu / simulated);
    figures.emplace_back("cpu_share_percent_of_one_core", 100.0 * cpu / simulated);
  }

  std::printf("%-34s %12s\n", "ardrone_ekf", "value");
  for (const auto& f : figures)
  {
    std::printf("%-34s %12.3f\n", f.first.c_str(), f.second);
  }
  std::printf("(checksum %.3f)\n", checksum);

  const std::string path = out_dir + "/ekf.json";
  std::ofstream json(path);
  if (!json)
  {
    std::fprintf(stderr, "bench_ekf: cannot write %s\n", path.c_str());
    return 1;
  }
  json << "{\n  \"description\": \"ardrone_ekf core (15-state EKF, Release): time per prediction and per update "
          "of each input, per 150 ms late fix (history insertion + replay of 200 Hz imu/accel/velocity and 25 Hz "
          "sonar), and the node's two estimators (map + odom) on 60 s of 200 Hz imu + velocity, 25 Hz sonar and "
          "1 Hz fixes; ROS message handling excluded\",\n";
  json << "  \"units\": \"*_us microseconds per call, late_fix_replayed_measurements and history_entries counts, "
          "core_ms_per_simulated_s ms of process CPU per simulated second, cpu_share_percent_of_one_core percent\"";
  for (const auto& f : figures)
  {
    json << ",\n  \"" << f.first << "\": " << f.second;
  }
  json << "\n}\n";
  std::printf("wrote %s\n", path.c_str());
  return 0;
}
