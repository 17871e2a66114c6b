#include "ardrone_ekf/ros/ekf_node.h"

#include <cmath>
#include <vector>

#include <geometry_msgs/PointStamped.h>
#include <nav_msgs/Odometry.h>
#include <tf2/exceptions.h>

#include "ardrone_ekf/ros/conversions.h"
#include "ardrone_ekf/ros/param_reader.h"

namespace ardrone_ekf
{
namespace
{
constexpr double kLogPeriodS = 2.0;

std::string loggerFor(Input input)
{
  return std::string("ardrone_ekf.") + inputName(input);
}

bool knownCovariance(const boost::array<double, 9>& cov)
{
  if (cov[0] == -1.0)
  {
    return false;
  }
  for (double v : cov)
  {
    if (v != 0.0)
    {
      return true;
    }
  }
  return false;
}
}  // namespace

EkfNode::EkfNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh), tf_listener_(tf_buffer_, nh), updater_(nh, private_nh)
{
  std::vector<std::string> unknown;
  config_ = readConfig(private_nh_, &unknown);
  for (const std::string& key : unknown)
  {
    ROS_WARN_NAMED("ardrone_ekf.params", "unknown parameter ~%s is ignored (see config/ekf.yaml for the keys)",
                   key.c_str());
  }
  EkfParams map_params = config_.ekf;
  map_params.fuse_pose = config_.ekf.fuse_pose && config_.node.localization;
  EkfParams odom_params = config_.ekf;
  odom_params.fuse_pose = false;
  map_filter_ = std::make_unique<Estimator>(map_params);
  odom_filter_ = std::make_unique<Estimator>(odom_params);
  gyro_cov_ = Eigen::Matrix3d::Identity() * config_.ekf.gyro_noise_radps * config_.ekf.gyro_noise_radps * 200.0;

  // Queues that hold seconds of input, not milliseconds: the simulator runs faster than real time
  // (200 Hz navdata at speed 4 is 800 messages a second) and a node starved of CPU for a moment
  // must catch up rather than lose measurements; what is lost anyway is counted (seq gaps).
  constexpr std::uint32_t kFastQueue = 2000;  // imu, velocity, odometry: 200 Hz sources
  constexpr std::uint32_t kSlowQueue = 200;   // sonar (25 Hz), fixes (camera rate)
  odom_pub_ = private_nh_.advertise<nav_msgs::Odometry>("odometry", kFastQueue);
  surface_pub_ = private_nh_.advertise<geometry_msgs::PointStamped>("surface_height", kSlowQueue);
  imu_sub_ = nh_.subscribe("ardrone/imu", kFastQueue, &EkfNode::imuCallback, this, ros::TransportHints().tcpNoDelay());
  velocity_sub_ = nh_.subscribe("ardrone/velocity", kFastQueue, &EkfNode::velocityCallback, this,
                                ros::TransportHints().tcpNoDelay());
  sonar_sub_ =
      nh_.subscribe("ardrone/sonar", kSlowQueue, &EkfNode::sonarCallback, this, ros::TransportHints().tcpNoDelay());
  if (config_.node.localization)
  {
    pose_sub_ =
        nh_.subscribe("localizer/pose", kSlowQueue, &EkfNode::poseCallback, this, ros::TransportHints().tcpNoDelay());
  }
  reset_srv_ = private_nh_.advertiseService("reset", &EkfNode::resetService, this);
  set_pose_srv_ = private_nh_.advertiseService("set_pose", &EkfNode::setPoseService, this);
  if (config_.node.publish_rate_hz > 0.0)
  {
    publish_timer_ = nh_.createTimer(ros::Duration(1.0 / config_.node.publish_rate_hz), &EkfNode::publishTimer, this);
  }

  updater_.setHardwareID("ardrone_ekf");
  updater_.add("imu",
               [this](diagnostic_updater::DiagnosticStatusWrapper& stat)
               {
                 reportInput(stat, imu_monitor_, map_filter_->stats(Input::kImu), config_.node.sensor_timeout_s, true);
                 const InputStats& acc = map_filter_->stats(Input::kAccel);
                 stat.add("accel rejected", acc.rejected);
                 stat.add("accel invalid", acc.invalid);
               });
  updater_.add("velocity",
               [this](diagnostic_updater::DiagnosticStatusWrapper& stat) {
                 reportInput(stat, velocity_monitor_, map_filter_->stats(Input::kVelocity),
                             config_.node.sensor_timeout_s, true);
               });
  updater_.add("sonar",
               [this](diagnostic_updater::DiagnosticStatusWrapper& stat)
               {
                 reportInput(stat, sonar_monitor_, map_filter_->stats(Input::kSonar), config_.node.sensor_timeout_s,
                             true);
                 stat.add("surface steps", map_filter_->stats(Input::kSonar).surface_steps);
                 stat.add("mount from", sonar_mount_resolved_ ? "resolved" : "fallback (waiting for tf)");
               });
  updater_.add("localizer pose",
               [this](diagnostic_updater::DiagnosticStatusWrapper& stat)
               {
                 reportInput(stat, pose_monitor_, map_filter_->stats(Input::kPose), config_.node.pose_timeout_s,
                             config_.node.localization);
               });
  updater_.add("filter", [this](diagnostic_updater::DiagnosticStatusWrapper& stat) { reportFilter(stat); });
  diagnostics_timer_ = nh_.createTimer(ros::Duration(1.0), &EkfNode::diagnosticsTimer, this);

  ROS_INFO_NAMED("ardrone_ekf", "EKF ready: initial pose [%.3f, %.3f, %.3f, %.3f], localization %s, odometry %s",
                 config_.ekf.initial_pose[0], config_.ekf.initial_pose[1], config_.ekf.initial_pose[2],
                 config_.ekf.initial_pose[3], config_.node.localization ? "on" : "off (dead reckoning)",
                 config_.node.publish_rate_hz > 0.0 ? "on a timer" : "at the velocity rate");
}

