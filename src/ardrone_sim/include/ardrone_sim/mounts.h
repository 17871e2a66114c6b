#ifndef ARDRONE_SIM_MOUNTS_H
#define ARDRONE_SIM_MOUNTS_H

#include <string>

#include <Eigen/Geometry>

namespace ardrone_sim
{
// Static sensor mounts in base_link (config/frames.yaml): the optical frames of the bottom and
// front cameras (z along the lens) and the sonar (beam along +x of sonar_link).
struct SensorMounts
{
  Eigen::Isometry3d T_base_bottom_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_base_front_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_base_sonar = Eigen::Isometry3d::Identity();

  // The values of config/frames.yaml (bottom camera = visual_map::defaultBottomCameraMount()).
  static SensorMounts defaults();
};

// Reads `frames: {bottom_camera: {xyz: [..], xyzw: [..]}, front_camera: .., sonar_link: ..}`.
// Throws std::runtime_error naming the file and the key (missing file, missing frame, a
// quaternion that is not unit length within 1e-6, unknown frame names are ignored).
SensorMounts loadSensorMounts(const std::string& frames_yaml_path);

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_MOUNTS_H
