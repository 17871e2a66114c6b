#ifndef ARDRONE_EKF_ROS_CONVERSIONS_H
#define ARDRONE_EKF_ROS_CONVERSIONS_H

#include <string>

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ardrone_ekf/measurements.h"
#include "ardrone_ekf/state.h"

namespace ardrone_ekf
{
// Standard messages <-> core types. Covariances are copied as they are (the core decides what an
// unknown or unusable covariance means); stamps become seconds.

// One Imu message gives the attitude + gyro measurement and the accelerometer measurement.
void fromMsg(const sensor_msgs::Imu& msg, ImuMeasurement* imu, AccelMeasurement* accel);
VelocityMeasurement fromMsg(const geometry_msgs::TwistWithCovarianceStamped& msg);
SonarMeasurement fromMsg(const sensor_msgs::Range& msg);
PoseMeasurement fromMsg(const geometry_msgs::PoseWithCovarianceStamped& msg);

Eigen::Quaterniond fromMsg(const geometry_msgs::Quaternion& q);

// Odometry of base_link in the parent frame (pose and covariance over x y z roll pitch yaw) with the
// twist in base_link (REP-105: linear = R^T v, angular = gyro with gyro_cov).
nav_msgs::Odometry toOdometry(const FilterState& s, const std::string& frame_id, const std::string& child_frame_id,
                              const Eigen::Matrix3d& gyro_cov);

// Pose of a state as an isometry (base_link in the filter's frame).
Eigen::Isometry3d toIsometry(const FilterState& s);

geometry_msgs::TransformStamped toTransform(const Eigen::Isometry3d& T, const ros::Time& stamp,
                                            const std::string& frame_id, const std::string& child_frame_id);

}  // namespace ardrone_ekf

#endif  // ARDRONE_EKF_ROS_CONVERSIONS_H
