#include "ardrone_common/ros/tf_wait.h"

#include <ros/ros.h>
#include <tf2/exceptions.h>

namespace ardrone_common
{
geometry_msgs::TransformStamped lookupWaitingWall(const tf2_ros::Buffer& buffer, const std::string& target,
                                                  const std::string& source, const ros::Time& stamp, double timeout_s)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (true)
  {
    try
    {
      return buffer.lookupTransform(target, source, stamp);
    }
    catch (const tf2::ExtrapolationException& e)
    {
      if (std::string(e.what()).find("past") != std::string::npos || ros::WallTime::now() >= deadline || !ros::ok())
      {
        throw;
      }
    }
    catch (const tf2::TransformException&)
    {
      if (ros::WallTime::now() >= deadline || !ros::ok())
      {
        throw;
      }
    }
    ros::WallDuration(0.001).sleep();
  }
}
}  // namespace ardrone_common
