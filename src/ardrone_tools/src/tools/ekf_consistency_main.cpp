// ekf_consistency: dead reckoning of a flight on the simulator core with the EKF core in-process
// (no ROS), repeated over seeds; prints the per-round consistency table of the EKF's covariance.
//   ekf_consistency [--config-dir DIR] [--world gym] [--flight eight] [--rounds 10] [--runs 1]
//                   [--seed 1] [--no-yaw-drift] [--no-velocity-noise] [--set EKF_KEY=VALUE ...]
//                   [--sim-set SIM_KEY=VALUE ...] (a dotted config/sim.yaml key, e.g. noise.velocity.correlation_s)
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "ardrone_ekf/config_yaml.h"
#include "ardrone_sim/sim_config.h"
#include "ardrone_tools/dead_reckoning.h"

int main(int argc, char** argv)
{
  std::string config_dir = ARDRONE_TOOLS_CONFIG_DIR;
  std::string world = "gym";
  std::string flight = "eight";
  int rounds = 10;
  int runs = 1;
  int seed = 1;
  bool no_yaw_drift = false;
  bool no_velocity_noise = false;
  std::vector<std::pair<std::string, std::string>> overrides, sim_overrides;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        throw std::invalid_argument(a + " needs a value");
      }
      return argv[++i];
    };
    try
    {
      if (a == "--config-dir")
        config_dir = next();
      else if (a == "--world")
        world = next();
      else if (a == "--flight")
        flight = next();
      else if (a == "--rounds")
        rounds = std::stoi(next());
      else if (a == "--runs")
        runs = std::stoi(next());
      else if (a == "--seed")
        seed = std::stoi(next());
      else if (a == "--no-yaw-drift")
        no_yaw_drift = true;
      else if (a == "--no-velocity-noise")
        no_velocity_noise = true;
      else if (a == "--set" || a == "--sim-set")
      {
        const std::string kv = next();
        const size_t eq = kv.find('=');
        if (eq == std::string::npos)
          throw std::invalid_argument(a + " needs KEY=VALUE");
        (a == "--set" ? overrides : sim_overrides).emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
      }
      else
        throw std::invalid_argument("unknown argument " + a);
    }
    catch (const std::exception& e)
    {
      std::cerr << "ekf_consistency: " << e.what() << "\n";
      return 2;
    }
  }
  try
  {
    ardrone_tools::DeadReckoningSetup setup = ardrone_tools::loadSuiteSetup(config_dir, world, flight, rounds);
    if (!sim_overrides.empty())
    {
      // config/sim.yaml with the overridden (dotted) keys, read again through the simulator's schema.
      YAML::Node node = YAML::LoadFile(config_dir + "/sim.yaml");
      for (const auto& [key, value] : sim_overrides)
      {
        std::vector<YAML::Node> path{node};
        size_t start = 0;
        for (size_t dot = key.find('.'); dot != std::string::npos; start = dot + 1, dot = key.find('.', start))
        {
          path.push_back(path.back()[key.substr(start, dot - start)]);
        }
        path.back()[key.substr(start)] = YAML::Load(value);
      }
      std::vector<std::string> unknown;
      const ardrone_sim::SimParams sp = ardrone_sim::simConfigFromYaml(node, &unknown).sim;
      if (!unknown.empty())
      {
        throw std::invalid_argument("--sim-set: unknown simulator key " + unknown.front());
      }
      setup.sim.noise = sp.noise;
    }
    setup.sim.noise.yaw_drift.enabled = !no_yaw_drift;
    setup.sim.noise.velocity.enabled = !no_velocity_noise;
    if (!overrides.empty())
    {
      // config/ekf.yaml with the overridden keys, read again through the EKF's own schema.
      YAML::Node node = YAML::LoadFile(config_dir + "/ekf.yaml");
      for (const auto& [key, value] : overrides)
      {
        node[key] = YAML::Load(value);
      }
      std::vector<std::string> unknown;
      setup.ekf = ardrone_ekf::parseConfigYaml(YAML::Dump(node), &unknown).ekf;
      setup.ekf.validate();
      if (!unknown.empty())
      {
        throw std::invalid_argument("--set: unknown EKF key " + unknown.front());
      }
    }
    std::vector<std::vector<ardrone_tools::ErrorSample>> all;
    for (int r = 0; r < runs; ++r)
    {
      setup.sim.seed = static_cast<uint64_t>(seed + r);
      const ardrone_tools::FlightResult f = ardrone_tools::flyDeadReckoning(setup);
      if (!f.succeeded)
      {
        std::cerr << "ekf_consistency: seed " << seed + r << ": " << f.failure << "\n";
        return 1;
      }
      all.push_back(f.errors);
    }
    std::cout << world << ", " << flight << ", " << rounds << " round(s), " << runs << " run(s) from seed " << seed
              << "\n"
              << ardrone_tools::formatRoundTable(ardrone_tools::roundStats(all, rounds));
  }
  catch (const std::exception& e)
  {
    std::cerr << "ekf_consistency: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
