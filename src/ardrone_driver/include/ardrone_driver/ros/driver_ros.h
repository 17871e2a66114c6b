#ifndef ARDRONE_DRIVER_ROS_DRIVER_ROS_H
#define ARDRONE_DRIVER_ROS_DRIVER_ROS_H

#include <ardrone_msgs/CamSelect.h>
#include <ardrone_msgs/FlightAnim.h>
#include <ardrone_msgs/LedAnim.h>
#include <camera_info_manager/camera_info_manager.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Twist.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <memory>
#include <string>
#include <vector>

#include "ardrone_driver/driver_params.h"
#include "ardrone_driver/drone_client.h"

namespace ardrone_driver
{
// ardrone_driver_node: maps a DroneClient (the sockets, threads and session, ROS-free) onto ROS:
// topics, services, static tf, camera_info and diagnostics. The client's callbacks publish on its
// threads (navdata at arrival, images as decoded); ROS callbacks run on the spinner thread. The
// constructor throws on bad parameters or socket setup.
class DriverRos
{
public:
  DriverRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~DriverRos();
  DriverRos(const DriverRos&) = delete;
  DriverRos& operator=(const DriverRos&) = delete;

private:
  void publishNavdata(const ardrone_protocol::NavdataPacket& packet, double arrival_s);
  // Publishes on the front or bottom topic (and on ardrone/image_raw when `active`).
  void publishImage(DecodedImage& image, bool bottom, bool active);
  void logNotice(const ClientNotice& notice);

  void cmdVelCallback(const geometry_msgs::TwistConstPtr& msg);
  void takeoffCallback(const std_msgs::EmptyConstPtr& msg);
  void landCallback(const std_msgs::EmptyConstPtr& msg);
  void resetCallback(const std_msgs::EmptyConstPtr& msg);
  bool toggleCamService(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);
  bool setCamChannelService(ardrone_msgs::CamSelect::Request& req, ardrone_msgs::CamSelect::Response& res);
  bool flatTrimService(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);
  bool setLedAnimationService(ardrone_msgs::LedAnim::Request& req, ardrone_msgs::LedAnim::Response& res);
  bool setFlightAnimationService(ardrone_msgs::FlightAnim::Request& req, ardrone_msgs::FlightAnim::Response& res);

  void diagnoseLink(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void diagnoseNavdata(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void diagnoseBattery(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void diagnoseVideo(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void diagnoseConfig(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  DriverParams params_;

  ros::Publisher navdata_pub_;
  ros::Publisher imu_pub_;
  ros::Publisher velocity_pub_;
  ros::Publisher sonar_pub_;
  ros::Time last_sonar_stamp_;  // stamp of the last /ardrone/sonar message (navdata thread only)
  ros::Publisher mag_pub_;
  image_transport::ImageTransport it_;
  image_transport::CameraPublisher front_pub_;
  image_transport::CameraPublisher bottom_pub_;
  image_transport::CameraPublisher active_pub_;
  std::unique_ptr<camera_info_manager::CameraInfoManager> front_info_;
  std::unique_ptr<camera_info_manager::CameraInfoManager> bottom_info_;
  std::vector<ros::Subscriber> subscribers_;
  std::vector<ros::ServiceServer> services_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  diagnostic_updater::Updater updater_;
  ros::SteadyTimer diagnostics_timer_;

  // Diagnostics rate bookkeeping (spinner thread only).
  double last_diag_s_ = 0.0;
  uint64_t last_diag_navdata_ = 0;
  uint64_t last_diag_images_ = 0;
  uint64_t last_diag_dropped_ = 0;
  double navdata_rate_hz_ = 0.0;
  double image_rate_hz_ = 0.0;

  // Last: constructed once the publishers exist, stopped first.
  std::unique_ptr<DroneClient> client_;
};

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_ROS_DRIVER_ROS_H
