#ifndef ARDRONE_SIM_SIM_CONFIG_H
#define ARDRONE_SIM_SIM_CONFIG_H

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "ardrone_sim/simulator.h"

namespace ardrone_common
{
class ParamSchema;
}

namespace ardrone_sim
{
// The node's own parameters (files, pacing, publishing), ROS-free so that the shipped YAML can be
// validated without a master.
struct NodeParams
{
  std::string world_file;               // required; relative paths resolve against config_dir
  std::string frames_file;              // required (config/frames.yaml)
  std::string config_dir;               // directory for relative paths (the launch file sets it)
  std::string bottom_calibration_file;  // optional camera_info YAML replacing the model's camera
  std::string front_calibration_file;
  double speed = 1.0;              // sim seconds per wall second; <= 0: as fast as possible
  double navdata_rate_hz = 200.0;  // navdata, imu, velocity, mag
  double ground_truth_rate_hz = 200.0;
  bool publish_ground_truth_tf = true;  // tf map -> ground_truth
  double cmd_vel_timeout_s = 0.5;       // no cmd_vel for this long -> hover (0: never)
  // Lockstep: after publishing a bottom camera frame, sim time stands still until every topic of
  // lockstep_topics that has a publisher carried a header stamp at or after that frame's stamp
  // (the frame is done), or until lockstep_timeout_s of wall time (the frame is counted late).
  bool lockstep = false;
  std::string lockstep_topics = "visual_map/frame_features visual_map/frame_done localizer/result";
  double lockstep_timeout_s = 2.0;  // wall seconds

  void validate() const;
  // `path` made absolute with config_dir; throws std::invalid_argument if it is relative and
  // config_dir is empty.
  std::string resolve(const std::string& key, const std::string& path) const;
};

struct SimConfig
{
  SimParams sim;
  NodeParams node;
};

// Declares every key of config/sim.yaml ('.' between levels: noise.velocity.correlation_s) into `schema`, bound to
// `config`; the in-class values are the defaults.
void declareSimConfig(ardrone_common::ParamSchema& schema, SimConfig& config);

// Reads the layout of config/sim.yaml (the node's private parameters, see that file for every
// key). ardrone_autonomy's names keep their units: euler_angle_max (rad), control_vz_max (mm/s),
// control_yaw (rad/s), altitude_max / altitude_min (mm). Throws std::invalid_argument naming the
// key for a missing required key, a wrong type or a bad value; keys it does not know are
// returned in *unknown_keys (full paths), for the node to warn about.
SimConfig simConfigFromYaml(const YAML::Node& root, std::vector<std::string>* unknown_keys);

// Loads the calibration files named in the node parameters into the camera setups (resolving
// them against config_dir). Throws std::invalid_argument naming the key and the file.
void loadCalibrations(SimConfig* config);

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_SIM_CONFIG_H
