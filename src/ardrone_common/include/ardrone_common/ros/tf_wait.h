#ifndef ARDRONE_COMMON_ROS_TF_WAIT_H
#define ARDRONE_COMMON_ROS_TF_WAIT_H

#include <string>

#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <tf2_ros/buffer.h>

namespace ardrone_common
{
// The transform target <- source at `stamp`, waiting at most timeout_s of wall time for it.
// tf2_ros::Buffer's own timed lookup sleeps in ROS time: against a paused simulated clock (the
// simulator's lockstep, which waits for the node asking) it would not return before the clock moves
// again. A stamp older than the buffer fails at once. Throws the last tf2::TransformException.
geometry_msgs::TransformStamped lookupWaitingWall(const tf2_ros::Buffer& buffer, const std::string& target,
                                                  const std::string& source, const ros::Time& stamp, double timeout_s);
}  // namespace ardrone_common

#endif  // ARDRONE_COMMON_ROS_TF_WAIT_H
