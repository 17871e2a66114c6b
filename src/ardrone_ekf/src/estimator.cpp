#include "ardrone_ekf/estimator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>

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
    s.P.row(idx[i]).setZero();
    s.P.col(idx[i]).setZero();
  }
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      s.P(idx[i], idx[j]) = cov(i, j);
    }
  }
  s.P.row(kYawOffset).setZero();
  s.P.col(kYawOffset).setZero();
  s.P(kYawOffset, kYawOffset) = 1.0;
  s.yaw_offset_initialized = false;
  base_ = current_ = s;
  history_.clear();
  started_ = true;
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
  const bool gap = ekf_.predictTo(s, m);
  const UpdateResult r = ekf_.update(s, m);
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
  it = history_.insert(it, Entry{m, s});
  if (late)
  {
    FilterState cur = s;
    for (auto e = std::next(it); e != history_.end(); ++e)
    {
      ekf_.predictTo(cur, e->measurement);
      ekf_.update(cur, e->measurement);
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
  }
  return "unknown";
}

}  // namespace ardrone_ekf
