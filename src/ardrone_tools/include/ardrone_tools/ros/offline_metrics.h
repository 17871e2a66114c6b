#ifndef ARDRONE_TOOLS_ROS_OFFLINE_METRICS_H
#define ARDRONE_TOOLS_ROS_OFFLINE_METRICS_H

#include <ostream>
#include <string>

#include <ardrone_msgs/LocalizationResult.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <std_msgs/String.h>

#include "ardrone_tools/round_metrics.h"

namespace ardrone_tools
{
// offline_process's metrics: the messages it writes to the estimates bag go into a RunSeries as
// run_analysis.read_run would read them back (header stamps as genpy's to_sec, the status at its bag time).
void recordTruth(RunSeries* series, const nav_msgs::Odometry& truth);
void recordEstimate(RunSeries* series, const nav_msgs::Odometry& odometry);
void recordFix(RunSeries* series, const geometry_msgs::PoseWithCovarianceStamped& pose);
void recordResult(RunSeries* series, const ardrone_msgs::LocalizationResult& result);
// stamp_s: the time the status is written to the bag with (as offline_process writes it).
void recordStatus(RunSeries* series, double stamp_s, const std_msgs::String& status);

// Writes out_dir/run_summary.json (`localization` as run; the pipeline section round_errors checks: offline, every
// frame is processed) and out_dir/metrics.json (label "offline", what round_errors --out writes), prints round_errors'
// table on stdout; false (with the reason on log) when the series hold no truth or no estimate, or a file
// cannot be written.
bool writeMetrics(const RunSeries& series, int rounds, bool localization, const std::string& out_dir,
                  std::ostream& log);

}  // namespace ardrone_tools

#endif  // ARDRONE_TOOLS_ROS_OFFLINE_METRICS_H
