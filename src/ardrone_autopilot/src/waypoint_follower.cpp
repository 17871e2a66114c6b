#include "ardrone_autopilot/waypoint_follower.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "ardrone_common/validation.h"

namespace ardrone_autopilot
{
namespace
{
Eigen::Vector2d capNorm(const Eigen::Vector2d& v, double limit)
{
  const double n = v.norm();
  return n > limit && n > 0.0 ? Eigen::Vector2d(v * (limit / n)) : v;
}

Eigen::Vector2d xy(const Waypoint& w)
{
  return Eigen::Vector2d(w.x_m, w.y_m);
}
}  // namespace

void FollowerParams::validate() const
{
  using ardrone_common::require;
  using ardrone_common::requireNonNegative;
  using ardrone_common::requirePositive;
  try
  {
    requirePositive("acceptance_radius_m", acceptance_radius_m);
    requirePositive("altitude_tolerance_m", altitude_tolerance_m);
    requirePositive("approach_acceleration_mps2", approach_acceleration_mps2);
    requirePositive("takeoff_altitude_m", takeoff_altitude_m);
    requirePositive("takeoff_timeout_s", takeoff_timeout_s);
    requirePositive("pose_timeout_s", pose_timeout_s);
    requirePositive("pose_loss_land_s", pose_loss_land_s);
    requirePositive("landed_altitude_m", landed_altitude_m);
    requirePositive("landing_timeout_s", landing_timeout_s);
    requireNonNegative("final_hold_s", final_hold_s);
    requirePositive("settle_speed_mps", settle_speed_mps);
    requireNonNegative("settle_timeout_s", settle_timeout_s);
    requirePositive("leg_timeout_margin_s", leg_timeout_margin_s);
    require(pose_loss_land_s > pose_timeout_s, "pose_loss_land_s must be greater than pose_timeout_s");
    require(landed_altitude_m < takeoff_altitude_m, "landed_altitude_m must be below takeoff_altitude_m");
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string("follower params: ") + e.what());
  }
}

const char* toString(FollowerState state)
{
  switch (state)
  {
    case FollowerState::kIdle:
      return "idle";
    case FollowerState::kTakingOff:
      return "taking_off";
    case FollowerState::kFlying:
      return "flying";
    case FollowerState::kHolding:
      return "holding";
    case FollowerState::kPoseLost:
      return "pose_lost";
    case FollowerState::kLanding:
      return "landing";
    case FollowerState::kDone:
      return "done";
  }
  return "?";
}

WaypointFollower::WaypointFollower(const FollowerParams& params, const ControllerParams& controller,
                                   std::vector<Waypoint> path)
    : params_(params), controller_(controller), path_(std::move(path))
{
  params_.validate();
  if (path_.empty())
  {
    throw std::invalid_argument("waypoint follower: the path has no waypoints");
  }
  closest_m_.assign(path_.size(), std::numeric_limits<double>::infinity());
}

bool WaypointFollower::addPose(const DroneState& state, double now_s, std::string* why)
{
  if (!state.isFinite())
  {
    if (why)
    {
      *why = "pose has a non-finite position, velocity, yaw or stamp";
    }
    return false;
  }
  if (has_pose_ && state.stamp_s < pose_.stamp_s)
  {
    if (why)
    {
      std::ostringstream s;
      s << std::fixed << std::setprecision(3) << "pose stamped " << state.stamp_s << " s is older than the previous "
        << pose_.stamp_s << " s";
      *why = s.str();
    }
    return false;
  }
  pose_ = state;
  pose_received_s_ = now_s;
  has_pose_ = true;
  if (state_ == FollowerState::kFlying || state_ == FollowerState::kHolding)
  {
    const Eigen::Vector2d p = state.p_map_m.head<2>();
    for (size_t i = 0; i < path_.size(); ++i)
    {
      closest_m_[i] = std::min(closest_m_[i], (xy(path_[i]) - p).norm());
    }
  }
  return true;
}

void WaypointFollower::setReportedState(ReportedFlightState state)
{
  reported_ = state;
}

