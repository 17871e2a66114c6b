#include "ardrone_sim/command.h"

#include <algorithm>
#include <cmath>

#include "ardrone_protocol/at_commands.h"

namespace ardrone_sim
{
namespace
{
double clampFraction(double value, bool* clamped)
{
  if (value > 1.0 || value < -1.0)
  {
    *clamped = true;
    return std::clamp(value, -1.0, 1.0);
  }
  return value;
}
}  // namespace

TwistConversion commandFromTwist(double linear_x, double linear_y, double linear_z, double angular_x, double angular_y,
                                 double angular_z)
{
  TwistConversion out;
  for (double v : {linear_x, linear_y, linear_z, angular_x, angular_y, angular_z})
  {
    if (!std::isfinite(v))
    {
      out.non_finite = true;
      return out;
    }
  }
  ardrone_protocol::VelocityCommand twist;
  twist.linear_x = linear_x;
  twist.linear_y = linear_y;
  twist.linear_z = linear_z;
  twist.angular_x = angular_x;
  twist.angular_y = angular_y;
  twist.angular_z = angular_z;
  if (ardrone_protocol::isHoverCommand(twist))
  {
    return out;
  }
  out.command.hover = false;
  out.command.forward = clampFraction(linear_x, &out.clamped);
  out.command.left = clampFraction(linear_y, &out.clamped);
  out.command.up = clampFraction(linear_z, &out.clamped);
  out.command.yaw_left = clampFraction(angular_z, &out.clamped);
  return out;
}

TwistConversion sanitizeCommand(const PilotCommand& command)
{
  TwistConversion out;
  const PilotCommand& c = command;
  if (!std::isfinite(c.forward) || !std::isfinite(c.left) || !std::isfinite(c.up) || !std::isfinite(c.yaw_left))
  {
    out.non_finite = true;
    return out;
  }
  if (c.hover)
  {
    return out;
  }
  out.command.hover = false;
  out.command.forward = clampFraction(c.forward, &out.clamped);
  out.command.left = clampFraction(c.left, &out.clamped);
  out.command.up = clampFraction(c.up, &out.clamped);
  out.command.yaw_left = clampFraction(c.yaw_left, &out.clamped);
  return out;
}

}  // namespace ardrone_sim
