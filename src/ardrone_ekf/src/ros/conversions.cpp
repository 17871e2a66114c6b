#include "ardrone_ekf/ros/conversions.h"

#include <tf2_eigen/tf2_eigen.h>

namespace ardrone_ekf
{
namespace
{
Eigen::Matrix3d matrix3(const boost::array<double, 9>& a)
{
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m(r, c) = a[3 * r + c];
    }
  }
  return m;
}
}  // namespace

Eigen::Quaterniond fromMsg(const geometry_msgs::Quaternion& q)
{
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}

void fromMsg(const sensor_msgs::Imu& msg, ImuMeasurement* imu, AccelMeasurement* accel)
{
  const double t = msg.header.stamp.toSec();
  imu->stamp_s = t;
  imu->orientation = fromMsg(msg.orientation);
  imu->orientation_cov = matrix3(msg.orientation_covariance);
  imu->gyro_radps << msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z;
  accel->stamp_s = t;
  accel->accel_mps2 << msg.linear_acceleration.x, msg.linear_acceleration.y, msg.linear_acceleration.z;
  accel->cov = matrix3(msg.linear_acceleration_covariance);
}

VelocityMeasurement fromMsg(const geometry_msgs::TwistWithCovarianceStamped& msg)
{
  VelocityMeasurement m;
  m.stamp_s = msg.header.stamp.toSec();
  m.velocity_mps << msg.twist.twist.linear.x, msg.twist.twist.linear.y, msg.twist.twist.linear.z;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m.cov(r, c) = msg.twist.covariance[6 * r + c];
    }
  }
  return m;
}

SonarMeasurement fromMsg(const sensor_msgs::Range& msg)
{
  SonarMeasurement m;
  m.stamp_s = msg.header.stamp.toSec();
  m.range_m = msg.range;
  m.min_range_m = msg.min_range;
  m.max_range_m = msg.max_range;
  return m;
}

PoseMeasurement fromMsg(const geometry_msgs::PoseWithCovarianceStamped& msg)
{
  PoseMeasurement m;
  m.stamp_s = msg.header.stamp.toSec();
  m.position_m << msg.pose.pose.position.x, msg.pose.pose.position.y, msg.pose.pose.position.z;
  m.orientation = fromMsg(msg.pose.pose.orientation);
  for (int r = 0; r < 6; ++r)
  {
    for (int c = 0; c < 6; ++c)
    {
      m.cov(r, c) = msg.pose.covariance[6 * r + c];
    }
  }
  return m;
}

Eigen::Isometry3d toIsometry(const FilterState& s)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = s.orientation().toRotationMatrix();
  T.translation() = s.position();
  return T;
}

nav_msgs::Odometry toOdometry(const FilterState& s, const std::string& frame_id, const std::string& child_frame_id,
                              const Eigen::Matrix3d& gyro_cov)
{
  nav_msgs::Odometry odom;
  odom.header.stamp.fromSec(s.stamp_s);
  odom.header.frame_id = frame_id;
  odom.child_frame_id = child_frame_id;
  odom.pose.pose.position.x = s.x(kPx);
  odom.pose.pose.position.y = s.x(kPy);
  odom.pose.pose.position.z = s.x(kPz);
  odom.pose.pose.orientation = tf2::toMsg(s.orientation());
  const int pose_idx[6] = {kPx, kPy, kPz, kRoll, kPitch, kYaw};
  for (int r = 0; r < 6; ++r)
  {
    for (int c = 0; c < 6; ++c)
    {
      odom.pose.covariance[6 * r + c] = s.P(pose_idx[r], pose_idx[c]);
    }
  }
  const Eigen::Matrix3d R = s.orientation().toRotationMatrix();
  const Eigen::Vector3d v_body = R.transpose() * s.velocity();
  const Eigen::Matrix3d v_cov = R.transpose() * s.P.block<3, 3>(kVx, kVx) * R;
  odom.twist.twist.linear.x = v_body.x();
  odom.twist.twist.linear.y = v_body.y();
  odom.twist.twist.linear.z = v_body.z();
  odom.twist.twist.angular.x = s.gyro_radps.x();
  odom.twist.twist.angular.y = s.gyro_radps.y();
  odom.twist.twist.angular.z = s.gyro_radps.z();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      odom.twist.covariance[6 * r + c] = v_cov(r, c);
      odom.twist.covariance[6 * (r + 3) + c + 3] = gyro_cov(r, c);
    }
  }
  return odom;
}

geometry_msgs::TransformStamped toTransform(const Eigen::Isometry3d& T, const ros::Time& stamp,
                                            const std::string& frame_id, const std::string& child_frame_id)
{
  geometry_msgs::TransformStamped tf = tf2::eigenToTransform(T);
  tf.header.stamp = stamp;
  tf.header.frame_id = frame_id;
  tf.child_frame_id = child_frame_id;
  return tf;
}

}  // namespace ardrone_ekf
