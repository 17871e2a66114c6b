#include "ardrone_autopilot/ros/autopilot_node.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include "ardrone_autopilot/ros/conversions.h"
#include "ardrone_autopilot/ros/param_reader.h"

namespace ardrone_autopilot
{
namespace
{
constexpr char kLogger[] = "autopilot";
}

AutopilotNode::AutopilotNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh), diagnostics_(nh, private_nh)
{
  std::vector<std::string> unknown;
  config_ = readConfig(private_nh_, &unknown);
  for (const std::string& key : unknown)
  {
    ROS_WARN_NAMED(kLogger, "unknown parameter %s is ignored", key.c_str());
  }

  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  takeoff_pub_ = nh_.advertise<std_msgs::Empty>("ardrone/takeoff", 1);
  land_pub_ = nh_.advertise<std_msgs::Empty>("ardrone/land", 1);
  status_pub_ = private_nh_.advertise<std_msgs::String>("status", 10, true);
  done_pub_ = private_nh_.advertise<std_msgs::Bool>("done", 1, true);
  path_pub_ = private_nh_.advertise<nav_msgs::Path>("path", 1, true);
  target_pub_ = private_nh_.advertise<geometry_msgs::PointStamped>("target", 10);

  diagnostics_.setHardwareID("autopilot");
  diagnostics_.add("pose source", this, &AutopilotNode::diagnosePose);

  try
  {
    plan_ = loadFlightPlan(config_.flight_file);
    checkFlightPlan(plan_, config_.limits);
    if (plan_.isManeuver())
    {
      player_ = std::make_unique<ManeuverPlayer>(plan_.maneuver);
      if (config_.rounds != 1)
      {
        ROS_WARN_NAMED(kLogger, "rounds = %d ignored: flight '%s' is a maneuver script, played once", config_.rounds,
                       plan_.name.c_str());
      }
      ROS_INFO_NAMED(kLogger, "flight '%s': maneuver script of %zu steps, %.1f s", plan_.name.c_str(),
                     plan_.maneuver.size(), player_->durationS());
    }
    else
    {
      follower_ =
          std::make_unique<WaypointFollower>(config_.follower, config_.controller, plan_.expandRounds(config_.rounds));
      ROS_INFO_NAMED(kLogger, "flight '%s': %zu waypoints x %d rounds (%.1f m per round), pose from %s (%s)",
                     plan_.name.c_str(), plan_.waypoints.size(), config_.rounds, plan_.roundLength2dM(),
                     config_.poseTopic().c_str(), config_.pose_source.c_str());
      publishPath();
    }
  }
  catch (const std::exception& e)
  {
    refuse(e.what());
  }

  pose_sub_ = nh_.subscribe(config_.poseTopic(), 20, &AutopilotNode::onPose, this);
  if (config_.use_navdata)
  {
    navdata_sub_ = nh_.subscribe("ardrone/navdata", 20, &AutopilotNode::onNavdata, this);
  }
  if (config_.wait_for_start)
  {
    start_sub_ = private_nh_.subscribe("start", 1, &AutopilotNode::onStart, this);
  }
  timer_ = nh_.createTimer(ros::Duration(1.0 / config_.rate_hz), &AutopilotNode::onTimer, this);
  if (!refused_)
  {
    publishStatus(config_.wait_for_start ? "waiting for ~start" : "waiting to start", true);
  }
}

void AutopilotNode::onPose(const nav_msgs::Odometry::ConstPtr& msg)
{
  const double now = ros::Time::now().toSec();
  if (msg->header.frame_id != "map")
  {
    ROS_WARN_ONCE_NAMED(kLogger, "pose source %s is in frame '%s', expected 'map'; using it as map",
                        config_.poseTopic().c_str(), msg->header.frame_id.c_str());
  }
  DroneState state;
  std::string why;
  if (!fromOdometry(*msg, &state, &why))
  {
    ROS_WARN_THROTTLE_NAMED(5.0, kLogger, "dropping pose from %s: %s", config_.poseTopic().c_str(), why.c_str());
    return;
  }
  if (follower_ && !follower_->addPose(state, now, &why))
  {
    ROS_WARN_THROTTLE_NAMED(5.0, kLogger, "dropping pose from %s: %s", config_.poseTopic().c_str(), why.c_str());
    return;
  }
  last_pose_ = state;
  has_pose_ = true;
  last_pose_received_s_ = now;
}

void AutopilotNode::onNavdata(const ardrone_msgs::Navdata::ConstPtr& msg)
{
  reported_ = fromNavdata(*msg);
  has_navdata_ = true;
  if (follower_)
  {
    follower_->setReportedState(reported_);
  }
}

