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

#include "ardrone_driver/ardrone1_camera.h"
#include "ardrone_driver/ros/conversions.h"
#include "ardrone_driver/ros/param_reader.h"
#include "ardrone_driver/uvlc_video_link.h"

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

const char* cameraName(int channel)
{
  switch (channel)
  {
    case 0:
      return "front";
    case 1:
      return "bottom";
    case 2:
      return "front with bottom inset";
    case 3:
      return "bottom with front inset";
    default:
      return "unknown";
  }
}
}  // namespace

DriverRos::DriverRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh),
      pnh_(pnh),
      params_(loadParams(pnh)),
      start_(std::chrono::steady_clock::now()),
      navdata_ep_(ardrone_protocol::makeEndpoint(params_.drone_ip, static_cast<uint16_t>(params_.navdata_port))),
      at_ep_(ardrone_protocol::makeEndpoint(params_.drone_ip, static_cast<uint16_t>(params_.at_port))),
      video_ep_(ardrone_protocol::makeEndpoint(params_.drone_ip, static_cast<uint16_t>(params_.video_port))),
      control_ep_(ardrone_protocol::makeEndpoint(params_.drone_ip, static_cast<uint16_t>(params_.control_port))),
      link_(params_.link),
      it_(nh_)
{
  navdata_socket_.bind(params_.local_ip, static_cast<uint16_t>(params_.navdata_local_port));
  at_socket_.bind(params_.local_ip, static_cast<uint16_t>(params_.at_local_port));
  // As the SDK: a small send buffer keeps AT latency low; AT traffic marked as network control.
  at_socket_.setSendBuffer(256);
  at_socket_.setTos(0xE0);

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

  threads_.emplace_back(&DriverRos::navdataLoop, this);
  threads_.emplace_back(&DriverRos::atLoop, this);
  if (params_.link.model == 2)
  {
    threads_.emplace_back(&DriverRos::videoTcpLoop, this);
  }
  else
  {
    threads_.emplace_back(&DriverRos::videoUdpLoop, this);
  }
  if (params_.read_drone_config)
  {
    threads_.emplace_back(&DriverRos::controlLoop, this);
  }
}

DriverRos::~DriverRos()
{
  running_ = false;
  for (std::thread& t : threads_)
  {
    t.join();
  }
}

double DriverRos::monoNow() const
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void DriverRos::navdataLoop()
{
  std::vector<uint8_t> buffer(ardrone_protocol::kNavdataMaxBytes + 1);
  while (running_)
  {
    size_t size = 0;
    ardrone_protocol::Endpoint from;
    const ardrone_protocol::IoResult r = navdata_socket_.receive(buffer.data(), buffer.size(), size, from, 0.05);
    if (r == ardrone_protocol::IoResult::kError)
    {
      // ECONNREFUSED while nobody listens on the drone's navdata port: the trigger is re-sent.
      ROS_DEBUG_THROTTLE_NAMED(5.0, "navdata", "navdata socket: %s", navdata_socket_.lastError().c_str());
      continue;
    }
    if (r != ardrone_protocol::IoResult::kData)
    {
      continue;
    }
    const ros::Time arrival = ros::Time::now();
    if (from != navdata_ep_)
    {
      ++foreign_datagrams_;
      ROS_WARN_THROTTLE_NAMED(5.0, "navdata", "ignoring a %zu-byte datagram from %s: navdata comes from %s", size,
                              from.toString().c_str(), navdata_ep_.toString().c_str());
      continue;
    }
    ardrone_protocol::NavdataPacket packet;
    ardrone_protocol::NavdataStatus status = ardrone_protocol::NavdataStatus::kOk;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      status = link_.onNavdataDatagram(buffer.data(), size, monoNow(), packet);
    }
    if (status != ardrone_protocol::NavdataStatus::kOk)
    {
      ROS_WARN_THROTTLE_NAMED(5.0, "navdata", "dropped a %zu-byte navdata datagram: %s", size, toString(status));
      continue;
    }
    publishNavdata(packet, arrival - ros::Duration(params_.navdata_latency_s));
  }
}

void DriverRos::publishNavdata(const ardrone_protocol::NavdataPacket& p, const ros::Time& stamp)
{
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
  ++navdata_published_;
  if (p.demo || p.raw_measures)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    battery_.have = battery_.have || p.demo.has_value();
    if (p.demo)
    {
      battery_.percent = static_cast<float>(p.demo->battery_percent);
    }
    if (p.raw_measures)
    {
      battery_.voltage = static_cast<float>(p.raw_measures->vbat_raw_mv * 1e-3);
    }
    battery_.low = p.hasState(ardrone_protocol::kStateVbatLow);
  }
}