void WaypointFollower::start(double now_s)
{
  if (state_ != FollowerState::kIdle)
  {
    return;
  }
  target_ = 0;
  controller_.reset();
  enter(FollowerState::kTakingOff, now_s);
}

void WaypointFollower::abort(double now_s, const std::string& reason)
{
  if (state_ == FollowerState::kLanding || state_ == FollowerState::kDone)
  {
    return;
  }
  failure_ = reason;
  enter(state_ == FollowerState::kIdle ? FollowerState::kDone : FollowerState::kLanding, now_s);
}

void WaypointFollower::enter(FollowerState state, double now_s)
{
  state_ = state;
  state_since_s_ = now_s;
  action_sent_ = false;
}

bool WaypointFollower::poseFresh(double now_s) const
{
  return has_pose_ && now_s - pose_received_s_ <= params_.pose_timeout_s;
}

void WaypointFollower::advance(double now_s)
{
  leg_start_ = xy(path_[target_]);
  ++target_;
  startLeg(now_s);
}

void WaypointFollower::startLeg(double now_s)
{
  const Waypoint& w = path_[target_];
  const double from_z = has_pose_ ? pose_.p_map_m.z() : w.z_m;
  const double length = std::hypot((xy(w) - leg_start_).norm(), w.z_m - from_z);
  leg_deadline_s_ = now_s + 2.0 * length / w.speed_mps + params_.leg_timeout_margin_s;
  enter(FollowerState::kFlying, now_s);
}

Eigen::Vector2d WaypointFollower::legVelocity() const
{
  const Waypoint& w = path_[target_];
  const ControllerParams& c = controller_.params();
  const Eigen::Vector2d p = pose_.p_map_m.head<2>();
  const Eigen::Vector2d d = xy(w) - leg_start_;
  const double length = d.norm();
  if (length < 1e-6)
  {
    return capNorm(c.position_kp * (xy(w) - p), w.speed_mps);
  }
  const Eigen::Vector2d u = d / length;
  const Eigen::Vector2d e = p - leg_start_;
  const double along = e.dot(u);
  const double remaining = length - along;
  const Eigen::Vector2d cross = e - along * u;
  // Cruise at the leg's speed, braking so that v <= sqrt(2 a d) towards the waypoint.
  const double v_along = std::copysign(
      std::min(w.speed_mps, std::sqrt(2.0 * params_.approach_acceleration_mps2 * std::abs(remaining))), remaining);
  const Eigen::Vector2d v_cross = capNorm(-c.position_kp * cross, c.max_correction_mps);
  return v_along * u + v_cross;
}

Eigen::Vector2d WaypointFollower::holdVelocity() const
{
  const ControllerParams& c = controller_.params();
  return capNorm(c.position_kp * (xy(path_[target_]) - pose_.p_map_m.head<2>()), c.max_correction_mps);
}