void AutopilotNode::onStart(const std_msgs::Empty::ConstPtr&)
{
  if (!start_requested_)
  {
    ROS_INFO_NAMED(kLogger, "start requested");
  }
  start_requested_ = true;
}

void AutopilotNode::onTimer(const ros::TimerEvent&)
{
  const double now = ros::Time::now().toSec();
  diagnostics_.update();
  if (refused_ || finished_)
  {
    return;
  }
  if (first_tick_s_ < 0.0)
  {
    first_tick_s_ = now;
  }
  if (!started_)
  {
    const bool pose_ok = has_pose_ && now - last_pose_received_s_ <= config_.follower.pose_timeout_s;
    const bool go = config_.wait_for_start ? start_requested_ : now - first_tick_s_ >= config_.start_delay_s;
    if (!go)
    {
      return;
    }
    if (follower_ && !pose_ok)
    {
      ROS_WARN_THROTTLE_NAMED(5.0, kLogger, "not taking off: no recent pose on %s", config_.poseTopic().c_str());
      publishStatus("waiting for pose on " + config_.poseTopic(), false);
      return;
    }
    started_ = true;
    flight_start_s_ = now;
    ROS_INFO_NAMED(kLogger, "starting flight '%s'", plan_.name.c_str());
    if (player_)
    {
      player_->start(now);
    }
    else
    {
      follower_->start(now);
    }
  }
  if (player_)
  {
    tickManeuver(now);
  }
  else
  {
    tickWaypoints(now);
  }
}

void AutopilotNode::tickWaypoints(double now_s)
{
  const FollowerOutput out = follower_->update(now_s);
  sendAction(out.action);
  if (out.send_command)
  {
    cmd_pub_.publish(toTwist(out.command));
  }
  const FollowerState state = follower_->state();
  if (state == FollowerState::kPoseLost)
  {
    ROS_WARN_THROTTLE_NAMED(2.0, kLogger, "pose source %s silent for %.1f s: hovering, landing after %.1f s",
                            config_.poseTopic().c_str(), now_s - last_pose_received_s_,
                            config_.follower.pose_loss_land_s);
  }
  if (state != last_state_)
  {
    ROS_INFO_NAMED(kLogger, "%s -> %s", toString(last_state_), toString(state));
    last_state_ = state;
  }
  if (state != FollowerState::kDone && state != FollowerState::kIdle)
  {
    const Waypoint& w = follower_->path()[follower_->targetIndex()];
    geometry_msgs::PointStamped target;
    target.header.stamp = ros::Time(now_s);
    target.header.frame_id = "map";
    target.point.x = w.x_m;
    target.point.y = w.y_m;
    target.point.z = w.z_m;
    target_pub_.publish(target);
  }
  publishStatus(follower_->statusText(now_s), false);
  if (follower_->done())
  {
    const std::vector<double>& closest = follower_->closestApproachM();
    size_t worst = 0;
    for (size_t i = 1; i < closest.size(); ++i)
    {
      worst = closest[i] > closest[worst] ? i : worst;
    }
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "flight '" << plan_.name << "' " << config_.rounds << " round(s), "
      << follower_->path().size() << " waypoints in " << now_s - flight_start_s_ << " s; worst closest approach "
      << closest[worst] << " m (waypoint " << worst + 1;
    if (!follower_->path()[worst].name.empty())
    {
      s << " " << follower_->path()[worst].name;
    }
    s << ")";
    if (!follower_->succeeded())
    {
      s << "; " << follower_->failure();
    }
    finish(follower_->succeeded(), s.str());
  }
}