void DriverRos::atLoop()
{
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(params_.at_period_s));
  auto next = std::chrono::steady_clock::now();
  while (running_)
  {
    DroneLink::TickOutput out;
    std::vector<LinkEvent> events;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      out = link_.tick(monoNow());
      events = link_.takeEvents();
    }
    for (const std::string& d : ardrone_protocol::packDatagrams(out.commands))
    {
      if (at_socket_.sendTo(at_ep_, reinterpret_cast<const uint8_t*>(d.data()), d.size()))
      {
        ++at_datagrams_;
      }
      else
      {
        ++at_send_errors_;
        ROS_WARN_THROTTLE_NAMED(5.0, "link", "AT send failed: %s", at_socket_.lastError().c_str());
      }
    }
    if (out.send_navdata_trigger && !navdata_socket_.sendTo(navdata_ep_, ardrone_protocol::kNavdataTrigger,
                                                            sizeof(ardrone_protocol::kNavdataTrigger)))
    {
      ROS_WARN_THROTTLE_NAMED(5.0, "link", "navdata trigger failed: %s", navdata_socket_.lastError().c_str());
    }
    logEvents(events);
    next += period;
    const auto now = std::chrono::steady_clock::now();
    if (next < now - std::chrono::seconds(1))
    {
      next = now;  // we were suspended: do not burst to catch up
    }
    std::this_thread::sleep_until(next);
  }
}

void DriverRos::logEvents(const std::vector<LinkEvent>& events)
{
  for (const LinkEvent& e : events)
  {
    switch (e.type)
    {
      case LinkEvent::Type::kLinkUp:
        ROS_INFO_NAMED("link", "navdata from %s: %s", params_.drone_ip.c_str(), e.detail.c_str());
        break;
      case LinkEvent::Type::kLinkLost:
        ROS_ERROR_NAMED("link", "link to %s lost (%s): hovering, re-sending the navdata trigger",
                        params_.drone_ip.c_str(), e.detail.c_str());
        break;
      case LinkEvent::Type::kDroneRestarted:
        config_dump_wanted_ = true;
        ROS_WARN_NAMED("link", "%s", e.detail.c_str());
        break;
      case LinkEvent::Type::kConfigAcked:
        ROS_DEBUG_NAMED("config", "acknowledged: %s", e.detail.c_str());
        break;
      case LinkEvent::Type::kConfigFailed:
        ROS_WARN_NAMED("config", "%s", e.detail.c_str());
        break;
      case LinkEvent::Type::kCmdVelTimeout:
        ROS_DEBUG_NAMED("link", "%s", e.detail.c_str());
        break;
      case LinkEvent::Type::kVideoChannelChanged:
        ROS_INFO_NAMED("video", "active camera: %s (video_channel %s acknowledged)",
                       cameraName(std::atoi(e.detail.c_str())), e.detail.c_str());
        break;
    }
  }
}

void DriverRos::copyVideoCounters(const ardrone_protocol::PaveParser& parser, const VideoDecoder& decoder)
{
  std::lock_guard<std::mutex> lock(video_mutex_);
  for (size_t i = 0; i < video_.pave_errors.size(); ++i)
  {
    video_.pave_errors[i] = parser.errorCount(static_cast<ardrone_protocol::PaveError>(i));
  }
  for (size_t i = 0; i < video_.decode.size(); ++i)
  {
    video_.decode[i] = decoder.count(static_cast<VideoDecodeStatus>(i));
  }
  video_.frames = parser.framesParsed();
}

