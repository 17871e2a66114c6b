#include "ardrone_autopilot/command.h"

#include <algorithm>
#include <cmath>

namespace ardrone_autopilot
{
namespace
{
double clampUnit(double v)
{
  if (!std::isfinite(v))
  {
    return 0.0;
  }
  return std::max(-1.0, std::min(1.0, v));
}
}  // namespace

DriveCommand DriveCommand::hoverCommand()
{
  return DriveCommand();
}

DriveCommand DriveCommand::fromNative(double roll, double pitch, double gaz, double yaw)
{
  DriveCommand c;
  c.tilt_forward = -pitch;
  c.tilt_left = -roll;
  c.climb = gaz;
  c.turn_left = -yaw;
  c.hover = false;
  return c;
}

DriveCommand DriveCommand::clamped() const
{
  DriveCommand c = *this;
  c.tilt_forward = clampUnit(tilt_forward);
  c.tilt_left = clampUnit(tilt_left);
  c.climb = clampUnit(climb);
  c.turn_left = clampUnit(turn_left);
  return c;
}

const char* toString(DroneAction action)
{
  switch (action)
  {
    case DroneAction::kTakeoff:
      return "takeoff";
    case DroneAction::kLand:
      return "land";
    case DroneAction::kNone:
      break;
  }
  return "none";
}

}  // namespace ardrone_autopilot