void AutopilotNode::tickManeuver(double now_s)
{
  const PlayerOutput out = player_->update(now_s);
  for (DroneAction a : out.actions)
  {
    sendAction(a);
  }
  const bool pose_fresh = has_pose_ && now_s - last_pose_received_s_ <= config_.follower.pose_timeout_s;
  const FlightLimits& lim = config_.limits;
  if (maneuver_failure_.empty() && pose_fresh && maneuver_land_s_ < 0.0 &&
      (last_pose_.p_map_m.x() < lim.x_min_m || last_pose_.p_map_m.x() > lim.x_max_m ||
       last_pose_.p_map_m.y() < lim.y_min_m || last_pose_.p_map_m.y() > lim.y_max_m ||
       last_pose_.p_map_m.z() > lim.z_max_m))
  {
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << "left the geofence at (" << last_pose_.p_map_m.x() << ", "
      << last_pose_.p_map_m.y() << ", " << last_pose_.p_map_m.z() << ") m: landing";
    maneuver_failure_ = s.str();
    ROS_ERROR_NAMED(kLogger, "maneuver '%s' %s", plan_.name.c_str(), maneuver_failure_.c_str());
    sendAction(DroneAction::kLand);
    maneuver_land_s_ = now_s;
  }
  if (out.finished && maneuver_land_s_ < 0.0)
  {
    maneuver_land_s_ = now_s;
  }
  cmd_pub_.publish(toTwist(maneuver_land_s_ >= 0.0 ? DriveCommand::hoverCommand() : out.command));

  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << "maneuver t = " << now_s - flight_start_s_ << " s, step "
    << player_->currentStep() + 1 << "/" << player_->steps().size();
  if (player_->currentStep() >= 0)
  {
    s << " (" << toString(player_->steps()[player_->currentStep()].action) << ")";
  }
  if (maneuver_land_s_ >= 0.0)
  {
    s << ", landing";
  }
  publishStatus(s.str(), false);

  if (maneuver_land_s_ >= 0.0)
  {
    const bool landed = (has_navdata_ && reported_ == ReportedFlightState::kLanded) ||
                        (pose_fresh && last_pose_.p_map_m.z() < config_.follower.landed_altitude_m);
    if ((landed && now_s > maneuver_land_s_) || now_s - maneuver_land_s_ > config_.follower.landing_timeout_s)
    {
      std::ostringstream summary;
      summary << std::fixed << std::setprecision(3) << "maneuver '" << plan_.name << "' played, "
              << player_->steps().size() << " steps in " << now_s - flight_start_s_ << " s";
      if (!maneuver_failure_.empty())
      {
        summary << "; " << maneuver_failure_;
      }
      finish(maneuver_failure_.empty(), summary.str());
    }
  }
}

void AutopilotNode::sendAction(DroneAction action)
{
  if (action == DroneAction::kTakeoff)
  {
    ROS_INFO_NAMED(kLogger, "take-off");
    takeoff_pub_.publish(std_msgs::Empty());
  }
  else if (action == DroneAction::kLand)
  {
    ROS_INFO_NAMED(kLogger, "land");
    land_pub_.publish(std_msgs::Empty());
  }
}

void AutopilotNode::publishStatus(const std::string& text, bool force)
{
  const double now = ros::Time::now().toSec();
  if (!force && text == last_status_)
  {
    return;
  }
  // Throttle routine updates to 2 Hz of ROS time; state changes and forced messages go at once.
  const std::string head = text.substr(0, text.find(' '));
  const std::string last_head = last_status_.substr(0, last_status_.find(' '));
  if (!force && head == last_head && last_status_s_ >= 0.0 && now - last_status_s_ < 0.5)
  {
    return;
  }
  std_msgs::String msg;
  msg.data = text;
  status_pub_.publish(msg);
  last_status_ = text;
  last_status_s_ = now;
}

void AutopilotNode::finish(bool success, const std::string& summary)
{
  finished_ = true;
  if (success)
  {
    ROS_INFO_NAMED(kLogger, "done: %s", summary.c_str());
  }
  else
  {
    ROS_ERROR_NAMED(kLogger, "failed: %s", summary.c_str());
  }
  publishStatus((success ? "done: " : "failed: ") + summary, true);
  std_msgs::Bool done;
  done.data = success;
  done_pub_.publish(done);
}

void AutopilotNode::refuse(const std::string& why)
{
  refused_ = true;
  ROS_ERROR_NAMED(kLogger, "flight refused before take-off: %s", why.c_str());
  publishStatus("refused: " + why, true);
  std_msgs::Bool done;
  done.data = false;
  done_pub_.publish(done);
}

void AutopilotNode::publishPath()
{
  nav_msgs::Path path;
  path.header.frame_id = "map";
  path.header.stamp = ros::Time::now();
  for (const Waypoint& w : plan_.expandRounds(1))
  {
    geometry_msgs::PoseStamped p;
    p.header = path.header;
    p.pose.position.x = w.x_m;
    p.pose.position.y = w.y_m;
    p.pose.position.z = w.z_m;
    p.pose.orientation.z = std::sin(w.yaw_rad / 2.0);
    p.pose.orientation.w = std::cos(w.yaw_rad / 2.0);
    path.poses.push_back(p);
  }
  path_pub_.publish(path);
}

void AutopilotNode::diagnosePose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  const double now = ros::Time::now().toSec();
  status.add("topic", config_.poseTopic());
  status.add("pose_source", config_.pose_source);
  if (last_pose_received_s_ < 0.0)
  {
    status.summary(player_ ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::WARN,
                   "no pose received yet");
    return;
  }
  const double age = now - last_pose_received_s_;
  status.add("age_s", age);
  if (age > config_.follower.pose_timeout_s)
  {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "pose source silent for %.1f s", age);
  }
  else
  {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "pose fresh");
  }
}

}  // namespace ardrone_autopilot
