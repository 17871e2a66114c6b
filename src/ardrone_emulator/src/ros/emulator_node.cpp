#include "ardrone_emulator/ros/emulator_node.h"

#include <algorithm>
#include <sstream>
#include <utility>

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <nav_msgs/Odometry.h>

#include "ardrone_common/ros/param_reader.h"
#include "ardrone_sim/mounts.h"
#include "ardrone_sim/ros/conversions.h"
#include "ardrone_sim/world.h"

namespace ardrone_emulator
{
namespace
{
constexpr double kDiagnosticsPeriodS = 0.25;
constexpr double kCalibrationTolerancePx = 0.5;

std::string endpointText(const std::optional<ardrone_protocol::Endpoint>& e)
{
  return e ? e->toString() : std::string("none");
}

std::string hex(uint32_t v)
{
  std::ostringstream os;
  os << "0x" << std::hex << v;
  return os.str();
}
}  // namespace

EmulatorConfig readEmulatorConfig(const ros::NodeHandle& pnh)
{
  const YAML::Node root = ardrone_common::namespaceToYaml(pnh);
  std::vector<std::string> unknown;
  EmulatorConfig config = emulatorConfigFromYaml(root, &unknown);
  for (const std::string& key : unknown)
  {
    ROS_WARN_NAMED("params",
                   "ardrone_emulator: unknown parameter %s/%s (ignored; see config/sim.yaml and "
                   "config/emulator.yaml)",
                   pnh.getNamespace().c_str(), key.c_str());
  }
  for (const std::string& what : config.ignored)
  {
    ROS_WARN_NAMED("params", "ardrone_emulator: ignoring %s", what.c_str());
  }
  ardrone_sim::loadCalibrations(&config.sim);
  return config;
}

EmulatorNode::EmulatorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : nh_(nh), pnh_(pnh), config_(readEmulatorConfig(pnh)), updater_(nh, pnh)
{
  const ardrone_sim::NodeParams& p = config_.sim.node;
  const std::string world_file = p.resolve("world_file", p.world_file);
  auto world = std::make_shared<ardrone_sim::World>(ardrone_sim::loadWorld(world_file));
  const ardrone_sim::SensorMounts mounts = ardrone_sim::loadSensorMounts(p.resolve("frames_file", p.frames_file));
  emulator_ = std::make_unique<Emulator>(std::make_unique<ardrone_sim::Simulator>(config_.sim.sim, world, mounts),
                                         config_.emulator);
  checkCalibrations();

  bool use_sim_time = false;
  if (ros::param::get("/use_sim_time", use_sim_time) && use_sim_time)
  {
    ROS_WARN_NAMED("clock",
                   "ardrone_emulator: /use_sim_time is true, but the emulator (like a real drone) runs on the wall "
                   "clock and publishes no /clock: set use_sim_time false");
  }
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth/odometry", 50);
  set_link_service_ = pnh_.advertiseService("set_link", &EmulatorNode::setLinkCallback, this);
  updater_.setHardwareID("ardrone_emulator@" + config_.emulator.bind_ip);
  updater_.add("ardrone_emulator", this, &EmulatorNode::diagnose);
  truth_period_s_ = 1.0 / p.ground_truth_rate_hz;

  emulator_->setStepCallback([this](const ardrone_sim::DroneState& truth) { onStep(truth); });
  emulator_->start();
  last_diag_time_ = ros::WallTime::now();
  diagnostics_timer_ = nh_.createSteadyTimer(ros::WallDuration(kDiagnosticsPeriodS),
                                             [this](const ros::SteadyTimerEvent&) { updater_.force_update(); });
  const bool ardrone1 = config_.sim.sim.sensors.drone_model == 1;
  ROS_INFO_STREAM_NAMED(
      "startup", "ardrone_emulator: AR.Drone "
                     << (ardrone1 ? "1.0" : "2.0") << " in '" << world_file << "' on " << config_.emulator.bind_ip
                     << ": navdata UDP " << emulator_->navdataPort() << ", AT UDP " << emulator_->atPort()
                     << (ardrone1 ? ", video UDP (UVLC) " : ", video TCP ") << emulator_->videoPort()
                     << ", control TCP " << emulator_->controlPort() << "; seed " << config_.sim.sim.seed << ", noise "
                     << (config_.sim.sim.noise.enabled ? "on" : "off") << ", com lost -> "
                     << toString(config_.emulator.com_lost_action));
}

EmulatorNode::~EmulatorNode()
{
  // The drone thread calls onStep(): stop it before the publishers go.
  emulator_->stop();
}

void EmulatorNode::checkCalibrations()
{
  const ardrone_sim::NodeParams& p = config_.sim.node;
  const std::pair<ardrone_sim::CameraId, const std::string*> cams[] = {
      {ardrone_sim::CameraId::kBottom, &config_.emulator.expected_bottom_calibration},
      {ardrone_sim::CameraId::kFront, &config_.emulator.expected_front_calibration}};
  for (const auto& cam : cams)
  {
    const ardrone_sim::CameraSetup& setup =
        cam.first == ardrone_sim::CameraId::kBottom ? config_.sim.sim.bottom_camera : config_.sim.sim.front_camera;
    // A 2.0 streams every camera as its 640x360 picture; a 1.0 sends the camera images themselves
    // (front 320x240, bottom 176x144, the simulator's sizes for drone_model 1).
    const int model = config_.sim.sim.sensors.drone_model;
    const visual_map::CameraIntrinsics camera = ardrone_sim::resolveCamera(cam.first, model, setup).intrinsics();
    const visual_map::CameraIntrinsics stream = model == 1 ? camera : streamIntrinsics(camera);
    ROS_INFO_NAMED("startup", "ardrone_emulator: %s camera streamed as %dx%d, fx %.3f fy %.3f cx %.3f cy %.3f px",
                   toString(cam.first), stream.width_px, stream.height_px, stream.fx, stream.fy, stream.cx, stream.cy);
    if (cam.second->empty())
    {
      continue;
    }
    const std::string path = p.resolve("emulator.expected_calibration", *cam.second);
    std::string problem;
    try
    {
      problem = compareIntrinsics(ardrone_sim::loadCameraCalibration(path), stream, kCalibrationTolerancePx);
    }
    catch (const std::exception& e)
    {
      problem = e.what();
    }
    if (!problem.empty())
    {
      ROS_WARN_NAMED("startup",
                     "ardrone_emulator: the %s calibration given to the driver (%s) does not describe the emulated "
                     "stream: %s. Regenerate it for this sim.yaml (see src/ardrone_sim/README.md)",
                     toString(cam.first), path.c_str(), problem.c_str());
    }
  }
}

void EmulatorNode::onStep(const ardrone_sim::DroneState& truth)
{
  const double t = truth.time_s;
  if (t + 1e-9 < next_truth_s_)
  {
    return;
  }
  next_truth_s_ = std::max(next_truth_s_ + truth_period_s_, t);
  const ros::Time stamp = ros::Time::now();
  truth_pub_.publish(ardrone_sim::toOdometryMsg(truth, stamp));
  if (config_.sim.node.publish_ground_truth_tf)
  {
    tf_broadcaster_.sendTransform(
        ardrone_sim::toTransformMsg(truth.pose(), ardrone_sim::kMapFrame, ardrone_sim::kGroundTruthFrame, stamp));
  }
}

bool EmulatorNode::setLinkCallback(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res)
{
  emulator_->setLinkUp(req.data);
  res.success = true;
  res.message = req.data ? "link up: answering on every port" : "link down: emulated Wi-Fi outage";
  ROS_WARN_THROTTLE_NAMED(0.1, "link", "ardrone_emulator: %s", res.message.c_str());
  return true;
}

void EmulatorNode::run()
{
  ros::spin();
}

void EmulatorNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  const EmulatorStatus s = emulator_->status();
  const ros::WallTime now = ros::WallTime::now();
  const double dt = (now - last_diag_time_).toSec();
  const double navdata_hz = dt > 0.0 ? (s.firmware.navdata_packets - last_diag_packets_) / dt : 0.0;
  const double video_fps = dt > 0.0 ? (s.video_frames_sent - last_diag_frames_) / dt : 0.0;
  last_diag_time_ = now;
  last_diag_packets_ = s.firmware.navdata_packets;
  last_diag_frames_ = s.video_frames_sent;