void EkfNode::arrived(InputMonitor& monitor, std::uint32_t seq)
{
  // A sequence that stands still (publishers that leave seq at 0) or restarts is not a gap.
  if (monitor.messages > 0 && seq > monitor.last_seq + 1)
  {
    monitor.missing += seq - monitor.last_seq - 1;
  }
  monitor.last_seq = seq;
  ++monitor.messages;
  monitor.last_arrival = ros::Time::now();
}

void EkfNode::process(const Measurement& m, bool dead_reckoning_too)
{
  const Input input = inputOf(m);
  const ProcessResult r = map_filter_->process(m);
  if (dead_reckoning_too)
  {
    const ProcessResult o = odom_filter_->process(m);
    if (o.status == Status::kResetTimeJump && r.status != Status::kResetTimeJump)
    {
      ROS_WARN_THROTTLE_NAMED(1.0, "ardrone_ekf", "odom filter: %s", o.message.c_str());
    }
  }
  const std::string logger = loggerFor(input);
  switch (r.status)
  {
    case Status::kApplied:
    case Status::kSkipped:
      if (!r.message.empty())
      {
        ROS_INFO_THROTTLE_NAMED(kLogPeriodS, logger, "%s: %s", inputName(input), r.message.c_str());
      }
      break;
    case Status::kSurfaceStep:
      ROS_INFO_THROTTLE_NAMED(0.5, logger, "%s", r.message.c_str());
      break;
    case Status::kRejected:
    case Status::kInvalid:
    case Status::kTooOld:
    case Status::kBeforeStart:
      ROS_WARN_THROTTLE_NAMED(kLogPeriodS, logger, "%s", r.message.c_str());
      break;
    case Status::kReanchored:
      ROS_WARN_NAMED(logger, "%s: %s", inputName(input), r.message.c_str());
      break;
    case Status::kResetTimeJump:
      ROS_WARN_THROTTLE_NAMED(1.0, "ardrone_ekf", "%s", r.message.c_str());
      ++resets_;
      last_published_s_ = -1.0;
      tf_buffer_.clear();
      break;
  }
}

