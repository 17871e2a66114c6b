// Fixture of the isolation check's own test: a "core" source that includes ROS. Never compiled.
#include <cmath>

#include <ros/console.h>

#include "ardrone_common/ros/param_reader.h"

#include <geometry_msgs/Pose.h>
