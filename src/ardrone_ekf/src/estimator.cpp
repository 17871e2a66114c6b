#include "ardrone_ekf/estimator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace ardrone_ekf
{
Estimator::Estimator(const EkfParams& params) : ekf_(params)
{
  base_ = current_ = ekf_.initialState(0.0);
}

void Estimator::restart(double stamp_s)
{
  base_ = current_ = ekf_.initialState(stamp_s);
  history_.clear();
  rejected_fixes_.clear();
  started_ = true;
}

void Estimator::reset()
{
  restart(current_.stamp_s);
}

void Estimator::setSonarMount(const Eigen::Vector3d& xyz_m, const Eigen::Quaterniond& rotation)
{
  ekf_.setSonarMount(xyz_m, rotation);
}

FilterState Estimator::stateAt(double stamp_s) const
{
  FilterState s = current_;
  ekf_.predict(s, stamp_s);
  return s;
}

void Estimator::setPose(double stamp_s, const Eigen::Vector4d& xyz_yaw, const Eigen::Matrix4d& cov)
{
  if (!xyz_yaw.allFinite() || !cov.allFinite())
  {
    throw std::invalid_argument("set_pose: pose or covariance contains NaN or inf");
  }
  if ((cov - cov.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(cov.cwiseAbs().maxCoeff(), 1e-12) ||
      Eigen::LLT<Eigen::Matrix4d>(cov).info() != Eigen::Success)
  {
    throw std::invalid_argument("set_pose: covariance of x, y, z, yaw is not symmetric positive definite");
  }
  const double t = started_ ? std::max(stamp_s, current_.stamp_s) : stamp_s;
  FilterState s = started_ ? stateAt(t) : ekf_.initialState(t);
  const int idx[4] = {kPx, kPy, kPz, kYaw};
  for (int i = 0; i < 4; ++i)
  {
    s.x(idx[i]) = i == 3 ? wrapAngle(xyz_yaw(i)) : xyz_yaw(i);
    s.release(idx[i], cov(i, i));
  }
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      s.P(idx[i], idx[j]) = cov(i, j);
    }
  }
  s.release(kYawOffset, 1.0);
  s.yaw_offset_initialized = false;
  base_ = current_ = s;
  history_.clear();
  rejected_fixes_.clear();
  started_ = true;
}

Estimator::FixInnovation Estimator::innovationOf(const FilterState& s, const PoseMeasurement& m) const
{
  const double unused = ekf_.params().unused_variance;
  const bool unknown = isUnknownCovariance(m.cov);
  FixInnovation in;
  in.xy = unknown || (m.cov(0, 0) < unused && m.cov(1, 1) < unused);
  in.yaw = unknown || m.cov(5, 5) < unused;
  in.fix = Eigen::Vector3d(m.position_m.x(), m.position_m.y(), rpyFromQuaternion(m.orientation)(2));
  in.filter = Eigen::Vector3d(s.x(kPx), s.x(kPy), s.x(kYaw));
  return in;
}

bool Estimator::recoveryDue() const
{
  // The rejected fixes must be one rigid motion of the filter's own track (the filter shifted and
  // turned, not scattered outliers): equal yaw innovations, and the track between any two fixes,
  // turned by that yaw innovation, matching the fixes' displacement.
  const auto& p = ekf_.params();
  const size_t n = static_cast<size_t>(p.pose_recovery_fixes);
  if (n == 0 || rejected_fixes_.size() < n)
  {
    return false;
  }
  const FixInnovation& last = rejected_fixes_.back();
  const double dyaw = last.yaw ? wrapAngle(last.fix.z() - last.filter.z()) : 0.0;
  const Eigen::Rotation2Dd turn(dyaw);
  for (size_t i = 0; i < rejected_fixes_.size(); ++i)
  {
    const FixInnovation& a = rejected_fixes_[i];
    if (a.xy != last.xy || a.yaw != last.yaw)
    {
      return false;
    }
    if (a.yaw && std::abs(wrapAngle(a.fix.z() - a.filter.z() - dyaw)) > p.pose_recovery_spread_yaw_rad)
    {
      return false;
    }
    for (size_t j = i + 1; a.xy && j < rejected_fixes_.size(); ++j)
    {
      const FixInnovation& b = rejected_fixes_[j];
      const Eigen::Vector2d fixes = b.fix.head<2>() - a.fix.head<2>();
      const Eigen::Vector2d track = turn * Eigen::Vector2d(b.filter.head<2>() - a.filter.head<2>());
      if ((fixes - track).norm() > p.pose_recovery_spread_m)
      {
        return false;
      }
    }
  }
  return true;
}