FollowerOutput WaypointFollower::update(double now_s)
{
  const double dt = has_update_ ? now_s - last_update_s_ : 0.0;
  last_update_s_ = now_s;
  has_update_ = true;

  FollowerOutput out;
  if (state_ == FollowerState::kIdle || state_ == FollowerState::kDone)
  {
    return out;
  }
  out.send_command = true;
  out.command = DriveCommand::hoverCommand();

  if (state_ == FollowerState::kTakingOff)
  {
    if (!action_sent_)
    {
      out.action = DroneAction::kTakeoff;
      action_sent_ = true;
    }
    const bool high = poseFresh(now_s) && pose_.p_map_m.z() >= params_.takeoff_altitude_m;
    if (high || reported_ == ReportedFlightState::kFlying)
    {
      leg_start_ = has_pose_ ? Eigen::Vector2d(pose_.p_map_m.head<2>()) : xy(path_.front());
      controller_.reset();
      startLeg(now_s);
    }
    else if (now_s - state_since_s_ > params_.takeoff_timeout_s)
    {
      std::ostringstream s;
      s << "take-off timed out: not above " << params_.takeoff_altitude_m << " m after " << params_.takeoff_timeout_s
        << " s";
      abort(now_s, s.str());
    }
    return out;
  }

  if (state_ == FollowerState::kLanding)
  {
    if (!action_sent_)
    {
      out.action = DroneAction::kLand;
      action_sent_ = true;
    }
    const bool low = poseFresh(now_s) && pose_.p_map_m.z() < params_.landed_altitude_m;
    if (low || reported_ == ReportedFlightState::kLanded || now_s - state_since_s_ > params_.landing_timeout_s)
    {
      enter(FollowerState::kDone, now_s);
      out.send_command = false;
    }
    return out;
  }

  if ((state_ == FollowerState::kFlying || state_ == FollowerState::kHolding) && !poseFresh(now_s))
  {
    resume_state_ = state_;
    enter(FollowerState::kPoseLost, now_s);
  }
  if (state_ == FollowerState::kPoseLost)
  {
    if (poseFresh(now_s))
    {
      controller_.reset();
      state_ = resume_state_;
    }
    else
    {
      if (!has_pose_ || now_s - pose_received_s_ > params_.pose_loss_land_s)
      {
        std::ostringstream s;
        s << "pose source silent for more than " << params_.pose_loss_land_s << " s";
        abort(now_s, s.str());
      }
      return out;
    }
  }

  const Waypoint& w = path_[target_];
  const bool last = target_ + 1 == path_.size();
  if (state_ == FollowerState::kFlying)
  {
    const double distance = (xy(w) - pose_.p_map_m.head<2>()).norm();
    const double dz = std::abs(w.z_m - pose_.p_map_m.z());
    if (now_s > leg_deadline_s_)
    {
      std::ostringstream s;
      s << std::fixed << std::setprecision(2) << "waypoint ";
      describeTarget(s);
      s << " not reached in time: still " << distance << " m away, " << dz
        << " m off in altitude (unreachable? leg_timeout_margin_s = " << params_.leg_timeout_margin_s << " s)";
      abort(now_s, s.str());
      return update(now_s);
    }
    if (distance < params_.acceptance_radius_m && dz < params_.altitude_tolerance_m)
    {
      if (w.hold_s > 0.0 || last)
      {
        enter(FollowerState::kHolding, now_s);
        hold_until_s_ = now_s + std::max(w.hold_s, last ? params_.final_hold_s : 0.0);
      }
      else
      {
        advance(now_s);
      }
    }
  }
  else if (state_ == FollowerState::kHolding && now_s >= hold_until_s_)
  {
    if (last)
    {
      // Land only once settled over the last waypoint: the drone's own hover during the descent
      // brakes slowly, so a drone still moving would drift off the spot.
      const bool settled = pose_.v_map_mps.head<2>().norm() < params_.settle_speed_mps &&
                           (xy(w) - pose_.p_map_m.head<2>()).norm() < params_.acceptance_radius_m;
      if (settled || now_s >= hold_until_s_ + params_.settle_timeout_s)
      {
        enter(FollowerState::kLanding, now_s);
        return update(now_s);
      }
    }
    else
    {
      advance(now_s);
    }
  }

  const Waypoint& target = path_[target_];
  const Eigen::Vector2d v_des = state_ == FollowerState::kHolding ? holdVelocity() : legVelocity();
  out.command = controller_.compute(v_des, target.z_m, target.yaw_rad, pose_, dt);
  return out;
}

void WaypointFollower::describeTarget(std::ostream& s) const
{
  const Waypoint& w = path_[std::min(target_, path_.size() - 1)];
  s << target_ + 1 << "/" << path_.size();
  if (!w.name.empty())
  {
    s << " (" << w.name << ")";
  }
  s << " at (" << w.x_m << ", " << w.y_m << ", " << w.z_m << ")";
}

std::string WaypointFollower::statusText(double now_s) const
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << toString(state_);
  if (state_ != FollowerState::kIdle)
  {
    const Waypoint& w = path_[std::min(target_, path_.size() - 1)];
    s << " target ";
    describeTarget(s);
    if (has_pose_)
    {
      s << " distance " << (xy(w) - pose_.p_map_m.head<2>()).norm() << " m, pose age " << now_s - pose_received_s_
        << " s";
    }
  }
  if (!failure_.empty())
  {
    s << "; failed: " << failure_;
  }
  return s.str();
}

}  // namespace ardrone_autopilot
