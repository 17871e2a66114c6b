#include "ardrone_sim/ros/sim_node.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

#include <rosgraph_msgs/Clock.h>

#include "ardrone_sim/mounts.h"
#include "ardrone_sim/ros/conversions.h"
#include "ardrone_sim/ros/param_reader.h"

namespace ardrone_sim
{
namespace
{
constexpr double kEps = 1e-9;

const char* eventName(int event)
{
  switch (event)
  {
    case 0:
      return "takeoff";
    case 1:
      return "land";
    default:
      return "reset (emergency toggle)";
  }
}
}  // namespace

SimNode::SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh), config_(readSimConfig(pnh)), image_transport_(nh)
{
  const NodeParams& p = config_.node;
  const std::string world_file = p.resolve("world_file", p.world_file);
  const std::string frames_file = p.resolve("frames_file", p.frames_file);
  auto world = std::make_shared<World>(loadWorld(world_file));
  const SensorMounts mounts = loadSensorMounts(frames_file);
  sim_ = std::make_unique<Simulator>(config_.sim, world, mounts);

  bool use_sim_time = false;
  if (!ros::param::get("/use_sim_time", use_sim_time) || !use_sim_time)
  {
    ROS_WARN_NAMED("clock", "ardrone_sim: /use_sim_time is not true; other nodes will not follow the simulated clock");
  }

  // Outgoing queues hold seconds of data: faster than real time (speed 4: 800 navdata messages a
  // second) a subscriber starved of CPU for a moment (the EKF, rosbag record) must catch up, not
  // lose messages. Subscribers count what is lost anyway from header.seq.
  constexpr std::uint32_t kFastQueue = 2000;  // 200 Hz topics
  constexpr std::uint32_t kSlowQueue = 200;   // sonar
  constexpr std::uint32_t kImageQueue = 30;   // camera frames
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  navdata_pub_ = nh_.advertise<ardrone_msgs::Navdata>("ardrone/navdata", kFastQueue);
  imu_pub_ = nh_.advertise<sensor_msgs::Imu>("ardrone/imu", kFastQueue);
  velocity_pub_ = nh_.advertise<geometry_msgs::TwistWithCovarianceStamped>("ardrone/velocity", kFastQueue);
  sonar_pub_ = nh_.advertise<sensor_msgs::Range>("ardrone/sonar", kSlowQueue);
  if (config_.sim.sensors.drone_model == 2)
  {
    mag_pub_ = nh_.advertise<sensor_msgs::MagneticField>("ardrone/mag", kFastQueue);
  }
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth/odometry", kFastQueue);
  bottom_pub_ = image_transport_.advertiseCamera("ardrone/bottom/image_raw", kImageQueue);
  front_pub_ = image_transport_.advertiseCamera("ardrone/front/image_raw", kImageQueue);

  subscribers_.push_back(nh_.subscribe("cmd_vel", 10, &SimNode::cmdVelCallback, this));
  subscribers_.push_back(nh_.subscribe<std_msgs::Empty>(
      "ardrone/takeoff", 5, [this](const std_msgs::Empty::ConstPtr&) { eventCallback(Event::kTakeoff); }));
  subscribers_.push_back(nh_.subscribe<std_msgs::Empty>(
      "ardrone/land", 5, [this](const std_msgs::Empty::ConstPtr&) { eventCallback(Event::kLand); }));
  subscribers_.push_back(nh_.subscribe<std_msgs::Empty>(
      "ardrone/reset", 5, [this](const std_msgs::Empty::ConstPtr&) { eventCallback(Event::kReset); }));
  services_.push_back(nh_.advertiseService("ardrone/togglecam", &SimNode::toggleCamCallback, this));
  services_.push_back(nh_.advertiseService("ardrone/setcamchannel", &SimNode::setCamChannelCallback, this));
  services_.push_back(nh_.advertiseService("ardrone/flattrim", &SimNode::flatTrimCallback, this));
  publishStaticTransforms();
  if (p.lockstep)
  {
    setupLockstep();
  }
  updater_.setHardwareID("ardrone_sim");
  updater_.add("ardrone_sim: simulation", this, &SimNode::reportSimulation);

  ROS_INFO_STREAM_NAMED("startup", "ardrone_sim: AR.Drone "
                                       << config_.sim.sensors.drone_model << " in '" << world_file << "' ("
                                       << world->floor.canvas.width_px << "x" << world->floor.canvas.height_px
                                       << " px floor, " << world->obstacles.size() << " boxes), seed "
                                       << config_.sim.seed << ", speed " << p.speed << ", noise "
                                       << (config_.sim.noise.enabled ? "on" : "off") << ", video channel "
                                       << sim_->videoChannel() << (p.lockstep ? ", lockstep" : ""));
}

