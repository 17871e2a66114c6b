#ifndef ARDRONE_AUTOPILOT_WAYPOINT_FOLLOWER_H
#define ARDRONE_AUTOPILOT_WAYPOINT_FOLLOWER_H

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardrone_autopilot/command.h"
#include "ardrone_autopilot/flight_plan.h"
#include "ardrone_autopilot/velocity_controller.h"

namespace ardrone_autopilot
{
// Timing and tolerances of the waypoint follower (seconds of the clock that drives it, metres).
struct FollowerParams
{
  double acceptance_radius_m = 0.12;         // a waypoint is reached within this horizontal distance
  double altitude_tolerance_m = 0.2;         // ... and this altitude error
  double approach_acceleration_mps2 = 0.35;  // speed into a waypoint: v <= sqrt(2 a d)
  double takeoff_altitude_m = 0.4;           // take-off is over above this altitude
  double takeoff_timeout_s = 15.0;           // abort (land) if the drone is not up by then
  double pose_timeout_s = 0.5;               // hover when the newest pose is older than this
  double pose_loss_land_s = 5.0;             // land when the pose has been missing this long
  double landed_altitude_m = 0.12;           // on the ground below this altitude
  double landing_timeout_s = 15.0;           // done after this long even without a landed signal
  double final_hold_s = 1.0;                 // hold at the last waypoint at least this long
  double settle_speed_mps = 0.05;            // ... and until slower than this (and within the radius)
  double settle_timeout_s = 10.0;            // ... but land at most this long after final_hold_s
  // A leg not flown within twice its length at its speed plus this margin is unreachable (an obstacle,
  // wind, a pose source off): land and fail rather than push on for ever.
  double leg_timeout_margin_s = 20.0;

  void validate() const;
};

// The drone's own view of its flight state (from navdata), when available.
enum class ReportedFlightState
{
  kUnknown,
  kLanded,
  kTakingOff,
  kFlying,
  kLanding,
};

enum class FollowerState
{
  kIdle,       // not started
  kTakingOff,  // take-off sent, waiting to be airborne
  kFlying,     // on a leg towards the target waypoint
  kHolding,    // holding position at the target waypoint
  kPoseLost,   // hovering: the pose source is silent
  kLanding,    // land sent, waiting to be on the ground
  kDone,       // on the ground, finished (see succeeded())
};

const char* toString(FollowerState state);

struct FollowerOutput
{
  DroneAction action = DroneAction::kNone;
  DriveCommand command;
  bool send_command = false;  // false when on the ground
};

// Flies a list of waypoints (already expanded for rounds): take-off, legs between consecutive
// waypoints followed as straight lines in map (along-track speed profile + cross-track
// correction, fed to VelocityController), holds, landing. A silent pose source makes it hover,
// and land after pose_loss_land_s. All times are seconds of one clock (ROS time in the node).
class WaypointFollower
{
public:
  WaypointFollower(const FollowerParams& params, const ControllerParams& controller, std::vector<Waypoint> path);

  // A new pose received at now_s. Refused (returns false, reason in *why) if non-finite or
  // stamped before the previous one.
  bool addPose(const DroneState& state, double now_s, std::string* why = nullptr);
  void setReportedState(ReportedFlightState state);
  // Take off and fly. Ignored unless idle.
  void start(double now_s);
  // Land now (failure); ignored when landing or done.
  void abort(double now_s, const std::string& reason);
  FollowerOutput update(double now_s);

  FollowerState state() const
  {
    return state_;
  }
  bool done() const
  {
    return state_ == FollowerState::kDone;
  }
  bool succeeded() const
  {
    return done() && failure_.empty();
  }
  const std::string& failure() const
  {
    return failure_;
  }
  // Index into path() of the waypoint being flown to or held at.
  size_t targetIndex() const
  {
    return target_;
  }
  const std::vector<Waypoint>& path() const
  {
    return path_;
  }
  // Smallest horizontal distance (m) of any accepted pose to each waypoint so far (inf if none).
  const std::vector<double>& closestApproachM() const
  {
    return closest_m_;
  }
  bool hasPose() const
  {
    return has_pose_;
  }
  const DroneState& lastPose() const
  {
    return pose_;
  }
  // One line for /autopilot/status.
  std::string statusText(double now_s) const;

private:
  void enter(FollowerState state, double now_s);
  void advance(double now_s);
  // Starts the leg from leg_start_ to the target waypoint: the flying state and its deadline.
  void startLeg(double now_s);
  // Writes "k/N (name) at (x, y, z)" of the target waypoint, in the stream's number format.
  void describeTarget(std::ostream& s) const;
  bool poseFresh(double now_s) const;
  Eigen::Vector2d legVelocity() const;
  Eigen::Vector2d holdVelocity() const;

  FollowerParams params_;
  VelocityController controller_;
  std::vector<Waypoint> path_;
  std::vector<double> closest_m_;

  FollowerState state_ = FollowerState::kIdle;
  FollowerState resume_state_ = FollowerState::kFlying;
  ReportedFlightState reported_ = ReportedFlightState::kUnknown;
  double state_since_s_ = 0.0;
  double last_update_s_ = 0.0;
  bool has_update_ = false;
  std::string failure_;

  bool has_pose_ = false;
  DroneState pose_;
  double pose_received_s_ = 0.0;

  size_t target_ = 0;
  Eigen::Vector2d leg_start_ = Eigen::Vector2d::Zero();
  double hold_until_s_ = 0.0;
  double leg_deadline_s_ = 0.0;
  bool action_sent_ = false;  // take-off or land sent for the current state
};

}  // namespace ardrone_autopilot

#endif  // ARDRONE_AUTOPILOT_WAYPOINT_FOLLOWER_H
