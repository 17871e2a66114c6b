#ifndef ARDRONE_EKF_ESTIMATOR_H
#define ARDRONE_EKF_ESTIMATOR_H

#include <array>
#include <cstdint>
#include <deque>
#include <string>

#include "ardrone_ekf/ekf.h"
#include "ardrone_ekf/measurements.h"
#include "ardrone_ekf/params.h"
#include "ardrone_ekf/state.h"

namespace ardrone_ekf
{
// What process() did with a measurement.
enum class Status
{
  kApplied,        // fused at its stamp (replaying later measurements if it was late)
  kRejected,       // outside its Mahalanobis gate
  kSurfaceStep,    // sonar: a change of the surface under the drone
  kSkipped,        // nothing fused (component unused, input switched off)
  kInvalid,        // refused: NaN, bad covariance, out of range
  kTooOld,         // refused: older than the history
  kBeforeStart,    // refused: older than the last start, reset or set_pose
  kResetTimeJump,  // time went backwards: the filter was reset, then the measurement fused
  kReanchored      // a fix after pose_recovery_fixes consistent rejections: the filter re-anchored on it
};

struct ProcessResult
{
  Status status = Status::kSkipped;
  bool late = false;  // applied in the past, later measurements replayed
  std::string message;
};

// Per-input counters (reported on /diagnostics). A late measurement is counted once, when it arrives;
// replays do not count again.
struct InputStats
{
  std::uint64_t received = 0;
  std::uint64_t applied = 0;
  std::uint64_t late = 0;
  std::uint64_t rejected = 0;
  std::uint64_t forced = 0;  // fused without the gate (gate recovery; for fixes: re-anchoring)
  std::uint64_t surface_steps = 0;
  std::uint64_t skipped = 0;
  std::uint64_t invalid = 0;
  std::uint64_t too_old = 0;
  std::string last_problem;
};

// The EKF with a bounded history: every measurement is fused at its own stamp. One older than the
// newest is inserted in the history and the later ones are replayed from the state before it (the
// robot_localization / tum_ardrone way of fusing the localizer's 50-300 ms late fixes).
class Estimator
{
public:
  // Throws std::invalid_argument if the parameters do not validate.
  explicit Estimator(const EkfParams& params);

  ProcessResult process(const Measurement& m);

  // True once a measurement has set the filter's time.
  bool started() const
  {
    return started_;
  }
  // The state after the newest measurement.
  const FilterState& latest() const
  {
    return current_;
  }
  // The newest state predicted to stamp_s (a copy; stamps before the newest return the newest).
  FilterState stateAt(double stamp_s) const;

  // Back to the initial pose at the newest stamp; the history is dropped.
  void reset();
  // Re-initialises at the given pose of base_link in map (x, y, z, yaw with covariance 4x4), at stamp_s
  // or the newest stamp if that is later. Roll, pitch, velocity and acceleration are kept; the yaw
  // offset is re-learnt from the next onboard yaw.
  void setPose(double stamp_s, const Eigen::Vector4d& xyz_yaw, const Eigen::Matrix4d& cov);

  void setSonarMount(const Eigen::Vector3d& xyz_m, const Eigen::Quaterniond& rotation);

  const InputStats& stats(Input input) const
  {
    return stats_[static_cast<int>(input)];
  }
  std::uint64_t timeJumpResets() const
  {
    return time_jump_resets_;
  }
  std::uint64_t gaps() const
  {
    return gaps_;
  }
  std::uint64_t replayedMeasurements() const
  {
    return replayed_;
  }
  // Times the filter was re-anchored on a fix after consistent rejections.
  std::uint64_t reanchors() const
  {
    return reanchors_;
  }
  size_t historySize() const
  {
    return history_.size();
  }
  const Ekf& ekf() const
  {
    return ekf_;
  }

private:
  struct Entry
  {
    Measurement measurement;
    FilterState state;    // after the measurement
    bool anchor = false;  // a fix the filter re-anchored on (replayed as such)
  };
  // A rejected fix against the filter at its stamp: x, y (m), yaw (rad) of each, and which the fix measures.
  struct FixInnovation
  {
    Eigen::Vector3d fix = Eigen::Vector3d::Zero();
    Eigen::Vector3d filter = Eigen::Vector3d::Zero();
    bool xy = false;
    bool yaw = false;
  };
  FixInnovation innovationOf(const FilterState& s, const PoseMeasurement& m) const;
  // True when the rejected fixes so far call for re-anchoring (see EkfParams::pose_recovery_fixes).
  bool recoveryDue() const;
  // Releases the position and yaw the fix measures and fuses it: the filter takes the fix's pose.
  UpdateResult anchor(FilterState& s, const PoseMeasurement& m) const;
  void restart(double stamp_s);
  void prune();
  void count(Input input, const UpdateResult& r, bool late);

  Ekf ekf_;
  bool started_ = false;
  FilterState base_;     // state before the oldest history entry
  FilterState current_;  // state after the newest entry
  std::deque<Entry> history_;
  std::deque<FixInnovation> rejected_fixes_;  // consecutive rejected fixes, newest last
  std::array<InputStats, static_cast<int>(Input::kCount)> stats_;
  std::uint64_t time_jump_resets_ = 0;
  std::uint64_t gaps_ = 0;
  std::uint64_t replayed_ = 0;
  std::uint64_t reanchors_ = 0;
};

const char* statusName(Status status);

}  // namespace ardrone_ekf

#endif  // ARDRONE_EKF_ESTIMATOR_H
