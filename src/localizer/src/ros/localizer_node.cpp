#include "localizer/ros/localizer_node.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <ardrone_msgs/LocalizationResult.h>
#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/exceptions.h>
#include <visualization_msgs/MarkerArray.h>
#include <opencv2/imgproc.hpp>

#include "ardrone_common/ros/tf_wait.h"
#include "localizer/ros/conversions.h"

namespace localizer
{
namespace
{
constexpr double kLogPeriodS = 2.0;
constexpr std::size_t kImageCache = 8;
constexpr double kCovarianceHistoryS = 3.0;

}  // namespace

LocalizerNode::LocalizerNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh),
      private_nh_(private_nh),
      tf_listener_(tf_buffer_, nh),
      it_(nh),
      updater_(nh, private_nh),
      T_base_camera_(visual_map::defaultBottomCameraMount())
{
  config_ = readConfig(private_nh_, nullptr);  // warns on unknown keys
  localizer_ = std::make_unique<Localizer>(config_.core);

  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("localizer/pose", 10);
  result_pub_ = nh_.advertise<ardrone_msgs::LocalizationResult>("localizer/result", 10);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("localizer/matches", 2);
  debug_pub_ = it_.advertise("localizer/debug_image", 2);

  camera_info_sub_ = nh_.subscribe("ardrone/bottom/camera_info", 2, &LocalizerNode::cameraInfoCallback, this);
  cells_sub_ = nh_.subscribe("visual_map/feature_cells", 100, &LocalizerNode::cellsCallback, this);
  snapshot_sub_ = nh_.subscribe("visual_map/feature_cells_snapshot", 1, &LocalizerNode::cellsCallback, this);
  odometry_sub_ = nh_.subscribe(config_.node.odometry_topic, 50, &LocalizerNode::odometryCallback, this,
                                ros::TransportHints().tcpNoDelay());
  features_sub_ = nh_.subscribe("visual_map/frame_features", 5, &LocalizerNode::featuresCallback, this,
                                ros::TransportHints().tcpNoDelay());
  if (config_.node.debug_image)
  {
    image_sub_ = it_.subscribe(config_.node.image_topic, 5, &LocalizerNode::imageCallback, this);
  }

  updater_.setHardwareID("localizer");
  updater_.add("localizer", this, &LocalizerNode::report);
  diagnostics_timer_ = nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_.update(); });

  ROS_INFO_NAMED("localizer", "localizer ready: mode %s, window margin %.2f-%.2f m (%.1f sigma), relocalization %s",
                 toString(config_.core.mode), config_.core.window_min_margin_m, config_.core.window_max_margin_m,
                 config_.core.window_k_sigma, config_.core.relocalization ? "on" : "off");
}

void LocalizerNode::cameraInfoCallback(const sensor_msgs::CameraInfo::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  visual_map::CameraIntrinsics in;
  std::string why;
  if (!fromMsg(*msg, &in, &why))
  {
    ROS_WARN_THROTTLE_NAMED(kLogPeriodS, "localizer.camera_info", "camera_info refused: %s", why.c_str());
    return;
  }
  if (have_camera_ && in.fx == intrinsics_.fx && in.fy == intrinsics_.fy && in.cx == intrinsics_.cx &&
      in.cy == intrinsics_.cy && in.distortion == intrinsics_.distortion && in.width_px == intrinsics_.width_px &&
      in.height_px == intrinsics_.height_px)
  {
    return;
  }
  if (!localizer_->setCamera(in, T_base_camera_, &why))
  {
    ROS_WARN_THROTTLE_NAMED(kLogPeriodS, "localizer.camera_info", "camera_info refused: %s", why.c_str());
    return;
  }
  intrinsics_ = in;
  have_camera_ = true;
  ROS_INFO_NAMED("localizer.camera_info", "camera %dx%d, fx %.1f fy %.1f", in.width_px, in.height_px, in.fx, in.fy);
}

void LocalizerNode::cellsCallback(const ardrone_msgs::FeatureCells::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!msg->header.frame_id.empty() && msg->header.frame_id != config_.node.map_frame)
  {
    ++cell_messages_refused_;
    ROS_WARN_THROTTLE_NAMED(kLogPeriodS, "localizer.map", "feature cells in frame '%s' refused: expected '%s'",
                            msg->header.frame_id.c_str(), config_.node.map_frame.c_str());
    return;
  }
  std::string why;
  if (!mergeCells(*msg, &map_, &why))
  {
    ++cell_messages_refused_;
    ROS_WARN_THROTTLE_NAMED(kLogPeriodS, "localizer.map", "feature cells refused: %s", why.c_str());
  }
}

