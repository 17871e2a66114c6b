#include "ardrone_driver/ros/driver_ros.h"

#include <ardrone_msgs/Navdata.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <sensor_msgs/Range.h>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <utility>

#include "ardrone_driver/ros/conversions.h"
#include "ardrone_driver/ros/param_reader.h"

namespace ardrone_driver
{
namespace
{
DriverParams loadParams(const ros::NodeHandle& pnh)
{
  std::vector<std::string> unknown;
  DriverParams p = readDriverParams(pnh, unknown);
  for (const std::string& key : unknown)
  {
    ROS_WARN_NAMED("params", "unknown parameter %s/%s is ignored (typo? see config/driver.yaml)",
                   pnh.getNamespace().c_str(), key.c_str());
  }
  return p;
}
}  // namespace

DriverRos::DriverRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh), params_(loadParams(pnh)), it_(nh_)
{
  DroneClient::Callbacks callbacks;
  callbacks.wall_clock = [] { return ros::Time::now().toSec(); };
  callbacks.navdata = [this](const ardrone_protocol::NavdataPacket& p, double arrival_s)
  { publishNavdata(p, arrival_s); };
  callbacks.image = [this](DecodedImage& image, bool bottom, bool active) { publishImage(image, bottom, active); };
  callbacks.notice = [this](const ClientNotice& n) { logNotice(n); };
  client_ = std::make_unique<DroneClient>(params_, std::move(callbacks));  // binds the sockets

  std::vector<std::string> required = {params_.front_camera_frame_id, params_.bottom_camera_frame_id,
                                       params_.sonar_frame_id};
  if (params_.publish_tf)
  {
    std::vector<geometry_msgs::TransformStamped> transforms;
    for (const FrameMount& m : readFrameMounts(pnh_, "frames", required))
    {
      geometry_msgs::TransformStamped t;
      t.header.stamp = ros::Time::now();
      t.header.frame_id = params_.base_frame_id;
      t.child_frame_id = m.child_frame_id;
      t.transform.translation.x = m.xyz_m[0];
      t.transform.translation.y = m.xyz_m[1];
      t.transform.translation.z = m.xyz_m[2];
      t.transform.rotation.x = m.xyzw[0];
      t.transform.rotation.y = m.xyzw[1];
      t.transform.rotation.z = m.xyzw[2];
      t.transform.rotation.w = m.xyzw[3];
      transforms.push_back(t);
    }
    static_tf_.sendTransform(transforms);
  }

  navdata_pub_ = nh_.advertise<ardrone_msgs::Navdata>("ardrone/navdata", 200);
  imu_pub_ = nh_.advertise<sensor_msgs::Imu>("ardrone/imu", 200);
  velocity_pub_ = nh_.advertise<geometry_msgs::TwistWithCovarianceStamped>("ardrone/velocity", 200);
  sonar_pub_ = nh_.advertise<sensor_msgs::Range>("ardrone/sonar", 200);
  if (params_.link.model == 2)
  {
    mag_pub_ = nh_.advertise<sensor_msgs::MagneticField>("ardrone/mag", 200);
  }
  front_pub_ = it_.advertiseCamera("ardrone/front/image_raw", 10);
  bottom_pub_ = it_.advertiseCamera("ardrone/bottom/image_raw", 10);
  active_pub_ = it_.advertiseCamera("ardrone/image_raw", 10);
  front_info_ =
      std::make_unique<camera_info_manager::CameraInfoManager>(ros::NodeHandle(nh_, "ardrone/front"), "ardrone_front");
  bottom_info_ = std::make_unique<camera_info_manager::CameraInfoManager>(ros::NodeHandle(nh_, "ardrone/bottom"),
                                                                          "ardrone_bottom");
  for (auto& info : {std::make_pair(front_info_.get(), params_.front_camera_info_url),
                     std::make_pair(bottom_info_.get(), params_.bottom_camera_info_url)})
  {
    if (!info.second.empty() && !info.first->validateURL(info.second))
    {
      throw std::invalid_argument("camera_info URL '" + info.second + "' is not a valid camera_info_manager URL");
    }
    if (!info.second.empty() && !info.first->loadCameraInfo(info.second))
    {
      ROS_WARN_NAMED("video", "could not load the calibration %s: camera_info will be uncalibrated",
                     info.second.c_str());
    }
  }

  subscribers_.push_back(nh_.subscribe("cmd_vel", 10, &DriverRos::cmdVelCallback, this));
  subscribers_.push_back(nh_.subscribe("ardrone/takeoff", 10, &DriverRos::takeoffCallback, this));
  subscribers_.push_back(nh_.subscribe("ardrone/land", 10, &DriverRos::landCallback, this));
  subscribers_.push_back(nh_.subscribe("ardrone/reset", 10, &DriverRos::resetCallback, this));
  services_.push_back(nh_.advertiseService("ardrone/togglecam", &DriverRos::toggleCamService, this));
  services_.push_back(nh_.advertiseService("ardrone/setcamchannel", &DriverRos::setCamChannelService, this));
  services_.push_back(nh_.advertiseService("ardrone/flattrim", &DriverRos::flatTrimService, this));
  services_.push_back(nh_.advertiseService("ardrone/setledanimation", &DriverRos::setLedAnimationService, this));
  services_.push_back(nh_.advertiseService("ardrone/setflightanimation", &DriverRos::setFlightAnimationService, this));

  updater_.setHardwareID("ardrone" + std::to_string(params_.link.model) + "@" + params_.drone_ip);
  updater_.add("link", this, &DriverRos::diagnoseLink);
  updater_.add("navdata", this, &DriverRos::diagnoseNavdata);
  updater_.add("battery", this, &DriverRos::diagnoseBattery);
  updater_.add("video", this, &DriverRos::diagnoseVideo);
  updater_.add("configuration", this, &DriverRos::diagnoseConfig);
  diagnostics_timer_ = nh_.createSteadyTimer(ros::WallDuration(params_.diagnostics_period_s),
                                             [this](const ros::SteadyTimerEvent&) { updater_.force_update(); });

  if (params_.link.model == 1)
  {
    ROS_INFO_NAMED("video",
                   "AR.Drone 1.0: UVLC video (codec 0x20) over UDP is decoded; P264 (0x40) is refused and counted");
  }
  ROS_INFO_NAMED("link", "AR.Drone %d.0 at %s: navdata UDP %d, AT UDP %d, video %s %d, control TCP %d",
                 params_.link.model, params_.drone_ip.c_str(), params_.navdata_port, params_.at_port,
                 params_.link.model == 2 ? "TCP" : "UDP", params_.video_port, params_.control_port);

  client_->start();
}

