#ifndef ARDRONE_EKF_ROS_EKF_NODE_H
#define ARDRONE_EKF_ROS_EKF_NODE_H

#include <memory>
#include <string>

#include <ardrone_msgs/SetPose.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include "ardrone_ekf/config_yaml.h"
#include "ardrone_ekf/estimator.h"

namespace ardrone_ekf
{
// ROS face of the EKF. Subscribes /ardrone/imu, /ardrone/velocity, /ardrone/sonar and (unless
// ~localization is false) /localizer/pose; publishes ~odometry (nav_msgs/Odometry in map, child
// base_link), ~surface_height (geometry_msgs/PointStamped: the surface under the drone, in map), tf
// map -> odom -> base_link (REP-105) and /diagnostics; serves ~reset and ~set_pose.
//
// Two estimators run on the same sensor stream: the map filter also fuses the localizer's fixes; the
// odom filter never does, so odom -> base_link is continuous dead reckoning, and map -> odom =
// T_map_base * T_odom_base^-1 carries the corrections (map -> odom -> base_link = the map filter's pose).
class EkfNode
{
public:
  // Reads the parameters (throws std::invalid_argument on bad ones) and wires topics and services.
  EkfNode(ros::NodeHandle nh, ros::NodeHandle private_nh);

private:
  // Rate, timeout and last arrival of one input, for /diagnostics.
  struct InputMonitor
  {
    std::uint64_t messages = 0;
    std::uint64_t messages_at_last_report = 0;
    // Messages missing from the publisher's header.seq sequence: lost upstream (a bag recorded
    // with gaps) or dropped from this node's subscriber queue when it fell behind.
    std::uint64_t missing = 0;
    std::uint32_t last_seq = 0;
    ros::Time last_arrival;
    ros::Time last_report;
    double rate_hz = 0.0;
  };

  void imuCallback(const sensor_msgs::Imu::ConstPtr& msg);
  void velocityCallback(const geometry_msgs::TwistWithCovarianceStamped::ConstPtr& msg);
  void sonarCallback(const sensor_msgs::Range::ConstPtr& msg);
  void poseCallback(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  bool resetService(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);
  bool setPoseService(ardrone_msgs::SetPose::Request& req, ardrone_msgs::SetPose::Response& res);
  void publishTimer(const ros::TimerEvent& event);
  void diagnosticsTimer(const ros::TimerEvent& event);

  // Counts a message's arrival (ros::Time, so use_sim_time works).
  void arrived(InputMonitor& monitor, std::uint32_t seq);
  // Feeds a sensor measurement to both filters (a fix only to the map filter) and logs the outcome.
  void process(const Measurement& m, bool dead_reckoning_too);
  void publish();
  void resolveSonarMount(const std::string& frame_id);
  void reportInput(diagnostic_updater::DiagnosticStatusWrapper& stat, const InputMonitor& monitor,
                   const InputStats& stats, double timeout_s, bool expected);
  void reportFilter(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  EkfConfig config_;
  std::unique_ptr<Estimator> map_filter_;
  std::unique_ptr<Estimator> odom_filter_;

  ros::Subscriber imu_sub_, velocity_sub_, sonar_sub_, pose_sub_;
  ros::Publisher odom_pub_, surface_pub_;
  ros::ServiceServer reset_srv_, set_pose_srv_;
  ros::Timer publish_timer_, diagnostics_timer_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  diagnostic_updater::Updater updater_;

  InputMonitor imu_monitor_, velocity_monitor_, sonar_monitor_, pose_monitor_;
  Eigen::Matrix3d gyro_cov_ = Eigen::Matrix3d::Zero();
  double last_published_s_ = -1.0;
  bool sonar_mount_resolved_ = false;
  ros::Time first_sonar_;
  std::uint64_t resets_ = 0;
};

}  // namespace ardrone_ekf

#endif  // ARDRONE_EKF_ROS_EKF_NODE_H
