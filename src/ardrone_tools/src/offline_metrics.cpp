#include "ardrone_tools/ros/offline_metrics.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <ros/time.h>

namespace ardrone_tools
{
namespace
{
double stampOf(const ros::Time& t)
{
  return pythonStampS(t.sec, t.nsec);
}
}  // namespace

void recordTruth(RunSeries* series, const nav_msgs::Odometry& truth)
{
  const auto& p = truth.pose.pose.position;
  series->addTruth(stampOf(truth.header.stamp), p.x, p.y, p.z);
}

void recordEstimate(RunSeries* series, const nav_msgs::Odometry& odometry)
{
  const auto& p = odometry.pose.pose.position;
  series->addEstimate(stampOf(odometry.header.stamp), p.x, p.y, p.z);
}

void recordFix(RunSeries* series, const geometry_msgs::PoseWithCovarianceStamped& pose)
{
  const auto& p = pose.pose.pose.position;
  series->addFix(stampOf(pose.header.stamp), p.x, p.y);
}

void recordResult(RunSeries* series, const ardrone_msgs::LocalizationResult& result)
{
  series->addResult(stampOf(result.header.stamp), result.success);
}

void recordStatus(RunSeries* series, double stamp_s, const std_msgs::String& status)
{
  ros::Time t;
  t.fromSec(std::max(stamp_s, 1e-6));  // the bag time offline_process writes it with
  series->addStatus(stampOf(t), status.data);
}

bool writeMetrics(const RunSeries& series, int rounds, bool localization, const std::string& out_dir, std::ostream& log)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string metrics = out_dir + "/metrics.json";
  fs::remove(metrics, ec);
  {
    std::ofstream summary(out_dir + "/run_summary.json");
    summary << "{\"outcome\": \"offline\", \"localization\": " << (localization ? "true" : "false")
            << ", \"pipeline\": {\"reporting_nodes\": 1, \"clean\": true, "
               "\"frames_dropped\": 0, \"frames_late\": 0, \"nodes\": {\"offline_process\": "
               "{\"frames_dropped\": 0, \"frames_late\": 0}}}}\n";
  }
  if (!series.hasTruth() || !series.hasEstimates())
  {
    log << "offline_process: metrics: no ground truth or no EKF odometry to compare\n";
    return false;
  }
  const std::vector<RoundFigures> figures = series.roundFigures(rounds);
  std::fflush(stdout);
  printRoundTable(stdout, figures);
  std::printf("pipeline: no frame dropped or late (1 nodes reporting)\n");
  const std::string text = offlineMetricsJson("offline", figures);
  const std::string tmp = metrics + ".partial";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f.flush())
    {
      log << "offline_process: cannot write " << tmp << "\n";
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, metrics, ec);
  if (ec)
  {
    log << "offline_process: cannot write " << metrics << ": " << ec.message() << "\n";
    return false;
  }
  std::printf("wrote %s [offline]\n", metrics.c_str());
  std::fflush(stdout);
  return true;
}

}  // namespace ardrone_tools