DriverRos::~DriverRos()
{
  client_->stop();
}

void DriverRos::publishNavdata(const ardrone_protocol::NavdataPacket& p, double arrival_s)
{
  const ros::Time stamp = ros::Time(arrival_s) - ros::Duration(params_.navdata_latency_s);
  navdata_pub_.publish(boost::make_shared<ardrone_msgs::Navdata>(toNavdataMsg(p, stamp, params_.base_frame_id)));
  auto imu = boost::make_shared<sensor_msgs::Imu>();
  if (toImuMsg(p, stamp, params_.base_frame_id, params_.imu_orientation_stddev_rad,
               params_.imu_angular_velocity_stddev_rad_s, params_.imu_linear_acceleration_stddev_m_s2, *imu))
  {
    imu_pub_.publish(imu);
  }
  auto twist = boost::make_shared<geometry_msgs::TwistWithCovarianceStamped>();
  if (toVelocityMsg(p, stamp, params_.base_frame_id, params_.velocity_stddev_m_s, *twist))
  {
    velocity_pub_.publish(twist);
  }
  // 2 % slack so that packet jitter does not skip an echo at exactly the sonar's rate.
  const bool sonar_due = params_.sonar_rate_hz <= 0.0 || last_sonar_stamp_.isZero() || stamp < last_sonar_stamp_ ||
                         (stamp - last_sonar_stamp_).toSec() >= 0.98 / params_.sonar_rate_hz;
  auto range = boost::make_shared<sensor_msgs::Range>();
  if (sonar_due && toRangeMsg(p, stamp, params_.sonar_frame_id, params_.sonar_field_of_view_rad,
                              params_.sonar_min_range_m, params_.sonar_max_range_m, *range))
  {
    last_sonar_stamp_ = stamp;
    sonar_pub_.publish(range);
  }
  auto mag = boost::make_shared<sensor_msgs::MagneticField>();
  if (params_.link.model == 2 && toMagneticFieldMsg(p, stamp, params_.base_frame_id, *mag))
  {
    mag_pub_.publish(mag);
  }
}

void DriverRos::publishImage(DecodedImage& image, bool bottom, bool active)
{
  const ros::Time stamp = ros::Time(image.arrival_s) - ros::Duration(params_.video_latency_s);
  const std::string& frame_id = bottom ? params_.bottom_camera_frame_id : params_.front_camera_frame_id;
  auto msg = boost::make_shared<sensor_msgs::Image>();
  toImageMsg(image, stamp, frame_id, *msg);
  auto info = boost::make_shared<sensor_msgs::CameraInfo>((bottom ? bottom_info_ : front_info_)->getCameraInfo());
  // A 1.0 view (a crop or a picture-in-picture inset of the UVLC picture) gets the view's
  // intrinsics from the full camera's calibration; left as loaded when that is not possible.
  if (image.view_channel >= 0 &&
      !toArdrone1ViewCameraInfo(image.view_channel, bottom, static_cast<int>(image.picture_width),
                                static_cast<int>(image.picture_height), *info))
  {
    ROS_WARN_ONCE_NAMED("video",
                        "%s calibration (%ux%u) is not of the AR.Drone 1.0's full camera image: camera_info "
                        "of the view on channel %d left as loaded",
                        bottom ? "bottom" : "front", info->width, info->height, image.view_channel);
  }
  if (info->width == 0 || info->height == 0)
  {
    info->width = msg->width;
    info->height = msg->height;
  }
  else if (info->width != msg->width || info->height != msg->height)
  {
    ROS_WARN_ONCE_NAMED("video", "%s calibration is %ux%u but images are %ux%u", bottom ? "bottom" : "front",
                        info->width, info->height, msg->width, msg->height);
  }
  info->header = msg->header;
  (bottom ? bottom_pub_ : front_pub_).publish(msg, info);
  if (active)
  {
    active_pub_.publish(msg, info);
  }
}