void EkfNode::imuCallback(const sensor_msgs::Imu::ConstPtr& msg)
{
  arrived(imu_monitor_, msg->header.seq);
  if (msg->header.frame_id != config_.node.base_frame)
  {
    ROS_WARN_ONCE_NAMED("ardrone_ekf.imu", "/ardrone/imu is in frame '%s', expected '%s': used as if in '%s'",
                        msg->header.frame_id.c_str(), config_.node.base_frame.c_str(), config_.node.base_frame.c_str());
  }
  ImuMeasurement imu;
  AccelMeasurement accel;
  fromMsg(*msg, &imu, &accel);
  if (knownCovariance(msg->angular_velocity_covariance))
  {
    for (int i = 0; i < 9; ++i)
    {
      gyro_cov_(i / 3, i % 3) = msg->angular_velocity_covariance[i];
    }
  }
  process(imu, true);
  process(accel, true);
}

void EkfNode::velocityCallback(const geometry_msgs::TwistWithCovarianceStamped::ConstPtr& msg)
{
  arrived(velocity_monitor_, msg->header.seq);
  if (msg->header.frame_id != config_.node.base_frame)
  {
    ROS_WARN_ONCE_NAMED("ardrone_ekf.velocity", "/ardrone/velocity is in frame '%s', expected '%s': used as if in '%s'",
                        msg->header.frame_id.c_str(), config_.node.base_frame.c_str(), config_.node.base_frame.c_str());
  }
  process(fromMsg(*msg), true);
  if (config_.node.publish_rate_hz <= 0.0)
  {
    publish();
  }
}

void EkfNode::sonarCallback(const sensor_msgs::Range::ConstPtr& msg)
{
  arrived(sonar_monitor_, msg->header.seq);
  resolveSonarMount(msg->header.frame_id);
  process(fromMsg(*msg), true);
  if (map_filter_->started())
  {
    const FilterState& s = map_filter_->latest();
    geometry_msgs::PointStamped surface;
    surface.header.stamp.fromSec(s.stamp_s);
    surface.header.frame_id = config_.node.map_frame;
    surface.point.x = s.x(kPx);
    surface.point.y = s.x(kPy);
    surface.point.z = s.x(kSurface);
    surface_pub_.publish(surface);
  }
}

void EkfNode::poseCallback(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg)
{
  arrived(pose_monitor_, msg->header.seq);
  if (msg->header.frame_id != config_.node.map_frame)
  {
    ROS_WARN_THROTTLE_NAMED(kLogPeriodS, "ardrone_ekf.pose", "fix in frame '%s' refused: fixes must be in '%s'",
                            msg->header.frame_id.c_str(), config_.node.map_frame.c_str());
    return;
  }
  process(fromMsg(*msg), false);
}

void EkfNode::resolveSonarMount(const std::string& frame_id)
{
  if (sonar_mount_resolved_)
  {
    return;
  }
  const ros::Time now = ros::Time::now();
  if (first_sonar_.isZero() || now < first_sonar_)
  {
    first_sonar_ = now;
  }
  try
  {
    const geometry_msgs::TransformStamped tf =
        tf_buffer_.lookupTransform(config_.node.base_frame, frame_id, ros::Time(0));
    const Eigen::Vector3d xyz(tf.transform.translation.x, tf.transform.translation.y, tf.transform.translation.z);
    const Eigen::Quaterniond q = fromMsg(tf.transform.rotation);
    map_filter_->setSonarMount(xyz, q);
    odom_filter_->setSonarMount(xyz, q);
    sonar_mount_resolved_ = true;
    ROS_INFO_ONCE_NAMED("ardrone_ekf.sonar", "sonar mount from tf %s -> %s: [%.3f, %.3f, %.3f]",
                        config_.node.base_frame.c_str(), frame_id.c_str(), xyz.x(), xyz.y(), xyz.z());
  }
  catch (const tf2::TransformException& e)
  {
    if ((now - first_sonar_).toSec() >= config_.node.sonar_tf_wait_s)
    {
      sonar_mount_resolved_ = true;
      ROS_WARN_ONCE_NAMED("ardrone_ekf.sonar", "no tf %s -> '%s' after %.1f s (%s): using sonar_mount_xyz_m/xyzw",
                          config_.node.base_frame.c_str(), frame_id.c_str(), config_.node.sonar_tf_wait_s, e.what());
    }
  }
}