UpdateResult Estimator::anchor(FilterState& s, const PoseMeasurement& m) const
{
  const FixInnovation f = innovationOf(s, m);
  const Eigen::Vector3d in(f.fix.x() - f.filter.x(), f.fix.y() - f.filter.y(), wrapAngle(f.fix.z() - f.filter.z()));
  // Prior variances well above the innovation: the fix takes over (gain ~1) and passes its gate.
  if (f.xy)
  {
    const double variance = 4.0 * in.head<2>().squaredNorm() + 1.0;
    s.release(kPx, variance);
    s.release(kPy, variance);
  }
  if (f.yaw)
  {
    // The onboard yaw ties yaw and yaw offset: release both, so the next attitude moves the offset.
    const double variance = 4.0 * in.z() * in.z() + 0.1;
    const double offset_variance = variance + s.P(kYawOffset, kYawOffset);
    s.release(kYaw, variance);
    s.release(kYawOffset, offset_variance);
  }
  UpdateResult r = ekf_.update(s, Measurement(m));
  if (r.outcome == Outcome::kApplied)
  {
    r.forced = true;
    std::ostringstream ss;
    ss.setf(std::ios::fixed);
    ss.precision(3);
    ss << "filter re-anchored on the fix after " << rejected_fixes_.size() << " consistent rejected fixes: moved by ("
       << in.x() << ", " << in.y() << ") m, " << in.z() << " rad";
    r.message = ss.str();
  }
  return r;
}

void Estimator::count(Input input, const UpdateResult& r, bool late)
{
  InputStats& st = stats_[static_cast<int>(input)];
  switch (r.outcome)
  {
    case Outcome::kApplied:
      ++st.applied;
      if (late)
      {
        ++st.late;
      }
      if (r.forced)
      {
        ++st.forced;
        st.last_problem = r.message;
      }
      break;
    case Outcome::kRejected:
      ++st.rejected;
      st.last_problem = r.message;
      break;
    case Outcome::kSurfaceStep:
      ++st.surface_steps;
      break;
    case Outcome::kSkipped:
      ++st.skipped;
      break;
    case Outcome::kInvalid:
      ++st.invalid;
      st.last_problem = r.message;
      break;
  }
}