void DriverRos::logNotice(const ClientNotice& n)
{
  // One call site per logger and level (rosconsole caches both per site); the client throttles.
#define ARDRONE_DRIVER_LOG(NAME)                   \
  switch (n.level)                                 \
  {                                                \
    case ClientNotice::Level::kDebug:              \
      ROS_DEBUG_NAMED(NAME, "%s", n.text.c_str()); \
      break;                                       \
    case ClientNotice::Level::kInfo:               \
      ROS_INFO_NAMED(NAME, "%s", n.text.c_str());  \
      break;                                       \
    case ClientNotice::Level::kWarn:               \
      ROS_WARN_NAMED(NAME, "%s", n.text.c_str());  \
      break;                                       \
    case ClientNotice::Level::kError:              \
      ROS_ERROR_NAMED(NAME, "%s", n.text.c_str()); \
      break;                                       \
  }
  switch (n.topic)
  {
    case ClientNotice::Topic::kLink:
      ARDRONE_DRIVER_LOG("link");
      break;
    case ClientNotice::Topic::kNavdata:
      ARDRONE_DRIVER_LOG("navdata");
      break;
    case ClientNotice::Topic::kVideo:
      ARDRONE_DRIVER_LOG("video");
      break;
    case ClientNotice::Topic::kConfig:
      ARDRONE_DRIVER_LOG("config");
      break;
  }
#undef ARDRONE_DRIVER_LOG
}

void DriverRos::cmdVelCallback(const geometry_msgs::TwistConstPtr& msg)
{
  ardrone_protocol::VelocityCommand c;
  c.linear_x = msg->linear.x;
  c.linear_y = msg->linear.y;
  c.linear_z = msg->linear.z;
  c.angular_x = msg->angular.x;
  c.angular_y = msg->angular.y;
  c.angular_z = msg->angular.z;
  if (!client_->setVelocity(c))
  {
    ROS_WARN_THROTTLE_NAMED(1.0, "link", "cmd_vel with a NaN or infinite field dropped: hovering");
  }
}

void DriverRos::takeoffCallback(const std_msgs::EmptyConstPtr&)
{
  client_->takeoff();
  ROS_INFO_THROTTLE_NAMED(1.0, "link", "take off");
}

void DriverRos::landCallback(const std_msgs::EmptyConstPtr&)
{
  client_->land();
  ROS_INFO_THROTTLE_NAMED(1.0, "link", "land");
}

void DriverRos::resetCallback(const std_msgs::EmptyConstPtr&)
{
  client_->toggleEmergency();
  ROS_WARN_THROTTLE_NAMED(1.0, "link", "emergency toggle (motors cut in flight, or recovery from emergency)");
}

bool DriverRos::toggleCamService(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  client_->toggleCamera();
  return true;
}

bool DriverRos::setCamChannelService(ardrone_msgs::CamSelect::Request& req, ardrone_msgs::CamSelect::Response& res)
{
  const int channels = params_.link.model == 1 ? 4 : 2;
  res.result = client_->setVideoChannel(req.channel % channels);
  return true;
}

bool DriverRos::flatTrimService(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  if (!client_->flatTrim())
  {
    ROS_WARN_THROTTLE_NAMED(1.0, "link",
                            "flat trim refused: the drone is flying (trim on the ground, on a flat surface)");
    return false;
  }
  return true;
}

bool DriverRos::setLedAnimationService(ardrone_msgs::LedAnim::Request& req, ardrone_msgs::LedAnim::Response& res)
{
  res.result = std::isfinite(req.freq) && req.freq >= 0.0f;
  if (res.result)
  {
    client_->setLedAnimation(ardrone_protocol::ledServiceTypeToAnimation(req.type), req.freq, req.duration);
  }
  return true;
}

bool DriverRos::setFlightAnimationService(ardrone_msgs::FlightAnim::Request& req,
                                          ardrone_msgs::FlightAnim::Response& res)
{
  res.result = req.duration <= 60000u && client_->setFlightAnimation(req.type, static_cast<int>(req.duration));
  return true;
}

}  // namespace ardrone_driver