void SimNode::setupLockstep()
{
  std::istringstream topics(config_.node.lockstep_topics);
  std::string topic;
  std::vector<std::string> names;
  while (topics >> topic)
  {
    names.push_back(topic);
  }
  if (names.empty())
  {
    ROS_WARN_NAMED("lockstep", "ardrone_sim: lockstep on but lockstep/topics is empty: nothing to wait for");
  }
  acks_.resize(names.size());
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    acks_[i].topic = names[i];
    ros::SubscribeOptions ops;
    ops.template initByFullCallbackType<const ros::MessageEvent<StampOnly const>&>(
        names[i], 50, [this, i](const ros::MessageEvent<StampOnly const>& event) { ackCallback(i, event); });
    ops.transport_hints = ros::TransportHints().tcpNoDelay();
    acks_[i].subscriber = nh_.subscribe(ops);
  }
  ROS_INFO_STREAM_NAMED("lockstep", "ardrone_sim: lockstep: after each bottom frame, sim time waits (at most "
                                        << config_.node.lockstep_timeout_s << " s wall) for "
                                        << config_.node.lockstep_topics);
}

void SimNode::ackCallback(std::size_t index, const ros::MessageEvent<StampOnly const>& event)
{
  std::lock_guard<std::mutex> lock(ack_mutex_);
  AckTopic& a = acks_[index];
  if (!a.checked)
  {
    // The first message tells the type: only messages starting with a std_msgs/Header ack a frame.
    a.checked = true;
    const ros::M_string& header = event.getConnectionHeader();
    const auto type_it = header.find("type");
    const auto def_it = header.find("message_definition");
    const std::string type = type_it == header.end() ? std::string() : type_it->second;
    std::string first;
    if (def_it != header.end())
    {
      std::istringstream lines(def_it->second);
      std::string line;
      while (std::getline(lines, line))
      {
        const std::size_t start = line.find_first_not_of(" \t");
        // The first field: not a comment, not a constant (constants are not serialized).
        if (start != std::string::npos && line[start] != '#' && line.find('=') == std::string::npos)
        {
          first = line.substr(start);
          break;
        }
      }
    }
    a.usable = type == "std_msgs/Header" || first.rfind("Header ", 0) == 0 || first.rfind("std_msgs/Header ", 0) == 0;
    if (!a.usable)
    {
      ROS_ERROR_NAMED("lockstep",
                      "ardrone_sim: lockstep topic %s is a %s, which does not start with a std_msgs/Header: "
                      "ignored",
                      a.topic.c_str(), type.c_str());
    }
  }
  const StampOnly& m = *event.getConstMessage();
  if (!a.usable || !m.complete)
  {
    return;
  }
  if (m.stamp > a.last_stamp)
  {
    a.last_stamp = m.stamp;
  }
  ack_cv_.notify_all();
}

