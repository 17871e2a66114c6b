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

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ardrone_driver/driver_params.h"
#include "ardrone_driver/drone_link.h"
#include "ardrone_driver/uvlc_video_link.h"
#include "ardrone_driver/video_decoder.h"
#include "ardrone_protocol/net.h"
#include "ardrone_protocol/pave.h"

namespace ardrone_driver
{
// ardrone_driver_node: owns the sockets and the DroneLink session, and maps them onto ROS.
// Threads: navdata receive (decode + publish at arrival), AT keep-alive (DroneLink::tick every
// at_period_s), video (TCP PaVE + H.264 on 2.0; UDP wake-up on 1.0), control (config dump). ROS
// callbacks run on the spinner thread. The constructor throws on bad parameters or socket setup.
class DriverRos
{
public:
  DriverRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~DriverRos();
  DriverRos(const DriverRos&) = delete;
  DriverRos& operator=(const DriverRos&) = delete;

private:
  // Counters shown in diagnostics, shared between threads.
  struct VideoCounters
  {
    uint64_t bytes = 0;
    uint64_t frames = 0;
    uint64_t connects = 0;
    uint64_t unlabelled = 0;  // images before the video channel was acknowledged
    uint64_t udp_datagrams = 0;
    std::array<uint64_t, static_cast<size_t>(ardrone_protocol::PaveError::kCount)> pave_errors{};
    std::array<uint64_t, static_cast<size_t>(VideoDecodeStatus::kCount)> decode{};
    uint64_t uvlc_pictures = 0;  // AR.Drone 1.0: UVLC pictures decoded
    std::array<uint64_t, static_cast<size_t>(UvlcError::kCount)> uvlc_errors{};
    bool connected = false;
  };
  struct BatteryInfo
  {
    bool have = false;
    float percent = 0.0f;
    float voltage = 0.0f;
    bool low = false;
  };

  double monoNow() const;
  void navdataLoop();
  void atLoop();
  void videoTcpLoop();
  void videoUdpLoop();
  void controlLoop();
  void handleFrame(const ardrone_protocol::PaveFrame& frame, VideoDecoder& decoder);
  void publishNavdata(const ardrone_protocol::NavdataPacket& packet, const ros::Time& stamp);
  void publishImage(DecodedImage& image, const ros::Time& stamp);
  // Publishes on the front or bottom topic (and on ardrone/image_raw when `active`).
  void publishCameraImage(DecodedImage& image, bool bottom, bool active, const ros::Time& stamp);
  void logEvents(const std::vector<LinkEvent>& events);
  void copyVideoCounters(const ardrone_protocol::PaveParser& parser, const VideoDecoder& decoder);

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
  std::chrono::steady_clock::time_point start_;
  ardrone_protocol::Endpoint navdata_ep_;
  ardrone_protocol::Endpoint at_ep_;
  ardrone_protocol::Endpoint video_ep_;
  ardrone_protocol::Endpoint control_ep_;

  std::mutex mutex_;  // guards link_, battery_, firmware_, drone_name_
  DroneLink link_;
  BatteryInfo battery_;
  std::string firmware_;
  std::string drone_name_;

  ardrone_protocol::UdpSocket navdata_socket_;
  ardrone_protocol::UdpSocket at_socket_;

  std::mutex video_mutex_;  // guards video_
  VideoCounters video_;

  std::atomic<bool> running_{true};
  std::atomic<bool> config_dump_wanted_{true};
  std::atomic<uint64_t> foreign_datagrams_{0};
  std::atomic<uint64_t> navdata_published_{0};
  std::atomic<uint64_t> images_published_{0};
  std::atomic<uint64_t> at_datagrams_{0};
  std::atomic<uint64_t> at_send_errors_{0};

  ros::Publisher navdata_pub_;
  ros::Publisher imu_pub_;
  ros::Publisher velocity_pub_;
  ros::Publisher sonar_pub_;
  ros::Time last_sonar_stamp_;  // stamp of the last /ardrone/sonar message (sonar_rate_hz)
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

  std::vector<std::thread> threads_;
};

}  // namespace ardrone_driver

#endif  // ARDRONE_DRIVER_ROS_DRIVER_ROS_H
