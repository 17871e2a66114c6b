#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "ardrone_sim/sim_config.h"
#include "ardrone_tools/motion_validation.h"

namespace
{
void usage()
{
  std::cerr << "usage: motion_validation --out DIR [--sim-config FILE] [--hover-runs N] [--seed N] [--quiet]\n"
               "Runs the paper's section 4.1 validation (Table 1, Figure 9, hover statistics) on the\n"
               "simulator's motion and sensor model as configured in FILE (default: the suite's\n"
               "config/sim.yaml; 'defaults' = the model's built-in values); writes\n"
               "DIR/motion_validation.json and DIR/fig9_velocity.csv and prints the paper's figures\n"
               "beside the simulator's.\n";
}

bool writeFile(const std::filesystem::path& path, const std::string& text)
{
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out)
    {
      std::cerr << "motion_validation: cannot write " << tmp << ": " << std::strerror(errno) << "\n";
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec)
  {
    std::cerr << "motion_validation: cannot rename " << tmp << " to " << path << ": " << ec.message() << "\n";
    return false;
  }
  return true;
}

bool parseInt(const char* text, int64_t min, int64_t* out)
{
  char* end = nullptr;
  const int64_t v = std::strtoll(text, &end, 10);
  if (end == text || *end != '\0' || v < min)
  {
    return false;
  }
  *out = v;
  return true;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string out_dir;
  std::string sim_config = ARDRONE_TOOLS_SIM_CONFIG;
  ardrone_tools::MotionValidationParams params;
  bool quiet = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    int64_t value = 0;
    if (arg == "--out" && i + 1 < argc)
    {
      out_dir = argv[++i];
    }
    else if (arg == "--sim-config" && i + 1 < argc)
    {
      sim_config = argv[++i];
    }
    else if (arg == "--hover-runs" && i + 1 < argc && parseInt(argv[i + 1], 1, &value))
    {
      params.hover_runs = static_cast<int>(value);
      ++i;
    }
    else if (arg == "--seed" && i + 1 < argc && parseInt(argv[i + 1], 0, &value))
    {
      params.seed = static_cast<uint64_t>(value);
      ++i;
    }
    else if (arg == "--quiet")
    {
      quiet = true;
    }
    else
    {
      std::cerr << "motion_validation: bad argument '" << arg << "'\n";
      usage();
      return 2;
    }
  }
  if (out_dir.empty())
  {
    usage();
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec)
  {
    std::cerr << "motion_validation: cannot create " << out_dir << ": " << ec.message() << "\n";
    return 1;
  }
  try
  {
    ardrone_sim::SimParams sim;
    if (sim_config != "defaults")
    {
      std::vector<std::string> unknown;
      YAML::Node root;
      try
      {
        root = YAML::LoadFile(sim_config);
      }
      catch (const YAML::Exception& e)
      {
        std::cerr << "motion_validation: cannot read " << sim_config << ": " << e.what() << "\n";
        return 1;
      }
      sim = ardrone_sim::simConfigFromYaml(root, &unknown).sim;
      for (const std::string& key : unknown)
      {
        std::cerr << "motion_validation: " << sim_config << ": unknown key '" << key << "' ignored\n";
      }
    }
    const ardrone_tools::MotionValidationResult result = ardrone_tools::runMotionValidation(sim, params);
    if (!quiet)
    {
      std::cout << "simulator model: " << (sim_config == "defaults" ? "built-in defaults" : sim_config) << "\n\n";
    }
    if (!quiet)
    {
      std::cout << ardrone_tools::summaryTable(result);
    }
    const std::filesystem::path dir(out_dir);
    if (!writeFile(dir / "motion_validation.json", ardrone_tools::toJson(result)) ||
        !writeFile(dir / "fig9_velocity.csv", ardrone_tools::fig9Csv(result)))
    {
      return 1;
    }
    if (!quiet)
    {
      std::cout << "\nwrote " << (dir / "motion_validation.json").string() << " and "
                << (dir / "fig9_velocity.csv").string() << "\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "motion_validation: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