bool SimNode::waitForPipeline(const ros::Time& stamp)
{
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline = start + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(config_.node.lockstep_timeout_s));
  std::unique_lock<std::mutex> lock(ack_mutex_);
  // A topic is waited for once it has a publisher and has acknowledged a frame: frames published
  // before a node is up are not its to finish.
  auto behind = [&]()
  {
    std::string names;
    for (const AckTopic& a : acks_)
    {
      if (a.usable && !a.last_stamp.isZero() && a.last_stamp < stamp && a.subscriber.getNumPublishers() > 0)
      {
        names += (names.empty() ? "" : ", ") + a.topic;
      }
    }
    return names;
  };
  std::string waiting = behind();
  bool on_time = true;
  while (!waiting.empty() && ros::ok())
  {
    const Clock::time_point now = Clock::now();
    if (now >= deadline)
    {
      on_time = false;
      break;
    }
    // Woken by every ack; the periodic wake-up notices publishers that went away.
    ack_cv_.wait_until(lock, std::min(deadline, now + std::chrono::milliseconds(50)));
    waiting = behind();
  }
  const double waited = std::chrono::duration<double>(Clock::now() - start).count();
  ++lockstep_frames_;
  lockstep_wait_s_ += waited;
  lockstep_wait_max_s_ = std::max(lockstep_wait_max_s_, waited);
  if (!on_time)
  {
    ++lockstep_late_;
    ROS_WARN_THROTTLE_NAMED(5.0, "lockstep",
                            "ardrone_sim: lockstep: frame %.3f not done after %.2f s wall (%s behind): counted late, "
                            "going on (%lu late so far)",
                            stamp.toSec(), config_.node.lockstep_timeout_s, waiting.c_str(),
                            static_cast<unsigned long>(lockstep_late_));  // NOLINT
  }
  return on_time;
}

void SimNode::publishStaticTransforms()
{
  const SensorMounts& m = sim_->mounts();
  const ros::Time stamp(0.0);
  std::vector<geometry_msgs::TransformStamped> tfs = {
      toTransformMsg(m.T_base_bottom_camera, kBaseFrame, kBottomCameraFrame, stamp),
      toTransformMsg(m.T_base_front_camera, kBaseFrame, kFrontCameraFrame, stamp),
      toTransformMsg(m.T_base_sonar, kBaseFrame, kSonarFrame, stamp),
  };
  static_broadcaster_.sendTransform(tfs);
}

void SimNode::cmdVelCallback(const geometry_msgs::Twist::ConstPtr& msg)
{
  const TwistConversion c = fromTwistMsg(*msg);
  if (c.non_finite)
  {
    ROS_WARN_THROTTLE_NAMED(1.0, "cmd_vel", "ardrone_sim: cmd_vel with a NaN or infinite component refused: hover");
  }
  else if (c.clamped)
  {
    ROS_WARN_THROTTLE_NAMED(1.0, "cmd_vel", "ardrone_sim: cmd_vel component outside [-1, 1] clamped");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++commands_;
  commands_refused_ += c.non_finite ? 1 : 0;
  commands_clamped_ += !c.non_finite && c.clamped ? 1 : 0;
  sim_->setCommand(c.command);
  have_command_ = true;
  last_command_time_s_ = sim_->time();
  if (command_timed_out_)
  {
    ROS_INFO_THROTTLE_NAMED(1.0, "cmd_vel", "ardrone_sim: cmd_vel resumed");
    command_timed_out_ = false;
  }
}

void SimNode::eventCallback(Event event)
{
  std::lock_guard<std::mutex> lock(mutex_);
  events_.push_back(event);
}

bool SimNode::toggleCamCallback(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  std::lock_guard<std::mutex> lock(mutex_);
  sim_->toggleCamera();
  ROS_INFO_THROTTLE_NAMED(0.5, "video", "ardrone_sim: video channel %d", sim_->videoChannel());
  return true;
}

bool SimNode::setCamChannelCallback(ardrone_msgs::CamSelect::Request& req, ardrone_msgs::CamSelect::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex_);
  sim_->setVideoChannel(req.channel);
  ROS_INFO_THROTTLE_NAMED(0.5, "video", "ardrone_sim: video channel %d (requested %d)", sim_->videoChannel(),
                          req.channel);
  res.result = true;
  return true;
}

