#ifndef ARDRONE_SIM_COMMAND_H
#define ARDRONE_SIM_COMMAND_H

namespace ardrone_sim
{
// One progressive command as the AR.Drone firmware receives it (AT*PCMD), expressed in REP-103:
// `hover` is the auto-hover flag (PCMD flag bit 0 clear: hold position, ignore the rest).
// forward / left are tilt set-points as fractions of euler_angle_max (forward = -PCMD pitch =
// cmd_vel linear.x, left = -PCMD roll = linear.y), up a fraction of control_vz_max (PCMD gaz =
// linear.z), yaw_left a fraction of control_yaw, counter-clockwise positive (-PCMD yaw =
// angular.z). Each fraction lies in [-1, 1].
struct PilotCommand
{
  bool hover = true;
  double forward = 0.0;
  double left = 0.0;
  double up = 0.0;
  double yaw_left = 0.0;
};

// The result of turning a cmd_vel Twist into a PilotCommand, with what had to be fixed.
struct TwistConversion
{
  PilotCommand command;
  bool non_finite = false;  // a NaN or infinite component: the whole command became hover
  bool clamped = false;     // a component outside [-1, 1] was clamped
};

// ardrone_autonomy's cmd_vel semantics (docs/PROTOCOL.md §7.3): each
// component clamped to [-1, 1]; auto-hover under the driver's own rule,
// ardrone_protocol::isHoverCommand (|linear x/y/z|, |angular z| < 1e-6 and angular x and y exactly
// zero). A non-finite component is refused and the command becomes hover.
TwistConversion commandFromTwist(double linear_x, double linear_y, double linear_z, double angular_x, double angular_y,
                                 double angular_z);

// The same rules for a PilotCommand that did not come from a Twist (e.g. a PCMD from the
// emulator): non-finite -> hover, fractions clamped to [-1, 1].
TwistConversion sanitizeCommand(const PilotCommand& command);

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_COMMAND_H