  if (!s.link_up)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "link down (emulated Wi-Fi outage)");
  }
  else if (!s.navdata_client)
  {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "waiting for a client on the navdata port");
  }
  else
  {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "serving %s, %s", s.navdata_client->toString().c_str(),
                  toString(s.flight_state));
  }
  const ardrone_protocol::PcmdArgs& c = s.last_pcmd;
  stat.add("link", s.link_up ? "up" : "down");
  stat.add("flight state", toString(s.flight_state));
  stat.add("state word", hex(s.state));
  stat.add("navdata mode", s.bootstrap ? "bootstrap" : (s.demo ? "demo" : "full"));
  stat.add("com watchdog", s.com_watchdog);
  stat.add("com lost", s.com_lost);
  stat.add("navdata client", endpointText(s.navdata_client));
  stat.add("AT client", endpointText(s.at_client));
  stat.add("video channel", s.video_channel);
  stat.add("last PCMD sequence", s.last_pcmd_sequence);
  stat.add("last PCMD flag", c.flag);
  stat.addf("last PCMD roll", "%.4f", c.roll);
  stat.addf("last PCMD pitch", "%.4f", c.pitch);
  stat.addf("last PCMD gaz", "%.4f", c.gaz);
  stat.addf("last PCMD yaw", "%.4f", c.yaw);
  stat.addf("navdata rate (Hz)", "%.1f", navdata_hz);
  stat.add("navdata packets", s.firmware.navdata_packets);
  stat.add("navdata triggers", s.firmware.navdata_triggers);
  stat.add("navdata send errors", s.navdata_send_errors);
  stat.add("AT datagrams", s.firmware.at_datagrams);
  stat.add("AT commands", s.firmware.at_commands);
  stat.add("AT malformed datagrams", s.firmware.at_malformed_datagrams);
  stat.add("AT parse errors", s.at_parse_errors);
  stat.add("AT stale commands", s.firmware.at_stale_commands);
  stat.add("AT foreign datagrams", s.firmware.at_foreign_datagrams);
  stat.add("config writes", s.firmware.config_writes);
  stat.add("config applied", s.firmware.config_applied);
  stat.add("config rejected", s.firmware.config_rejected);
  stat.add("last config rejection", s.last_config_rejection);
  stat.add("config dumps sent", s.config_dumps_sent);
  stat.add("com watchdog events", s.firmware.com_watchdog_events);
  stat.add("com lost events", s.firmware.com_lost_events);
  stat.add("takeoffs", s.firmware.takeoffs);
  stat.add("landings", s.firmware.landings);
  stat.add("emergency toggles", s.firmware.emergency_toggles);
  stat.add("video connected", s.video_connected);
  stat.add("video connections", s.video_connections);
  stat.addf("video fps", "%.1f", video_fps);
  stat.add("video frames sent", s.video_frames_sent);
  stat.add("video frames skipped", s.video_frames_skipped);
  stat.add("video IDR frames", s.video_idr_frames);
  stat.add("video bytes sent", s.video_bytes_sent);
  stat.addf("video encode ms (mean)", "%.2f", s.video_encode_ms_mean);
  stat.addf("video encode ms (max)", "%.2f", s.video_encode_ms_max);
  stat.addf("video latency ms (mean)", "%.2f", s.video_latency_ms_mean);
  stat.add("model steps", s.steps);
  stat.add("pacing resets", s.pacing_resets);
  stat.addf("max step lateness (ms)", "%.2f", s.max_lateness_s * 1000.0);
}

}  // namespace ardrone_emulator