void EkfNode::publish()
{
  if (!map_filter_->started() || !odom_filter_->started())
  {
    return;
  }
  double t = map_filter_->latest().stamp_s;
  if (config_.node.publish_rate_hz > 0.0)
  {
    const double now = ros::Time::now().toSec();
    if (now > t && now - t < config_.node.sensor_timeout_s)
    {
      t = now;
    }
  }
  if (t <= last_published_s_)
  {
    return;
  }
  last_published_s_ = t;
  const FilterState map_state = map_filter_->stateAt(t);
  const FilterState odom_state = odom_filter_->stateAt(t);
  odom_pub_.publish(toOdometry(map_state, config_.node.map_frame, config_.node.base_frame, gyro_cov_));
  if (config_.node.publish_tf)
  {
    const Eigen::Isometry3d T_map_base = toIsometry(map_state);
    const Eigen::Isometry3d T_odom_base = toIsometry(odom_state);
    const Eigen::Isometry3d T_map_odom = T_map_base * T_odom_base.inverse();
    ros::Time stamp;
    stamp.fromSec(t);
    std::vector<geometry_msgs::TransformStamped> tfs;
    tfs.push_back(toTransform(T_map_odom, stamp, config_.node.map_frame, config_.node.odom_frame));
    tfs.push_back(toTransform(T_odom_base, stamp, config_.node.odom_frame, config_.node.base_frame));
    tf_broadcaster_.sendTransform(tfs);
  }
}

void EkfNode::publishTimer(const ros::TimerEvent&)
{
  publish();
}

bool EkfNode::resetService(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  map_filter_->reset();
  odom_filter_->reset();
  ++resets_;
  ROS_INFO_NAMED("ardrone_ekf", "reset to the initial pose [%.3f, %.3f, %.3f, %.3f]", config_.ekf.initial_pose[0],
                 config_.ekf.initial_pose[1], config_.ekf.initial_pose[2], config_.ekf.initial_pose[3]);
  return true;
}

bool EkfNode::setPoseService(ardrone_msgs::SetPose::Request& req, ardrone_msgs::SetPose::Response& res)
{
  const auto& p = req.pose;
  if (!p.header.frame_id.empty() && p.header.frame_id != config_.node.map_frame)
  {
    res.success = false;
    res.message = "pose must be in '" + config_.node.map_frame + "', got '" + p.header.frame_id + "'";
    return true;
  }
  const PoseMeasurement m = fromMsg(p);
  const int idx[4] = {0, 1, 2, 5};
  Eigen::Matrix4d cov;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      cov(r, c) = m.cov(idx[r], idx[c]);
    }
  }
  if ((cov.array() == 0.0).all())
  {
    const auto& e = config_.ekf;
    cov.diagonal() << e.initial_sigma_xy_m * e.initial_sigma_xy_m, e.initial_sigma_xy_m * e.initial_sigma_xy_m,
        e.initial_sigma_z_m * e.initial_sigma_z_m, e.initial_sigma_yaw_rad * e.initial_sigma_yaw_rad;
  }
  const double yaw = rpyFromQuaternion(m.orientation)(2);
  const double stamp = p.header.stamp.isZero() ? ros::Time::now().toSec() : m.stamp_s;
  try
  {
    if (m.orientation.norm() < 0.5)
    {
      throw std::invalid_argument("set_pose: orientation is not a unit quaternion");
    }
    map_filter_->setPose(stamp, Eigen::Vector4d(m.position_m.x(), m.position_m.y(), m.position_m.z(), yaw), cov);
  }
  catch (const std::invalid_argument& e)
  {
    res.success = false;
    res.message = e.what();
    ROS_WARN_NAMED("ardrone_ekf", "%s", e.what());
    return true;
  }
  res.success = true;
  res.message = "pose set";
  ROS_INFO_NAMED("ardrone_ekf", "set_pose: [%.3f, %.3f, %.3f, yaw %.3f]", m.position_m.x(), m.position_m.y(),
                 m.position_m.z(), yaw);
  return true;
}