void DriverRos::videoTcpLoop()
{
  ardrone_protocol::PaveParser::Params pave_params;
  pave_params.max_payload_bytes = static_cast<size_t>(params_.video_max_payload_bytes);
  ardrone_protocol::PaveParser parser(pave_params);
  VideoDecoder decoder;
  ardrone_protocol::TcpClient tcp;
  std::vector<uint8_t> buffer(1 << 16);
  double last_attempt = -1e9;
  double last_data = 0.0;
  while (running_)
  {
    const double now = monoNow();
    LinkState state = LinkState::kWaiting;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      state = link_.state(now);
    }
    if (state == LinkState::kLost && tcp.connected())
    {
      tcp.close();
      ROS_WARN_NAMED("video", "link lost: video connection closed, reconnecting");
    }
    if (!tcp.connected())
    {
      {
        std::lock_guard<std::mutex> lock(video_mutex_);
        video_.connected = false;
      }
      // Reconnect once navdata is back: a lost drone cannot stream either.
      if (state == LinkState::kLost || now - last_attempt < params_.video_reconnect_period_s)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      last_attempt = now;
      if (!tcp.connect(video_ep_, 1.0))
      {
        ROS_WARN_THROTTLE_NAMED(5.0, "video", "video: %s", tcp.lastError().c_str());
        continue;
      }
      ROS_INFO_NAMED("video", "video stream connected (TCP %s)", video_ep_.toString().c_str());
      parser.reset();
      decoder.reset();  // wait for an IDR: no garbage after a reconnect
      last_data = monoNow();
      std::lock_guard<std::mutex> lock(video_mutex_);
      video_.connected = true;
      ++video_.connects;
      continue;
    }
    size_t size = 0;
    const ardrone_protocol::IoResult r = tcp.receive(buffer.data(), buffer.size(), size, 0.05);
    if (r == ardrone_protocol::IoResult::kData)
    {
      const ros::Time arrival = ros::Time::now();
      last_data = monoNow();
      parser.feed(buffer.data(), size, arrival.toSec());
      {
        std::lock_guard<std::mutex> lock(video_mutex_);
        video_.bytes += size;
      }
      ardrone_protocol::PaveFrame frame;
      while (parser.next(frame))
      {
        handleFrame(frame, decoder);
      }
      copyVideoCounters(parser, decoder);
    }
    else if (r == ardrone_protocol::IoResult::kTimeout)
    {
      if (monoNow() - last_data > params_.video_timeout_s)
      {
        ROS_WARN_NAMED("video", "no video for %.1f s: reconnecting", params_.video_timeout_s);
        tcp.close();
      }
    }
    else
    {
      ROS_WARN_THROTTLE_NAMED(
          5.0, "video", "video connection %s: reconnecting",
          r == ardrone_protocol::IoResult::kClosed ? "closed by the drone" : tcp.lastError().c_str());
      tcp.close();
    }
  }
}

void DriverRos::videoUdpLoop()
{
  // AR.Drone 1.0: UVLC pictures over UDP (docs/VIDEO_ARDRONE1.md); the link sends the wake-up
  // byte on open and whenever the stream has been silent for 1 s, as the SDK does.
  UvlcVideoLink::Params lp;
  lp.drone_ip = params_.drone_ip;
  lp.drone_port = static_cast<uint16_t>(params_.video_port);
  lp.local_ip = params_.local_ip;
  lp.local_port = static_cast<uint16_t>(params_.video_local_port);
  UvlcVideoLink link(lp);
  YuvPicture picture;
  uint64_t foreign = 0;
  while (running_)
  {
    const UvlcVideoLink::Event e = link.poll(monoNow(), 0.1, picture);
    const double arrival_s = ros::Time::now().toSec();
    foreign_datagrams_ += link.foreignDatagrams() - foreign;
    foreign = link.foreignDatagrams();
    {
      std::lock_guard<std::mutex> lock(video_mutex_);
      video_.connected = link.datagrams() > 0 && monoNow() - link.lastDataTime() < 2.0;
      video_.bytes = link.bytes();
      video_.udp_datagrams = link.datagrams();
      video_.uvlc_pictures = link.decoder().picturesDecoded();
      for (size_t k = 0; k < video_.uvlc_errors.size(); ++k)
      {
        video_.uvlc_errors[k] = link.decoder().errorCount(static_cast<UvlcError>(k));
      }
    }
    if (e == UvlcVideoLink::Event::kDropped)
    {
      ROS_WARN_THROTTLE_NAMED(5.0, "video", "UVLC datagram dropped: %s (%s)", toString(link.decoder().lastError()),
                              link.decoder().lastErrorDetail().c_str());
    }
    if (e != UvlcVideoLink::Event::kPicture)
    {
      continue;
    }
    int channel = -1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      channel = link_.activeVideoChannel();
    }
    DecodedImage front;
    DecodedImage bottom;
    const int shown = channel < 0 ? 0 : ardrone1Images(picture, channel, arrival_s, front, bottom);
    if (shown == 0)
    {
      // Before video:video_channel is acknowledged the camera is unknown: no image rather than a
      // mislabelled one.
      std::lock_guard<std::mutex> lock(video_mutex_);
      ++video_.unlabelled;
      continue;
    }
    const ros::Time stamp = ros::Time(arrival_s) - ros::Duration(params_.video_latency_s);
    // ardrone/image_raw carries the large image of the channel (front on 0 and 2, bottom on 1 and 3).
    const bool bottom_large = channel == 1 || channel == 3;
    if (shown & kArdrone1Bottom)
    {
      publishCameraImage(bottom, true, bottom_large, stamp);
    }
    if (shown & kArdrone1Front)
    {
      publishCameraImage(front, false, !bottom_large, stamp);
    }
  }
}

