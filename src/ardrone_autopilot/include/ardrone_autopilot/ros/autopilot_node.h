#ifndef ARDRONE_AUTOPILOT_ROS_AUTOPILOT_NODE_H
#define ARDRONE_AUTOPILOT_ROS_AUTOPILOT_NODE_H

#include <memory>
#include <string>

#include <ardrone_msgs/Navdata.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>

#include "ardrone_autopilot/autopilot_config.h"
#include "ardrone_autopilot/flight_plan.h"
#include "ardrone_autopilot/maneuver_player.h"
#include "ardrone_autopilot/waypoint_follower.h"

namespace ardrone_autopilot
{
// The autopilot node: loads the flight file, then either plays a maneuver script or flies the
// waypoints with WaypointFollower on the selected pose source. Publishes cmd_vel,
// ardrone/takeoff and ardrone/land; ~status (std_msgs/String), ~done (std_msgs/Bool, latched,
// true = flown as planned), ~path (nav_msgs/Path, latched) and ~target (PointStamped) in map;
// pose-source health on /diagnostics. A flight that fails the checks is refused before
// take-off: ~status says why and ~done is false.
class AutopilotNode
{
public:
  // Throws std::invalid_argument for a bad configuration (not for a bad flight file).
  AutopilotNode(ros::NodeHandle nh, ros::NodeHandle private_nh);

private:
  void onPose(const nav_msgs::Odometry::ConstPtr& msg);
  void onNavdata(const ardrone_msgs::Navdata::ConstPtr& msg);
  void onStart(const std_msgs::Empty::ConstPtr& msg);
  void onTimer(const ros::TimerEvent& event);
  void tickManeuver(double now_s);
  void tickWaypoints(double now_s);
  void sendAction(DroneAction action);
  void publishStatus(const std::string& text, bool force);
  void finish(bool success, const std::string& summary);
  void refuse(const std::string& why);
  void publishPath();
  void diagnosePose(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  AutopilotConfig config_;
  FlightPlan plan_;
  std::unique_ptr<WaypointFollower> follower_;
  std::unique_ptr<ManeuverPlayer> player_;

  ros::Subscriber pose_sub_;
  ros::Subscriber navdata_sub_;
  ros::Subscriber start_sub_;
  ros::Publisher cmd_pub_;
  ros::Publisher takeoff_pub_;
  ros::Publisher land_pub_;
  ros::Publisher status_pub_;
  ros::Publisher done_pub_;
  ros::Publisher path_pub_;
  ros::Publisher target_pub_;
  ros::Timer timer_;
  diagnostic_updater::Updater diagnostics_;

  bool refused_ = false;
  bool finished_ = false;
  bool start_requested_ = false;
  bool started_ = false;
  double first_tick_s_ = -1.0;
  double flight_start_s_ = 0.0;
  double maneuver_land_s_ = -1.0;
  double last_status_s_ = -1.0;
  double last_pose_received_s_ = -1.0;
  DroneState last_pose_;
  bool has_pose_ = false;
  std::string maneuver_failure_;
  FollowerState last_state_ = FollowerState::kIdle;
  ReportedFlightState reported_ = ReportedFlightState::kUnknown;
  bool has_navdata_ = false;
  std::string last_status_;
};

}  // namespace ardrone_autopilot

#endif  // ARDRONE_AUTOPILOT_ROS_AUTOPILOT_NODE_H
