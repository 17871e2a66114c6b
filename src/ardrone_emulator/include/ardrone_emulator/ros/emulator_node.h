#ifndef ARDRONE_EMULATOR_ROS_EMULATOR_NODE_H
#define ARDRONE_EMULATOR_ROS_EMULATOR_NODE_H

#include <memory>
#include <string>
#include <vector>

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <tf2_ros/transform_broadcaster.h>

#include "ardrone_emulator/emulator.h"
#include "ardrone_emulator/emulator_params.h"

namespace ardrone_emulator
{
// Reads ardrone_emulator_node's private parameters (config/sim.yaml's layout plus the `emulator:`
// section of config/emulator.yaml) and the calibration files they name. Throws
// std::invalid_argument naming the key; warns (named logger "params") about unknown keys and
// about sim.yaml keys the emulator cannot honour.
EmulatorConfig readEmulatorConfig(const ros::NodeHandle& pnh);

// ardrone_emulator_node: a fake AR.Drone 2.0 on the network (Emulator) for the real
// ardrone_driver_node, with ground truth for the experiments. It publishes only what a real drone
// cannot: /ground_truth/odometry (map -> base_link, stamped ros::Time::now(): wall time) and tf
// map -> ground_truth at ground_truth_rate_hz, and /diagnostics ("ardrone_emulator": link,
// clients, state word, last PCMD on the wire, counters, video figures). The driver's topics come
// from the driver, after the protocol. Service ~set_link (std_srvs/SetBool): false emulates a
// Wi-Fi outage (the drone stops hearing and answering on every port, keeps flying, its watchdogs
// run: com watchdog -> hover, general:com_watchdog later -> COM_LOST and land); true ends it.
class EmulatorNode
{
public:
  // Reads the parameters, builds the simulator and binds the ports; throws std::exception naming
  // the problem (the main logs it as FATAL and exits non-zero).
  EmulatorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~EmulatorNode();

  // Runs until ROS shuts down.
  void run();

private:
  void onStep(const ardrone_sim::DroneState& truth);
  bool setLinkCallback(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void checkCalibrations();

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  EmulatorConfig config_;
  std::unique_ptr<Emulator> emulator_;
  ros::Publisher truth_pub_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::ServiceServer set_link_service_;
  diagnostic_updater::Updater updater_;
  ros::SteadyTimer diagnostics_timer_;
  double truth_period_s_ = 0.005;
  double next_truth_s_ = 0.0;  // simulated time of the next ground-truth message
  uint64_t last_diag_packets_ = 0;
  uint64_t last_diag_frames_ = 0;
  ros::WallTime last_diag_time_;
};

}  // namespace ardrone_emulator

#endif  // ARDRONE_EMULATOR_ROS_EMULATOR_NODE_H