void DriverRos::handleFrame(const ardrone_protocol::PaveFrame& frame, VideoDecoder& decoder)
{
  DecodedImage image;
  const VideoDecodeStatus status = decoder.decode(frame, image);
  if (status == VideoDecodeStatus::kImage)
  {
    publishImage(image, ros::Time(frame.arrival_s) - ros::Duration(params_.video_latency_s));
  }
  else if (status == VideoDecodeStatus::kDecodeError || status == VideoDecodeStatus::kBadDimensions)
  {
    ROS_WARN_THROTTLE_NAMED(5.0, "video", "video frame %u dropped: %s", frame.header.frame_number, toString(status));
  }
  else if (status == VideoDecodeStatus::kUnsupportedCodec)
  {
    ROS_WARN_ONCE_NAMED("video", "video codec %d is not decoded (AR.Drone 1.0 UVLC/P264?): no images",
                        frame.header.video_codec);
  }
}

void DriverRos::publishImage(DecodedImage& image, const ros::Time& stamp)
{
  int channel = -1;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    channel = link_.activeVideoChannel();
  }
  if (channel != 0 && channel != 1)
  {
    // Before video:video_channel is acknowledged the camera is unknown: better no image than a
    // bottom image labelled front.
    std::lock_guard<std::mutex> lock(video_mutex_);
    ++video_.unlabelled;
    return;
  }
  publishCameraImage(image, channel == 1, true, stamp);
}

void DriverRos::publishCameraImage(DecodedImage& image, bool bottom, bool active, const ros::Time& stamp)
{
  const std::string& frame_id = bottom ? params_.bottom_camera_frame_id : params_.front_camera_frame_id;
  auto msg = boost::make_shared<sensor_msgs::Image>();
  toImageMsg(image, stamp, frame_id, *msg);
  auto info = boost::make_shared<sensor_msgs::CameraInfo>((bottom ? bottom_info_ : front_info_)->getCameraInfo());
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
  ++images_published_;
}

void DriverRos::controlLoop()
{
  while (running_)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!config_dump_wanted_)
    {
      continue;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (link_.state(monoNow()) != LinkState::kConnected)
      {
        continue;
      }
    }
    config_dump_wanted_ = false;
    ardrone_protocol::TcpClient tcp;
    if (!tcp.connect(control_ep_, 1.0))
    {
      ROS_WARN_NAMED("config", "cannot read the drone configuration on TCP %s: %s", control_ep_.toString().c_str(),
                     tcp.lastError().c_str());
      continue;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      link_.requestConfigDump();
    }
    std::string dump;
    std::vector<uint8_t> buffer(4096);
    const double deadline = monoNow() + 2.0;
    while (running_ && monoNow() < deadline && dump.find('\0') == std::string::npos && dump.size() < (1u << 16))
    {
      size_t size = 0;
      const ardrone_protocol::IoResult r = tcp.receive(buffer.data(), buffer.size(), size, 0.1);
      if (r == ardrone_protocol::IoResult::kData)
      {
        dump.append(reinterpret_cast<const char*>(buffer.data()), size);
      }
      else if (r != ardrone_protocol::IoResult::kTimeout)
      {
        break;
      }
    }
    const std::string firmware = ardrone_protocol::findConfigValue(dump, "general:num_version_soft");
    const std::string name = ardrone_protocol::findConfigValue(dump, "general:ardrone_name");
    if (firmware.empty())
    {
      ROS_WARN_NAMED("config", "the configuration dump (%zu bytes) holds no general:num_version_soft", dump.size());
      continue;
    }
    float battery = 0.0f;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      firmware_ = firmware;
      drone_name_ = name;
      battery = battery_.percent;
    }
    ROS_INFO_NAMED("config", "connected to '%s' (AR.Drone %d.0, firmware %s), battery %.0f%%", name.c_str(),
                   params_.link.model, firmware.c_str(), battery);
    if (firmware[0] == '0')
    {
      ROS_WARN_NAMED("config", "firmware %s looks like a pre-release (starts with 0)", firmware.c_str());
    }
  }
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
  bool ok = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ok = link_.setVelocity(c, monoNow());
  }
  if (!ok)
  {
    ROS_WARN_THROTTLE_NAMED(1.0, "link", "cmd_vel with a NaN or infinite field dropped: hovering");
  }
}

