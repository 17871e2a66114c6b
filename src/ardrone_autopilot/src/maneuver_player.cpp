#include "ardrone_autopilot/maneuver_player.h"

#include <stdexcept>
#include <utility>

namespace ardrone_autopilot
{
DriveCommand commandForStep(const ManeuverStep& step)
{
  if (step.action == ManeuverAction::kMove)
  {
    return DriveCommand::fromNative(step.roll, step.pitch, step.gaz, step.yaw).clamped();
  }
  return DriveCommand::hoverCommand();
}

ManeuverPlayer::ManeuverPlayer(std::vector<ManeuverStep> steps) : steps_(std::move(steps))
{
  if (steps_.empty())
  {
    throw std::invalid_argument("maneuver player: the script has no steps");
  }
  for (size_t i = 1; i < steps_.size(); ++i)
  {
    if (steps_[i].t_ms <= steps_[i - 1].t_ms)
    {
      throw std::invalid_argument("maneuver player: step " + std::to_string(i) + " is not after step " +
                                  std::to_string(i - 1));
    }
  }
}

void ManeuverPlayer::start(double now_s)
{
  started_ = true;
  start_s_ = now_s;
  current_ = -1;
}

bool ManeuverPlayer::finished() const
{
  return started_ && current_ == static_cast<int>(steps_.size()) - 1;
}

double ManeuverPlayer::durationS() const
{
  return static_cast<double>(steps_.back().t_ms) / 1000.0;
}

PlayerOutput ManeuverPlayer::update(double now_s)
{
  PlayerOutput out;
  out.started = started_;
  if (!started_)
  {
    return out;
  }
  // Compare in integer ms of script time so that a step at t_ms fires exactly at start + t_ms.
  const double elapsed_ms = (now_s - start_s_) * 1000.0;
  while (current_ + 1 < static_cast<int>(steps_.size()) &&
         static_cast<double>(steps_[current_ + 1].t_ms) <= elapsed_ms + 1e-6)
  {
    ++current_;
    const ManeuverStep& s = steps_[current_];
    if (s.action == ManeuverAction::kTakeoff)
    {
      out.actions.push_back(DroneAction::kTakeoff);
    }
    else if (s.action == ManeuverAction::kLand)
    {
      out.actions.push_back(DroneAction::kLand);
    }
  }
  out.command = current_ >= 0 ? commandForStep(steps_[current_]) : DriveCommand::hoverCommand();
  out.finished = finished();
  return out;
}

}  // namespace ardrone_autopilot
