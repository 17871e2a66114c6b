#ifndef ARDRONE_AUTOPILOT_FLIGHT_PLAN_H
#define ARDRONE_AUTOPILOT_FLIGHT_PLAN_H

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace YAML
{
class Node;
}

namespace ardrone_autopilot
{
// A flight file (config/flights/*.yaml) that cannot be flown. The message names the file, the
// waypoint or maneuver step (index and name) and the key at fault.
class FlightPlanError : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

// One waypoint in map (m, rad; yaw counter-clockwise from map x, REP-103). speed_mps is the
// cruise speed on the leg that ends here; hold_s the time to hold position once reached.
struct Waypoint
{
  std::string name;
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double yaw_rad = 0.0;
  double speed_mps = 0.0;
  double hold_s = 0.0;
};

enum class ManeuverAction
{
  kTakeoff,
  kLand,
  kHover,
  kMove,
};

const char* toString(ManeuverAction action);

// One time point of a maneuver script (paper 4.1): from t_ms (ms since the script started) on,
// the command is `action`; for kMove the AR.Drone's native signals roll, pitch, gaz, yaw in
// [-1, 1] (pitch < 0 = nose down = forward, roll < 0 = left, gaz > 0 = up, yaw < 0 = turn left).
struct ManeuverStep
{
  int64_t t_ms = 0;
  ManeuverAction action = ManeuverAction::kHover;
  double roll = 0.0;
  double pitch = 0.0;
  double gaz = 0.0;
  double yaw = 0.0;
};

// A parsed flight file: either waypoints (flown by WaypointFollower) or a maneuver script
// (played by ManeuverPlayer), never both. closed = true: one round returns to the first waypoint.
struct FlightPlan
{
  std::string name;
  std::string description;
  bool closed = false;
  std::vector<Waypoint> waypoints;
  std::vector<ManeuverStep> maneuver;

  bool isManeuver() const
  {
    return !maneuver.empty();
  }
  // The waypoints of `rounds` rounds back to back; a closed plan ends at its first waypoint.
  std::vector<Waypoint> expandRounds(int rounds) const;
  // Horizontal length of one round (m), including the closing leg of a closed plan.
  double roundLength2dM() const;
};

// Where the autopilot may fly: a box in map (geofence) plus altitude, speed and hold limits.
struct FlightLimits
{
  double x_min_m = -10.0;
  double x_max_m = 10.0;
  double y_min_m = -5.0;
  double y_max_m = 5.0;
  double z_min_m = 0.3;
  double z_max_m = 3.0;
  double max_speed_mps = 2.0;
  double max_hold_s = 600.0;
  // A maneuver script may last at most this long (its last time point), ms.
  int64_t max_maneuver_ms = 3600000;

  void validate() const;
};

// Parses a flight YAML (format in config/flights/eight.yaml). Throws FlightPlanError for unknown
// keys, missing or mistyped values, NaN, and steps out of order. `source` names the file in messages.
FlightPlan parseFlightPlan(const YAML::Node& root, const std::string& source);
// Reads and parses a flight file; a missing or unreadable file throws FlightPlanError.
FlightPlan loadFlightPlan(const std::string& path);
// Refuses a plan that leaves the limits: waypoints outside the geofence or altitude band, speeds
// <= 0 or above max_speed_mps, negative holds, scripts without take-off and landing.
void checkFlightPlan(const FlightPlan& plan, const FlightLimits& limits);

}  // namespace ardrone_autopilot

#endif  // ARDRONE_AUTOPILOT_FLIGHT_PLAN_H