bool SimNode::flatTrimCallback(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (sim_->flatTrim())
  {
    ROS_INFO_THROTTLE_NAMED(0.5, "control", "ardrone_sim: flat trim done");
  }
  else
  {
    ROS_WARN_THROTTLE_NAMED(0.5, "control", "ardrone_sim: flat trim ignored: the drone is not on the ground");
  }
  return true;
}

void SimNode::stepOnce()
{
  SensorSample sample;
  DroneState truth;
  std::vector<CameraFrame> frames;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (Event e : events_)
    {
      bool accepted = false;
      switch (e)
      {
        case Event::kTakeoff:
          accepted = sim_->takeoff();
          break;
        case Event::kLand:
          accepted = sim_->land();
          break;
        case Event::kReset:
          accepted = sim_->toggleEmergency();
          break;
      }
      ROS_INFO_NAMED("control", "ardrone_sim: %s %s (now %s)", eventName(static_cast<int>(e)),
                     accepted ? "accepted" : "ignored", toString(sim_->truth().flight_state));
    }
    events_.clear();
    const double timeout = config_.node.cmd_vel_timeout_s;
    if (timeout > 0.0 && have_command_ && !command_timed_out_ && sim_->time() - last_command_time_s_ > timeout)
    {
      sim_->setCommand(PilotCommand());
      command_timed_out_ = true;
      ++command_timeouts_;
      ROS_WARN_NAMED("cmd_vel", "ardrone_sim: no cmd_vel for %.2f s: hover", timeout);
    }
    sim_->step();
    sample = sim_->sensors();
    truth = sim_->truth();
    frames = sim_->takeFrames();
    frames_published_ += frames.size();
  }

  const double t = truth.time_s;
  const ros::Time stamp = toRosTime(t);
  rosgraph_msgs::Clock clock;
  clock.clock = stamp;
  clock_pub_.publish(clock);

  const NoiseParams& noise = config_.sim.noise;
  if (t + kEps >= next_navdata_s_)
  {
    next_navdata_s_ = std::max(next_navdata_s_ + 1.0 / config_.node.navdata_rate_hz, t);
    navdata_pub_.publish(toNavdataMsg(sample, stamp));
    imu_pub_.publish(toImuMsg(sample, stamp, noise));
    velocity_pub_.publish(toVelocityMsg(sample, stamp, noise));
    if (sample.has_magnetometer && mag_pub_)
    {
      mag_pub_.publish(toMagneticFieldMsg(sample, stamp, noise));
    }
  }
  if (sample.sonar_updated)
  {
    sonar_pub_.publish(toRangeMsg(sample, toRosTime(sample.sonar_time_s), config_.sim.sensors.sonar));
  }
  if (t + kEps >= next_truth_s_)
  {
    next_truth_s_ = std::max(next_truth_s_ + 1.0 / config_.node.ground_truth_rate_hz, t);
    truth_pub_.publish(toOdometryMsg(truth, stamp));
    if (config_.node.publish_ground_truth_tf)
    {
      tf_broadcaster_.sendTransform(toTransformMsg(truth.pose(), kMapFrame, kGroundTruthFrame, stamp));
    }
  }
  for (const CameraFrame& f : frames)
  {
    const bool bottom = f.camera == CameraId::kBottom;
    const char* frame_id = bottom ? kBottomCameraFrame : kFrontCameraFrame;
    sensor_msgs::ImagePtr image = toImageMsg(f, frame_id);
    sensor_msgs::CameraInfoPtr info = toCameraInfoMsg(sim_->camera(f.camera), image->header.stamp, frame_id);
    (bottom ? bottom_pub_ : front_pub_).publish(image, info);
    if (bottom && config_.node.lockstep)
    {
      frame_pending_ = true;
      pending_frame_stamp_ = std::max(pending_frame_stamp_, image->header.stamp);
    }
  }
  updater_.update();
}

