// offline_process: a bag through the EKF, the extractor, the maps and the localizer, without a ROS master.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "ardrone_tools/offline_processor.h"

namespace
{
const char kUsage[] =
    "usage: offline_process --bag FILE --out DIR [--config-dir DIR] [--map DIR] [--mapping on|off]\n"
    "                       [--localization on|off] [--output-bag FILE] [--rounds N] [--mapping-rounds N]\n"
    "                       [--initial-pose X,Y,Z,YAW] [--threads N] [--reorder-window S] [--extract-only]\n           "
    "            [--no-progress] [--localizer-mode paper|refined]\n"
    "                       [--diagnostics DIR] [--stop-after-rounds N]\n"
    "Writes DIR/map/ (the live mapper's map directory), DIR/offline_summary.json and, when the bag has\n"
    "/ground_truth/odometry, DIR/metrics.json (round_errors' figures, label 'offline').\n"
    "Exit codes: 0 ok, 1 usage or configuration, 2 no bag, 3 corrupt or truncated bag, 4 no usable\n"
    "camera images, 5 output not written, 6 maps written but the metrics failed.\n";

bool onOff(const std::string& v, bool* out)
{
  if (v == "on" || v == "true" || v == "1")
    *out = true;
  else if (v == "off" || v == "false" || v == "0")
    *out = false;
  else
    return false;
  return true;
}
}  // namespace

int main(int argc, char** argv)
{
  ardrone_tools::OfflineOptions o;
#ifdef ARDRONE_TOOLS_CONFIG_DIR
  o.config_dir = ARDRONE_TOOLS_CONFIG_DIR;
#endif
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << "offline_process: " << a << " needs a value\n" << kUsage;
        std::exit(ardrone_tools::kExitUsage);
      }
      return argv[++i];
    };
    auto number = [&](int* out)
    {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);  // NOLINT(runtime/int)
      if (end == v.c_str() || *end != '\0')
      {
        std::cerr << "offline_process: " << a << " needs a whole number, got '" << v << "'\n";
        std::exit(ardrone_tools::kExitUsage);
      }
      *out = static_cast<int>(n);
    };
    if (a == "--bag")
      o.bag = value();
    else if (a == "--out")
      o.out_dir = value();
    else if (a == "--config-dir")
      o.config_dir = value();
    else if (a == "--map")
      o.map_dir = value();
    else if (a == "--output-bag")
      o.output_bag = value();
    else if (a == "--mapping" || a == "--localization")
    {
      const std::string v = value();
      if (!onOff(v, a == "--mapping" ? &o.mapping : &o.localization))
      {
        std::cerr << "offline_process: " << a << " takes on or off, got '" << v << "'\n";
        return ardrone_tools::kExitUsage;
      }
    }
    else if (a == "--rounds")
      number(&o.rounds);
    else if (a == "--mapping-rounds")
      number(&o.mapping_rounds);
    else if (a == "--threads")
      number(&o.threads);
    else if (a == "--initial-pose")
    {
      const std::string v = value();
      if (std::sscanf(v.c_str(), "%lf,%lf,%lf,%lf", &o.initial_pose[0], &o.initial_pose[1], &o.initial_pose[2],
                      &o.initial_pose[3]) != 4)
      {
        std::cerr << "offline_process: --initial-pose takes X,Y,Z,YAW, got '" << v << "'\n";
        return ardrone_tools::kExitUsage;
      }
      o.has_initial_pose = true;
    }
    else if (a == "--reorder-window")
    {
      const std::string v = value();
      char* end = nullptr;
      o.reorder_window_s = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0')
      {
        std::cerr << "offline_process: --reorder-window needs seconds, got '" << v << "'\n";
        return ardrone_tools::kExitUsage;
      }
    }
    else if (a == "--extract-only")
      o.extract_only = true;
    else if (a == "--no-progress")
      o.progress = false;
    else if (a == "--localizer-mode")
      o.localizer_mode = value();
    else if (a == "--diagnostics")
      o.diagnostics_dir = value();
    else if (a == "--stop-after-rounds")
      number(&o.stop_after_rounds);
    else if (a == "-h" || a == "--help")
    {
      std::cout << kUsage;
      return 0;
    }
    else
    {
      std::cerr << "offline_process: unknown argument '" << a << "'\n" << kUsage;
      return ardrone_tools::kExitUsage;
    }
  }
  try
  {
    const ardrone_tools::OfflineSummary s = ardrone_tools::runOffline(o, std::cerr);
    const double flight = s.last_stamp_s - s.first_stamp_s;
    std::uint64_t late = 0;
    for (const auto& kv : s.out_of_order)
      late += kv.second;
    std::printf("offline_process: %lu frames (%lu refused), %lu keypoints in %.2f s wall",
                (unsigned long)s.frames,                                                 // NOLINT
                (unsigned long)s.frames_refused, (unsigned long)s.keypoints, s.wall_s);  // NOLINT
    if (!o.extract_only)
    {
      std::printf(" for %.1f s of flight (%.1fx real time); ", flight, s.wall_s > 0.0 ? flight / s.wall_s : 0.0);
      if (s.localization)
        std::printf("%lu fixes (%lu fused), ", (unsigned long)s.fixes, (unsigned long)s.fixes_fused);  // NOLINT
      else
        std::printf("localization off (no localizer), ");
      std::printf("%lu cells, %lu tiles%s, %lu out-of-order dropped", (unsigned long)s.cells,       // NOLINT
                  (unsigned long)s.tiles, s.mapping ? "" : " (mapping off)", (unsigned long)late);  // NOLINT
    }
    std::printf("\n");
    std::printf("offline_process: CPU s by stage:");
    for (const auto& kv : s.cpu_s)
      std::printf(" %s %.2f", kv.first.c_str(), kv.second);
    std::printf("\n");
    return 0;
  }
  catch (const ardrone_tools::OfflineError& e)
  {
    std::cerr << "offline_process: " << e.what() << "\n";
    return e.code();
  }
}
