#ifndef ARDRONE_TOOLS_ROUND_METRICS_H
#define ARDRONE_TOOLS_ROUND_METRICS_H

#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace ardrone_tools
{
// The per-round errors of a run against ground truth, as `round_errors` (ardrone_tools.run_analysis) computes
// them from a run.bag, here from the series themselves, so that offline_process writes metrics.json without a
// pass over a bag. Every step is the Python's, in the same order and the same double arithmetic (stamps as
// genpy's to_sec, truth interpolated at each estimate's stamp, sums in sequence, hypot correctly rounded as
// Python's math.hypot), so the figures are the same bit for bit; the gtest and test_run_analysis.py compare
// the two on the same bag.
//
// Rounds: the autopilot's status "... target k/M ...": round r ends when k first passes r * M / rounds. Only
// samples with the true height at or above min_altitude count.

// A ROS stamp in seconds as genpy's to_sec() gives it: secs + nsecs / 1e9 (ros::Time::toSec multiplies by
// 1e-9, which differs in the last bit for some stamps).
double pythonStampS(std::uint32_t sec, std::uint32_t nsec);

// The first "target K/M" in text (as run_analysis' regex), false when there is none.
bool parseTarget(const std::string& text, std::int64_t* k, std::int64_t* m);

// sqrt(x^2 + y^2) correctly rounded (as Python's math.hypot in nearly all cases).
double correctlyRoundedHypot(double x, double y);

// Python's repr() of a float (shortest round-trip digits, its choice of fixed or exponent notation), "NaN",
// "Infinity", "-Infinity" as json.dump writes them.
std::string pythonFloatRepr(double v);

struct RoundFigures
{
  int round = 0;
  std::uint64_t samples = 0;
  double rms_xy_m = 0.0;
  double max_xy_m = 0.0;
  double rms_x_m = 0.0;
  double rms_y_m = 0.0;
  double rms_z_m = 0.0;
  std::uint64_t frames = 0;
  double localized_fraction = 0.0;
  double fix_rms_xy_m = 0.0;
  double fix_median_xy_m = 0.0;
  double fix_mean_x_m = 0.0;
  double fix_mean_y_m = 0.0;
};

// The series of one run in the order a bag would give them (per topic, by time).
class RunSeries
{
public:
  // Ground truth; one not newer than the last one kept is dropped (as run_analysis.read_run).
  void addTruth(double t, double x, double y, double z);
  void addEstimate(double t, double x, double y, double z);  // the EKF's odometry
  void addStatus(double t, const std::string& text);         // the autopilot's status (bag time)
  void addFix(double t, double x, double y);                 // a localizer fix (/localizer/pose)
  void addResult(double t, bool success);                    // a localizer result (/localizer/result)
  bool hasTruth() const
  {
    return !truth_t_.empty();
  }
  bool hasEstimates() const
  {
    return !estimates_.empty();
  }
  // -inf, the end of each round found, +inf.
  std::vector<double> roundBounds(int rounds) const;
  std::vector<RoundFigures> roundFigures(int rounds, double min_altitude = 0.3) const;

private:
  struct Sample
  {
    double t, x, y, z;
  };
  struct Status
  {
    double t;
    std::int64_t k, m;
  };
  // Truth (x, y, z) interpolated at t, false where round_errors has none (before the first sample, after the
  // last, or across a gap over 0.1 s).
  bool truthAt(double t, double out[3]) const;
  std::vector<double> truth_t_;
  std::vector<Sample> truth_;
  std::vector<Sample> estimates_;
  std::vector<Status> status_;
  std::vector<Sample> fixes_;  // z unused
  std::vector<std::pair<double, bool>> results_;
};

// metrics.json as round_errors --out FILE --label LABEL writes it into a file that did not exist, for a run
// whose pipeline kept up (offline, every frame is processed): json.dump(indent=2) byte for byte.
std::string offlineMetricsJson(const std::string& label, const std::vector<RoundFigures>& figures);

// The table round_errors prints.
void printRoundTable(std::FILE* out, const std::vector<RoundFigures>& figures);

}  // namespace ardrone_tools

#endif  // ARDRONE_TOOLS_ROUND_METRICS_H