void DriverRos::takeoffCallback(const std_msgs::EmptyConstPtr&)
{
  std::lock_guard<std::mutex> lock(mutex_);
  link_.takeoff();
  ROS_INFO_THROTTLE_NAMED(1.0, "link", "take off");
}

void DriverRos::landCallback(const std_msgs::EmptyConstPtr&)
{
  std::lock_guard<std::mutex> lock(mutex_);
  link_.land();
  ROS_INFO_THROTTLE_NAMED(1.0, "link", "land");
}

void DriverRos::resetCallback(const std_msgs::EmptyConstPtr&)
{
  std::lock_guard<std::mutex> lock(mutex_);
  link_.toggleEmergency(monoNow());
  ROS_WARN_THROTTLE_NAMED(1.0, "link", "emergency toggle (motors cut in flight, or recovery from emergency)");
}

bool DriverRos::toggleCamService(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  std::lock_guard<std::mutex> lock(mutex_);
  link_.toggleCamera();
  return true;
}

bool DriverRos::setCamChannelService(ardrone_msgs::CamSelect::Request& req, ardrone_msgs::CamSelect::Response& res)
{
  const int channels = params_.link.model == 1 ? 4 : 2;
  std::lock_guard<std::mutex> lock(mutex_);
  res.result = link_.setVideoChannel(req.channel % channels);
  return true;
}

bool DriverRos::flatTrimService(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!link_.flatTrim())
  {
    ROS_WARN_THROTTLE_NAMED(1.0, "link",
                            "flat trim refused: the drone is flying (trim on the ground, on a flat surface)");
    return false;
  }
  return true;
}

bool DriverRos::setLedAnimationService(ardrone_msgs::LedAnim::Request& req, ardrone_msgs::LedAnim::Response& res)
{
  if (!std::isfinite(req.freq) || req.freq < 0.0f)
  {
    res.result = false;
    return true;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  link_.setLedAnimation(ardrone_protocol::ledServiceTypeToAnimation(req.type), req.freq, req.duration);
  res.result = true;
  return true;
}

bool DriverRos::setFlightAnimationService(ardrone_msgs::FlightAnim::Request& req,
                                          ardrone_msgs::FlightAnim::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex_);
  res.result = req.duration <= 60000u && link_.setFlightAnimation(req.type, static_cast<int>(req.duration));
  return true;
}

void DriverRos::diagnoseLink(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  const double now = monoNow();
  const uint64_t published = navdata_published_;
  const uint64_t images = images_published_;
  if (now > last_diag_s_)
  {
    const double dt = now - last_diag_s_;
    navdata_rate_hz_ = (published - last_diag_navdata_) / dt;
    image_rate_hz_ = (images - last_diag_images_) / dt;
  }
  last_diag_s_ = now;
  last_diag_navdata_ = published;
  last_diag_images_ = images;

  std::lock_guard<std::mutex> lock(mutex_);
  const LinkState state = link_.state(now);
  const double age = link_.haveNavdata() ? now - link_.lastNavdataTime() : -1.0;
  switch (state)
  {
    case LinkState::kLost:
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "link lost: no navdata for %.2f s", age);
      break;
    case LinkState::kWaiting:
      stat.summary(now > 2.0 ? diagnostic_msgs::DiagnosticStatus::ERROR : diagnostic_msgs::DiagnosticStatus::WARN,
                   "waiting for navdata from " + params_.drone_ip);
      break;
    case LinkState::kBootstrap:
    case LinkState::kConfiguring:
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, std::string("connected, ") + toString(state));
      break;
    case LinkState::kConnected:
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "connected");
      break;
  }
  stat.add("state", toString(state));
  stat.add("drone", params_.drone_ip);
  stat.add("model", params_.link.model);
  stat.add("firmware", firmware_);
  stat.add("name", drone_name_);
  stat.addf("navdata age (s)", "%.3f", age);
  stat.addf("navdata rate (Hz)", "%.1f", navdata_rate_hz_);
  stat.add("hovering (no fresh cmd_vel)", link_.hovering());
  stat.add("active camera", cameraName(link_.activeVideoChannel()));
  stat.add("AT datagrams sent", static_cast<uint64_t>(at_datagrams_));
  stat.add("AT send errors", static_cast<uint64_t>(at_send_errors_));
  stat.add("AT sequence", link_.nextAtSequence());
  stat.add("foreign datagrams ignored", static_cast<uint64_t>(foreign_datagrams_));
  std::string flags;
  for (int b = 0; b < 32; ++b)
  {
    if (link_.lastDroneState() & (1u << b))
    {
      flags += (flags.empty() ? "" : " ") + std::string(ardrone_protocol::stateBitName(b));
    }
  }
  stat.add("drone state", flags);
}

