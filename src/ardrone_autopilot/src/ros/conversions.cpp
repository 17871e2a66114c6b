#include "ardrone_autopilot/ros/conversions.h"

#include <cmath>

#include <Eigen/Geometry>

namespace ardrone_autopilot
{
geometry_msgs::Twist toTwist(const DriveCommand& command)
{
  geometry_msgs::Twist t;
  if (command.hover)
  {
    return t;
  }
  const DriveCommand c = command.clamped();
  t.linear.x = c.tilt_forward;
  t.linear.y = c.tilt_left;
  t.linear.z = c.climb;
  t.angular.z = c.turn_left;
  t.angular.x = 1.0;
  return t;
}

bool fromOdometry(const nav_msgs::Odometry& msg, DroneState* state, std::string* why)
{
  const auto& p = msg.pose.pose.position;
  const auto& q = msg.pose.pose.orientation;
  const auto& v = msg.twist.twist.linear;
  const Eigen::Quaterniond quat(q.w, q.x, q.y, q.z);
  const Eigen::Vector3d position(p.x, p.y, p.z);
  const Eigen::Vector3d velocity(v.x, v.y, v.z);
  if (!position.allFinite() || !velocity.allFinite() || !quat.coeffs().allFinite())
  {
    *why = "odometry has a non-finite position, orientation or velocity";
    return false;
  }
  if (std::abs(quat.norm() - 1.0) > 0.1)
  {
    *why = "odometry orientation is not a unit quaternion (norm " + std::to_string(quat.norm()) + ")";
    return false;
  }
  const Eigen::Matrix3d R = quat.normalized().toRotationMatrix();
  const bool twist_in_map = msg.child_frame_id.empty() || msg.child_frame_id == msg.header.frame_id;
  state->stamp_s = msg.header.stamp.toSec();
  state->p_map_m = position;
  state->v_map_mps = twist_in_map ? velocity : Eigen::Vector3d(R * velocity);
  state->yaw_rad = std::atan2(R(1, 0), R(0, 0));
  return true;
}

ReportedFlightState fromNavdata(const ardrone_msgs::Navdata& msg)
{
  switch (msg.ctrl_state_major)
  {
    case ardrone_msgs::Navdata::CTRL_LANDED:
      return ReportedFlightState::kLanded;
    case ardrone_msgs::Navdata::CTRL_TRANS_TAKEOFF:
      return ReportedFlightState::kTakingOff;
    case ardrone_msgs::Navdata::CTRL_FLYING:
    case ardrone_msgs::Navdata::CTRL_HOVERING:
    case ardrone_msgs::Navdata::CTRL_TRANS_GOTOFIX:
      return ReportedFlightState::kFlying;
    case ardrone_msgs::Navdata::CTRL_TRANS_LANDING:
      return ReportedFlightState::kLanding;
    default:
      return ReportedFlightState::kUnknown;
  }
}

}  // namespace ardrone_autopilot
