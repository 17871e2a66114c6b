#ifndef ARDRONE_AUTOPILOT_MANEUVER_PLAYER_H
#define ARDRONE_AUTOPILOT_MANEUVER_PLAYER_H

#include <cstddef>
#include <vector>

#include "ardrone_autopilot/command.h"
#include "ardrone_autopilot/flight_plan.h"

namespace ardrone_autopilot
{
// What the player wants sent now: the one-shot actions whose time point has passed since the
// previous update (in script order), and the command that holds from the current time point.
struct PlayerOutput
{
  std::vector<DroneAction> actions;
  DriveCommand command;
  bool started = false;
  bool finished = false;
};

// Plays a maneuver script (paper 4.1) against a clock in seconds: step i takes effect at
// start + t_ms / 1000. Steps are never skipped: if an update comes late, every action passed
// since the last update is returned once, and the newest step's command holds.
class ManeuverPlayer
{
public:
  explicit ManeuverPlayer(std::vector<ManeuverStep> steps);

  void start(double now_s);
  PlayerOutput update(double now_s);

  bool started() const
  {
    return started_;
  }
  // True once the last time point has taken effect.
  bool finished() const;
  // Index of the step in effect (-1 before the first one).
  int currentStep() const
  {
    return current_;
  }
  const std::vector<ManeuverStep>& steps() const
  {
    return steps_;
  }
  // Script time (s since start) of the last step.
  double durationS() const;

private:
  std::vector<ManeuverStep> steps_;
  bool started_ = false;
  double start_s_ = 0.0;
  int current_ = -1;
};

// The drive command that a step stands for (hover for take-off, landing and hover steps).
DriveCommand commandForStep(const ManeuverStep& step);

}  // namespace ardrone_autopilot

#endif  // ARDRONE_AUTOPILOT_MANEUVER_PLAYER_H