void SimNode::reportSimulation(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const double sim_s = sim_->time();
  const double wall_s = ros::WallTime::now().toSec();
  const double requested = config_.node.speed;
  double factor = std::nan("");
  if (report_sim_s_ >= 0.0 && wall_s > report_wall_s_)
  {
    factor = (sim_s - report_sim_s_) / (wall_s - report_wall_s_);
  }
  report_sim_s_ = sim_s;
  report_wall_s_ = wall_s;
  const FlightState flight_state = sim_->truth().flight_state;
  const double battery_percent = sim_->sensors().battery_percent;
  if (flight_state == FlightState::kEmergency)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "emergency: motors cut (publish ardrone/reset to clear)");
  }
  else if (battery_percent <= config_.sim.motion.battery_low_percent)
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "battery low: %.0f %%", battery_percent);
  }
  else if (requested > 0.0 && std::isfinite(factor) && factor < 0.8 * requested)
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "running at %.2fx real time, %.2fx requested", factor,
                  requested);
  }
  else
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%s", toString(flight_state));
  }
  stat.add("sim time (s)", sim_s);
  stat.add("requested speed (x real time, 0 = as fast as possible)", requested);
  stat.add("real-time factor", factor);
  stat.add("flight state", toString(flight_state));
  stat.add("altitude (m)", sim_->truth().position_m.z());
  stat.add("battery (%)", battery_percent);
  stat.add("camera frames published", frames_published_);
  stat.add("cmd_vel received", commands_);
  stat.add("cmd_vel refused (NaN/inf)", commands_refused_);
  stat.add("cmd_vel clamped", commands_clamped_);
  stat.add("cmd_vel timeouts (hover)", command_timeouts_);
  stat.add("lockstep", config_.node.lockstep);
  if (config_.node.lockstep)
  {
    std::lock_guard<std::mutex> ack_lock(ack_mutex_);
    stat.add("lockstep frames waited for", lockstep_frames_);
    stat.add("lockstep mean wait (wall ms)", lockstep_frames_ ? 1e3 * lockstep_wait_s_ / lockstep_frames_ : 0.0);
    stat.add("lockstep max wait (wall ms)", 1e3 * lockstep_wait_max_s_);
    // The pipeline's common keys (ardrone_tools' run_supervisor puts them in run_summary.json):
    // frames the pipeline did not finish within lockstep/timeout_s.
    stat.add("frames_late", lockstep_late_);
  }
}

void SimNode::run()
{
  ros::AsyncSpinner spinner(2);
  spinner.start();
  using Clock = std::chrono::steady_clock;
  const double speed = config_.node.speed;
  Clock::time_point wall_ref = Clock::now();
  double sim_ref = sim_->time();
  while (ros::ok())
  {
    stepOnce();
    if (frame_pending_)
    {
      // Lockstep: sim time stands still until the pipeline has finished the frame; the pacing
      // then restarts from here (no burst to make up for the pause).
      frame_pending_ = false;
      waitForPipeline(pending_frame_stamp_);
      wall_ref = Clock::now();
      sim_ref = sim_->time();
    }
    if (speed <= 0.0)
    {
      continue;
    }
    const double sim_now = sim_->time();
    const Clock::time_point target = wall_ref + std::chrono::duration_cast<Clock::duration>(
                                                    std::chrono::duration<double>((sim_now - sim_ref) / speed));
    const Clock::time_point now = Clock::now();
    if (target > now)
    {
      std::this_thread::sleep_until(target);
    }
    else if (now - target > std::chrono::milliseconds(500))
    {
      // Too far behind to catch up smoothly: restart the pacing instead of bursting.
      ROS_WARN_THROTTLE_NAMED(10.0, "clock", "ardrone_sim: cannot keep up with speed %.2f; running slower", speed);
      wall_ref = now;
      sim_ref = sim_now;
    }
  }
  spinner.stop();
}

}  // namespace ardrone_sim