void LocalizerNode::odometryCallback(const nav_msgs::Odometry::ConstPtr& msg)
{
  Eigen::Matrix3d cov;
  if (!covarianceFromOdometry(*msg, &cov))
  {
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const double t = msg->header.stamp.toSec();
  if (!covariances_.empty() && t < covariances_.back().first)
  {
    covariances_.clear();  // time went back (bag loop, reset)
  }
  covariances_.emplace_back(t, cov);
  while (!covariances_.empty() && covariances_.front().first < t - kCovarianceHistoryS)
  {
    covariances_.pop_front();
  }
}

void LocalizerNode::imageCallback(const sensor_msgs::Image::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  images_.push_back(msg);
  while (images_.size() > kImageCache)
  {
    images_.pop_front();
  }
}

void LocalizerNode::resolveMount(const std::string& camera_frame)
{
  if (mount_resolved_ || camera_frame.empty())
  {
    return;
  }
  try
  {
    const geometry_msgs::TransformStamped tf =
        tf_buffer_.lookupTransform(config_.node.base_frame, camera_frame, ros::Time(0));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() << tf.transform.translation.x, tf.transform.translation.y, tf.transform.translation.z;
    T.linear() = Eigen::Quaterniond(tf.transform.rotation.w, tf.transform.rotation.x, tf.transform.rotation.y,
                                    tf.transform.rotation.z)
                     .normalized()
                     .toRotationMatrix();
    T_base_camera_ = T;
    mount_resolved_ = true;
    if (have_camera_)
    {
      std::string why;
      localizer_->setCamera(intrinsics_, T_base_camera_, &why);
    }
  }
  catch (const tf2::TransformException& e)
  {
    ROS_WARN_THROTTLE_NAMED(kLogPeriodS, "localizer.tf", "no tf %s -> %s yet (%s): using the default bottom mount",
                            config_.node.base_frame.c_str(), camera_frame.c_str(), e.what());
  }
}

bool LocalizerNode::estimateAt(const ros::Time& stamp, PoseEstimate* estimate, std::string* why)
{
  geometry_msgs::TransformStamped tf;
  try
  {
    tf = ardrone_common::lookupWaitingWall(tf_buffer_, config_.node.map_frame, config_.node.base_frame, stamp,
                                           config_.node.tf_timeout_s);
  }
  catch (const tf2::TransformException& e)
  {
    *why = std::string("no EKF pose at the frame's stamp: ") + e.what();
    return false;
  }
  estimate->p_map_base_m << tf.transform.translation.x, tf.transform.translation.y, tf.transform.translation.z;
  tf2::Quaternion q(tf.transform.rotation.x, tf.transform.rotation.y, tf.transform.rotation.z, tf.transform.rotation.w);
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;
  tf2::Matrix3x3(q).getRPY(roll, pitch, yaw);
  estimate->roll_rad = roll;
  estimate->pitch_rad = pitch;
  estimate->yaw_rad = yaw;

  // Nearest odometry covariance in time, or the default.
  const double t = stamp.toSec();
  double best_dt = config_.node.covariance_max_age_s;
  bool found = false;
  for (const auto& [ts, cov] : covariances_)
  {
    if (std::abs(ts - t) <= best_dt)
    {
      best_dt = std::abs(ts - t);
      estimate->covariance = cov;
      found = true;
    }
  }
  if (!found)
  {
    const double sxy = config_.node.default_sigma_xy_m;
    const double syaw = config_.node.default_sigma_yaw_rad;
    estimate->covariance = Eigen::Vector3d(sxy * sxy, sxy * sxy, syaw * syaw).asDiagonal();
  }
  return true;
}

void LocalizerNode::featuresCallback(const ardrone_msgs::FrameFeatures::ConstPtr& msg)
{
  const ros::WallTime t0 = ros::WallTime::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (frames_ > 0 && msg->header.seq > last_seq_ + 1)
  {
    frames_dropped_ += msg->header.seq - last_seq_ - 1;
  }
  last_seq_ = msg->header.seq;
  ++frames_;
  last_frame_ = ros::Time::now();
  LocalizationOutcome out;
  Frame frame;
  std::string why;
  if (!fromMsg(*msg, &frame, &why))
  {
    out.status = Status::kBadFrame;
    out.message = why;
  }
  else if (have_camera_ && (static_cast<int>(msg->image_width) != intrinsics_.width_px ||
                            static_cast<int>(msg->image_height) != intrinsics_.height_px))
  {
    out.status = Status::kBadFrame;
    out.message = "frame is " + std::to_string(msg->image_width) + "x" + std::to_string(msg->image_height) +
                  " but camera_info is " + std::to_string(intrinsics_.width_px) + "x" +
                  std::to_string(intrinsics_.height_px);
  }
  else
  {
    resolveMount(msg->header.frame_id);
    PoseEstimate estimate;
    if (!have_camera_)
    {
      out = localizer_->process(frame, estimate, map_);  // kNoCamera
    }
    else if (!estimateAt(msg->header.stamp, &estimate, &why))
    {
      out.status = Status::kBadPose;
      out.message = why;
    }
    else
    {
      out = localizer_->process(frame, estimate, &map_);  // with the map correction, when on
      if (out.fix())
      {
        pose_pub_.publish(toPoseMsg(out, estimate, msg->header.stamp, config_.node.map_frame));
      }
    }
  }
  if (!out.fix())
  {
    ROS_INFO_THROTTLE_NAMED(kLogPeriodS, "localizer", "no fix: %s: %s", toString(out.status), out.message.c_str());
  }
  if (out.status == Status::kNoCamera || out.status == Status::kBadFrame || out.status == Status::kOutOfOrder ||
      out.status == Status::kBadPose || out.status == Status::kBadCovariance)
  {
    ++refused_;
  }
  if (out.fix())
  {
    ++fixes_;
    last_fix_ = ros::Time::now();
  }
  if (out.status == Status::kRelocalized)
  {
    ++relocalizations_;
  }
  if (out.lost && !lost_)
  {
    ++lost_spells_;
    ROS_WARN_NAMED("localizer", "lost: %s; searching the whole map", out.message.c_str());
  }
  if (out.found)
  {
    ROS_INFO_NAMED("localizer", "found again: %s", out.message.c_str());
  }
  lost_ = out.lost;
  last_status_ = out.fix() ? std::string(toString(out.status)) : std::string(toString(out.status)) + ": " + out.message;
  last_latency_s_ = (ros::WallTime::now() - t0).toSec();
  publishResult(out, msg->header.stamp);
  if (markers_pub_.getNumSubscribers() > 0)
  {
    markers_pub_.publish(toMarkers(out, msg->header.stamp, config_.node.map_frame, config_.node.marker_z_m));
  }
  if (debug_pub_.getNumSubscribers() > 0)
  {
    publishDebugImage(*msg, out);
  }
}

void LocalizerNode::publishResult(const LocalizationOutcome& out, const ros::Time& stamp)
{
  const double latency = (ros::Time::now() - stamp).toSec();
  if (latency > config_.node.late_after_s)
  {
    ++frames_late_;
  }
  result_pub_.publish(toResultMsg(out, config_.core.mode, stamp, config_.node.map_frame, latency));
}

void LocalizerNode::publishDebugImage(const ardrone_msgs::FrameFeatures& msg, const LocalizationOutcome& out)
{
  cv::Mat canvas;
  for (auto it = images_.rbegin(); it != images_.rend(); ++it)
  {
    if ((*it)->header.stamp == msg.header.stamp)
    {
      try
      {
        canvas = cv_bridge::toCvCopy(*it, "bgr8")->image;
      }
      catch (const cv_bridge::Exception& e)
      {
        ROS_WARN_THROTTLE_NAMED(kLogPeriodS, "localizer.debug_image", "image not drawable: %s", e.what());
      }
      break;
    }
  }
  if (canvas.empty())
  {
    canvas = cv::Mat(static_cast<int>(std::max<uint32_t>(1, msg.image_height)),
                     static_cast<int>(std::max<uint32_t>(1, msg.image_width)), CV_8UC3, cv::Scalar(60, 60, 60));
  }
  for (std::size_t i = 0; i < msg.x.size() && i < msg.y.size(); ++i)
  {
    cv::circle(canvas, cv::Point2f(msg.x[i], msg.y[i]), 2, cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
  }
  for (std::size_t i = 0; i < out.pairs.size(); ++i)
  {
    const std::size_t k = static_cast<std::size_t>(out.pair_keypoint[i]);
    if (k >= msg.x.size())
    {
      continue;
    }
    const bool in = out.inlier[i];
    cv::circle(canvas, cv::Point2f(msg.x[k], msg.y[k]), in ? 4 : 3, in ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 0, 230),
               in ? 2 : 1, cv::LINE_AA);
  }
  const std::string text = std::string(toString(out.status)) + "  " + std::to_string(out.inliers) + "/" +
                           std::to_string(out.matches) + (out.lost ? "  LOST" : "");
  cv::putText(canvas, text, cv::Point(4, 14), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              out.fix() ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 0, 230), 1, cv::LINE_AA);
  std_msgs::Header header = msg.header;
  debug_pub_.publish(cv_bridge::CvImage(header, "bgr8", canvas).toImageMsg());
}

