#ifndef ARDRONE_AUTOPILOT_ROS_CONVERSIONS_H
#define ARDRONE_AUTOPILOT_ROS_CONVERSIONS_H

#include <string>

#include <ardrone_msgs/Navdata.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>

#include "ardrone_autopilot/command.h"
#include "ardrone_autopilot/velocity_controller.h"
#include "ardrone_autopilot/waypoint_follower.h"

namespace ardrone_autopilot
{
// DriveCommand -> cmd_vel (ardrone_autonomy semantics, docs/PROTOCOL.md §7.3): linear.x =
// tilt_forward, linear.y = tilt_left, linear.z = climb, angular.z = turn_left. A hover command is
// the all-zero Twist; any other command carries angular.x = 1, the driver's "no auto-hover" flag
// (the drone ignores its value), so a zero tilt is flown as zero tilt and never as hover.
geometry_msgs::Twist toTwist(const DriveCommand& command);

// nav_msgs/Odometry (pose in map) -> DroneState. The twist is taken in child_frame_id (the
// nav_msgs convention) and rotated into map by the pose's orientation; when child_frame_id is
// empty or equals header.frame_id it is taken as already in map. Returns false with *why set for
// non-finite values or a degenerate quaternion.
bool fromOdometry(const nav_msgs::Odometry& msg, DroneState* state, std::string* why);

// The drone's control state (navdata ctrl_state major) as the follower understands it.
ReportedFlightState fromNavdata(const ardrone_msgs::Navdata& msg);

}  // namespace ardrone_autopilot

#endif  // ARDRONE_AUTOPILOT_ROS_CONVERSIONS_H