void DriverRos::diagnoseNavdata(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  ardrone_protocol::NavdataStats s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = link_.navdataStats();
  }
  const uint64_t dropped = s.dropped();
  const uint64_t new_drops = dropped - last_diag_dropped_;
  last_diag_dropped_ = dropped;
  if (new_drops > 0)
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%lu navdata datagrams dropped since the last report",
                  static_cast<unsigned long>(new_drops));  // NOLINT(runtime/int)
  }
  else
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "decoding");
  }
  stat.add("accepted", s.accepted());
  for (size_t i = 1; i < s.packets.size(); ++i)
  {
    stat.add(std::string("dropped: ") + toString(static_cast<ardrone_protocol::NavdataStatus>(i)), s.packets[i]);
  }
  for (size_t i = 0; i < s.block_issues.size(); ++i)
  {
    stat.add(std::string("skipped: ") + toString(static_cast<ardrone_protocol::NavdataBlockIssue>(i)),
             s.block_issues[i]);
  }
}

void DriverRos::diagnoseBattery(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!battery_.have)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no battery reading yet");
    return;
  }
  if (battery_.low || battery_.percent < params_.battery_warn_percent)
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "battery low: %.0f%%", battery_.percent);
  }
  else
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%.0f%%", battery_.percent);
  }
  stat.addf("percent", "%.0f", battery_.percent);
  stat.addf("voltage (V)", "%.3f", battery_.voltage);
  stat.add("low-battery flag", battery_.low);
}

void DriverRos::diagnoseVideo(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  VideoCounters v;
  {
    std::lock_guard<std::mutex> lock(video_mutex_);
    v = video_;
  }
  if (params_.link.model == 1 && v.uvlc_pictures == 0)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                 v.connected ? "AR.Drone 1.0: no UVLC picture decoded yet" : "AR.Drone 1.0 video: no datagram yet");
  }
  else if (!v.connected)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "video not connected");
  }
  else
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%.1f images/s", image_rate_hz_);
  }
  stat.add("connected", v.connected);
  stat.add("connections", v.connects);
  stat.add("bytes", v.bytes);
  stat.add("PaVE frames", v.frames);
  stat.add("UDP datagrams", v.udp_datagrams);
  stat.add("images published", static_cast<uint64_t>(images_published_));
  stat.add("images before the channel ACK (dropped)", v.unlabelled);
  for (size_t i = 0; i < v.pave_errors.size(); ++i)
  {
    stat.add(std::string("PaVE: ") + toString(static_cast<ardrone_protocol::PaveError>(i)), v.pave_errors[i]);
  }
  for (size_t i = 0; i < v.decode.size(); ++i)
  {
    stat.add(std::string("decoder: ") + toString(static_cast<VideoDecodeStatus>(i)), v.decode[i]);
  }
  if (params_.link.model == 1)
  {
    stat.add("UVLC pictures", v.uvlc_pictures);
    for (size_t i = 0; i < v.uvlc_errors.size(); ++i)
    {
      stat.add(std::string("UVLC: ") + toString(static_cast<UvlcError>(i)), v.uvlc_errors[i]);
    }
  }
}

void DriverRos::diagnoseConfig(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const ConfigHandshake& h = link_.handshake();
  if (h.failedCount() > 0)
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%lu configuration writes not acknowledged",
                  static_cast<unsigned long>(h.failedCount()));  // NOLINT(runtime/int)
  }
  else if (h.busy())
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%zu writes pending", h.pending());
  }
  else
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "configured");
  }
  stat.add("acknowledged", h.acknowledgedCount());
  stat.add("failed", h.failedCount());
  stat.add("retries", h.retryCount());
  stat.add("pending", h.pending());
  stat.add("requested camera", cameraName(link_.requestedVideoChannel()));
}

}  // namespace ardrone_driver
