#ifndef ARDRONE_TOOLS_OFFLINE_PROCESSOR_H
#define ARDRONE_TOOLS_OFFLINE_PROCESSOR_H

#include <array>
#include <cstdint>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>

namespace ardrone_tools
{
// What offline_process does with a bag (cartographer's offline node is the model): the EKF core, the
// feature extractor, the texture / feature / elevation maps and the localizer core, run on the bag's
// messages in stamp order without a ROS master. Extraction of the upcoming frames runs in a pool of
// worker threads ahead of the sequential estimator; its results are consumed strictly in frame order, so
// the outputs do not depend on thread timing.
struct OfflineOptions
{
  std::string bag;                // input bag
  std::string out_dir;            // OUT/map/, OUT/metrics.json, OUT/offline_summary.json
  std::string config_dir;         // ekf.yaml, visual_map.yaml, localizer.yaml, frames.yaml
  std::string map_dir;            // map directory loaded at start ("" = start empty)
  bool mapping = true;            // update the maps (from the start)
  bool localization = true;       // the localizer runs and the EKF fuses its fixes (off: no localizer at all)
  std::string output_bag;         // estimates for rviz ("" = none written; the metrics do not need it)
  int rounds = 1;                 // rounds of the flight (metrics per round; mapping switch)
  int mapping_rounds = 1;         // mapping off once this many rounds are flown (0 = never), as sim.launch
  int threads = 0;                // extraction workers (0 = the machine's cores)
  double reorder_window_s = 5.0;  // bag time a message is held to be put in stamp order across topics
  bool extract_only = false;      // only the extraction of every frame (the benchmark's reference)
  bool has_initial_pose = false;
  std::array<double, 4> initial_pose{{0.0, 0.0, 0.0, 0.0}};  // x, y, z (m), yaw (rad); else truth or ekf.yaml
  bool progress = true;                                      // a progress line on stderr when it is a terminal
  std::string localizer_mode;  // paper or refined ("" = localizer.yaml's mode), as sim.launch localizer_mode:=
  // When set: DIR/frames.csv (per localizer frame: the estimate, the outcome, the fix), DIR/truth.csv (the
  // ground truth's pose) and DIR/cells.csv (the localizer's map at the end: each cell's stamp, position and
  // position as mapped), for measuring the map's and the fixes' errors against the truth.
  std::string diagnostics_dir;
  // Stop reading the bag once this many of the `rounds` rounds are flown (0 = read it all): a shorter run
  // whose mapping round is the same as the whole run's.
  int stop_after_rounds = 0;
};

// A run that cannot produce an output: what() is the message, code() the process exit code.
class OfflineError : public std::runtime_error
{
public:
  OfflineError(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
  int code() const
  {
    return code_;
  }

private:
  int code_;
};

// Exit codes of offline_process.
constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;       // bad option or configuration
constexpr int kExitNoBag = 2;       // bag missing or unreadable
constexpr int kExitCorruptBag = 3;  // truncated, unindexed or corrupt bag
constexpr int kExitNoImages = 4;    // no usable camera images: nothing to map or localize
constexpr int kExitOutput = 5;      // the outputs could not be written
constexpr int kExitMetrics = 6;     // maps written, metrics failed

struct OfflineSummary
{
  bool localization = true;  // the localizer ran and its fixes were fused (off: not run at all)
  bool mapping = true;       // the maps were updated from the start
  std::uint64_t messages = 0;
  std::map<std::string, std::uint64_t> out_of_order;  // per topic: header stamp older than the last one processed
  std::uint64_t frames = 0;                           // images processed
  std::uint64_t frames_refused = 0;                   // extraction refused (encoding, size)
  std::uint64_t keypoints = 0;
  std::uint64_t texture_frames = 0;  // inserted into the texture map
  std::uint64_t feature_frames = 0;  // inserted into the feature map
  std::uint64_t sonar_used = 0;
  std::map<std::string, std::uint64_t> skipped;  // mapper skips by reason
  std::uint64_t localizer_frames = 0;
  std::uint64_t fixes = 0;
  std::uint64_t fixes_fused = 0;
  std::uint64_t odometry = 0;
  std::uint64_t cells = 0;
  std::uint64_t tiles = 0;
  double mapping_off_at_s = -1.0;  // stamp at which mapping was switched off (-1 = never)
  double first_stamp_s = 0.0;
  double last_stamp_s = 0.0;
  double wall_s = 0.0;  // not written to the summary file (it would break bit-identity)
  // CPU time (s) per stage, not written either: the estimator thread's "read" (bag reading, decoding),
  // "ekf", "localizer", "feature_map", "post" (handing messages to the sink), the sink thread's "sink"
  // (texture and elevation maps, writing the estimates bag) and the workers' "extraction" (of which
  // "extraction_conversions": the nodes' message conversions and the RGB image, which --extract-only skips).
  std::map<std::string, double> cpu_s;
  bool has_truth = false;
  std::string json() const;  // deterministic: no wall-clock figures
};

// Runs the whole processing; throws OfflineError. Diagnostics go to `log`.
OfflineSummary runOffline(const OfflineOptions& options, std::ostream& log);

}  // namespace ardrone_tools

#endif  // ARDRONE_TOOLS_OFFLINE_PROCESSOR_H