ProcessResult Estimator::process(const Measurement& m)
{
  const Input input = inputOf(m);
  InputStats& st = stats_[static_cast<int>(input)];
  ++st.received;
  ProcessResult out;
  const double t = stampOf(m);
  const double history = ekf_.params().history_length_s;
  std::ostringstream msg;
  if (!std::isfinite(t) || t <= 0.0)
  {
    msg << "stamp " << t << " s is not a valid time";
    out.status = Status::kInvalid;
    out.message = msg.str();
    ++st.invalid;
    st.last_problem = out.message;
    return out;
  }
  if (input == Input::kPose && !ekf_.params().fuse_pose)
  {
    out.status = Status::kSkipped;
    out.message = "fixes are switched off (fuse_pose: false)";
    ++st.skipped;
    return out;
  }
  bool time_jump = false;
  if (!started_)
  {
    restart(t);
  }
  else if (t < current_.stamp_s - history)
  {
    msg.setf(std::ios::fixed);
    msg.precision(3);
    if (input != Input::kPose && ekf_.params().reset_on_time_jump)
    {
      msg << "time went backwards: " << inputName(input) << " stamp " << t << " s is " << current_.stamp_s - t
          << " s before the newest (" << current_.stamp_s << " s), more than history_length_s = " << history
          << " s; filter reset to the initial pose";
      restart(t);
      ++time_jump_resets_;
      time_jump = true;
    }
    else
    {
      msg << inputName(input) << " stamp " << t << " s is " << current_.stamp_s - t
          << " s older than the newest measurement, beyond the history of " << history << " s: refused";
      out.status = Status::kTooOld;
      out.message = msg.str();
      ++st.too_old;
      st.last_problem = out.message;
      return out;
    }
  }
  else if (t < base_.stamp_s)
  {
    msg.setf(std::ios::fixed);
    msg.precision(3);
    msg << inputName(input) << " stamp " << t << " s is before the filter's start, reset or set_pose at "
        << base_.stamp_s << " s: refused";
    out.status = Status::kBeforeStart;
    out.message = msg.str();
    ++st.too_old;
    st.last_problem = out.message;
    return out;
  }

  // Insert after every entry with the same or an earlier stamp.
  auto it = std::upper_bound(history_.begin(), history_.end(), t,
                             [](double stamp, const Entry& e) { return stamp < e.state.stamp_s; });
  const bool late = it != history_.end();
  FilterState s = it == history_.begin() ? base_ : std::prev(it)->state;
  const bool gap = ekf_.predictTo(s, m) == Prediction::kCoasted;
  UpdateResult r = ekf_.update(s, m);
  bool anchored = false;
  if (input == Input::kPose)
  {
    const auto& fix = std::get<PoseMeasurement>(m);
    if (r.outcome == Outcome::kRejected)
    {
      rejected_fixes_.push_back(innovationOf(s, fix));
      while (rejected_fixes_.size() > static_cast<size_t>(ekf_.params().pose_recovery_fixes))
      {
        rejected_fixes_.pop_front();
      }
      if (recoveryDue())
      {
        r = anchor(s, fix);
        anchored = r.outcome == Outcome::kApplied;
        reanchors_ += anchored ? 1 : 0;
        rejected_fixes_.clear();
      }
    }
    else if (r.outcome == Outcome::kApplied)
    {
      rejected_fixes_.clear();
    }
  }
  count(input, r, late);
  if (r.outcome == Outcome::kInvalid)
  {
    out.status = Status::kInvalid;
    out.message = inputName(input) + std::string(" refused: ") + r.message;
    st.last_problem = out.message;
    return out;
  }
  if (gap)
  {
    ++gaps_;
  }
  it = history_.insert(it, Entry{m, s, anchored});
  if (late)
  {
    FilterState cur = s;
    for (auto e = std::next(it); e != history_.end(); ++e)
    {
      ekf_.predictTo(cur, e->measurement);
      if (e->anchor)
      {
        anchor(cur, std::get<PoseMeasurement>(e->measurement));
      }
      else
      {
        ekf_.update(cur, e->measurement);
      }
      e->state = cur;
      ++replayed_;
    }
  }
  current_ = history_.back().state;
  prune();

  out.late = late;
  out.message = r.message;
  switch (r.outcome)
  {
    case Outcome::kApplied:
      out.status = Status::kApplied;
      break;
    case Outcome::kRejected:
      out.status = Status::kRejected;
      out.message = inputName(input) + std::string(" rejected: ") + r.message;
      break;
    case Outcome::kSurfaceStep:
      out.status = Status::kSurfaceStep;
      break;
    default:
      out.status = Status::kSkipped;
      break;
  }
  if (anchored)
  {
    out.status = Status::kReanchored;
  }
  if (time_jump)
  {
    out.status = Status::kResetTimeJump;
    out.message = msg.str();
  }
  return out;
}

void Estimator::prune()
{
  const double oldest = current_.stamp_s - ekf_.params().history_length_s;
  while (!history_.empty() && history_.front().state.stamp_s < oldest)
  {
    base_ = history_.front().state;
    history_.pop_front();
  }
}

const char* statusName(Status status)
{
  switch (status)
  {
    case Status::kApplied:
      return "applied";
    case Status::kRejected:
      return "rejected";
    case Status::kSurfaceStep:
      return "surface step";
    case Status::kSkipped:
      return "skipped";
    case Status::kInvalid:
      return "invalid";
    case Status::kTooOld:
      return "too old";
    case Status::kBeforeStart:
      return "before start";
    case Status::kResetTimeJump:
      return "reset (time jump)";
    case Status::kReanchored:
      return "re-anchored";
  }
  return "unknown";
}

}  // namespace ardrone_ekf