void EkfNode::diagnosticsTimer(const ros::TimerEvent&)
{
  const ros::Time now = ros::Time::now();
  for (InputMonitor* m : {&imu_monitor_, &velocity_monitor_, &sonar_monitor_, &pose_monitor_})
  {
    if (m->last_report.isZero() || now < m->last_report)
    {
      m->last_report = now;
      m->messages_at_last_report = m->messages;
      continue;
    }
    const double dt = (now - m->last_report).toSec();
    if (dt > 0.0)
    {
      m->rate_hz = (m->messages - m->messages_at_last_report) / dt;
      m->last_report = now;
      m->messages_at_last_report = m->messages;
    }
  }
  updater_.force_update();
}

void EkfNode::reportInput(diagnostic_updater::DiagnosticStatusWrapper& stat, const InputMonitor& monitor,
                          const InputStats& stats, double timeout_s, bool expected)
{
  const ros::Time now = ros::Time::now();
  if (!expected)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "not subscribed (localization off)");
  }
  else if (monitor.messages == 0)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no message received yet");
  }
  else if ((now - monitor.last_arrival).toSec() > timeout_s)
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "timed out: no message for %.2f s (timeout %.2f s)",
                  (now - monitor.last_arrival).toSec(), timeout_s);
  }
  else
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "receiving");
  }
  stat.add("rate (Hz)", monitor.rate_hz);
  stat.add("received", stats.received);
  stat.add("missing (seq gaps)", monitor.missing);
  stat.add("applied", stats.applied);
  stat.add("applied late", stats.late);
  stat.add("rejected", stats.rejected);
  stat.add("forced", stats.forced);
  stat.add("invalid", stats.invalid);
  stat.add("too old", stats.too_old);
  stat.add("skipped", stats.skipped);
  stat.add("last problem", stats.last_problem);
}

void EkfNode::reportFilter(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  if (!map_filter_->started())
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "waiting for measurements");
  }
  else
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "running");
  }
  const FilterState& s = map_filter_->latest();
  stat.add("stamp (s)", s.stamp_s);
  stat.add("position sigma xy (m)", std::sqrt(s.P(kPx, kPx) + s.P(kPy, kPy)));
  stat.add("yaw sigma (rad)", std::sqrt(s.P(kYaw, kYaw)));
  stat.add("surface height (m)", s.x(kSurface));
  stat.add("yaw offset (rad)", s.x(kYawOffset));
  stat.add("yaw drift rate (rad/s)", s.x(kYawOffsetRate));
  stat.add("history entries", map_filter_->historySize());
  stat.add("replayed measurements", map_filter_->replayedMeasurements());
  stat.add("time-jump resets", map_filter_->timeJumpResets());
  stat.add("re-anchored on fixes", map_filter_->reanchors());
  stat.add("resets (all)", resets_);
  stat.add("gaps coasted", map_filter_->gaps());
  // The run supervisor's key for work lost before it was done (with frames_dropped / frames_late).
  stat.add("messages_dropped",
           imu_monitor_.missing + velocity_monitor_.missing + sonar_monitor_.missing + pose_monitor_.missing);
}

}  // namespace ardrone_ekf