void LocalizerNode::report(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  const double stale = config_.node.stale_after_s;
  if (!have_camera_)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "no camera_info");
  }
  else if (map_.empty())
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "feature map empty");
  }
  else if (frames_ == 0 || (now - last_frame_).toSec() > stale)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no frame features");
  }
  else if (lost_)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "lost: searching the whole map");
  }
  else if (fixes_ == 0 || (now - last_fix_).toSec() > stale)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no fix recently");
  }
  else
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "localizing");
  }
  stat.add("mode", toString(config_.core.mode));
  stat.add("lost", lost_ ? "true" : "false");
  stat.add("frames", frames_);
  stat.add("fixes", fixes_);
  stat.add("relocalized fixes", relocalizations_);
  stat.add("lost spells", lost_spells_);
  stat.add("failed frames in a row", localizer_->consecutiveFailures());
  stat.add("frames refused (bad input)", refused_);
  stat.add("frames_dropped", frames_dropped_);
  stat.add("frames_late", frames_late_);
  stat.add("cell messages refused", cell_messages_refused_);
  stat.add("map cells", map_.size());
  stat.add("last status", last_status_);
  stat.add("last processing time (s)", last_latency_s_);
  stat.add("camera mount from", mount_resolved_ ? "tf" : "default (waiting for tf)");
}

}  // namespace localizer
