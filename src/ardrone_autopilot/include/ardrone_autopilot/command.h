#ifndef ARDRONE_AUTOPILOT_COMMAND_H
#define ARDRONE_AUTOPILOT_COMMAND_H

#include <string>

namespace ardrone_autopilot
{
// One control command in cmd_vel semantics (ardrone_autonomy, REP-103 signs; docs/PROTOCOL.md
// §7.3). Each field is a fraction in [-1, 1]: tilt_forward and tilt_left of the drone's
// euler_angle_max (tilt_forward > 0 = nose down = accelerate forward), climb of control_vz_max
// (> 0 = up), turn_left of control_yaw (> 0 = counter-clockwise seen from above).
// hover = true asks for the drone's own position hold: the fields are ignored and an all-zero
// cmd_vel is sent. hover = false never produces an all-zero cmd_vel (see ros/conversions.h).
struct DriveCommand
{
  double tilt_forward = 0.0;
  double tilt_left = 0.0;
  double climb = 0.0;
  double turn_left = 0.0;
  bool hover = true;

  static DriveCommand hoverCommand();
  // From the AR.Drone's native PCMD signals (roll < 0 = bank left, pitch < 0 = nose down = fly
  // forward, gaz > 0 = climb, yaw < 0 = turn left): tilt_forward = -pitch, tilt_left = -roll,
  // climb = gaz, turn_left = -yaw. Not a hover command, even when all four are zero.
  static DriveCommand fromNative(double roll, double pitch, double gaz, double yaw);

  // Every field clamped to [-1, 1]; NaN becomes 0.
  DriveCommand clamped() const;
};

// One-shot actions sent besides the continuous cmd_vel stream.
enum class DroneAction
{
  kNone,
  kTakeoff,
  kLand,
};

const char* toString(DroneAction action);

}  // namespace ardrone_autopilot

#endif  // ARDRONE_AUTOPILOT_COMMAND_H
