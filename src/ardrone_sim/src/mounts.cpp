#include "ardrone_sim/mounts.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "visual_map/camera_model.h"
#include "yaml_reader.h"

namespace ardrone_sim
{
namespace
{
Eigen::Isometry3d makePose(const Eigen::Vector3d& xyz, const Eigen::Quaterniond& q)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = xyz;
  return T;
}

Eigen::Isometry3d readFrame(const detail::YamlReader& frames, const std::string& name)
{
  const detail::YamlReader f = frames.child(name, true);
  const std::vector<double> xyz = f.getDoubles("xyz", 3);
  const std::vector<double> q = f.getDoubles("xyzw", 4);
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1.0) > 1e-6)
  {
    f.fail("xyzw", "is not a unit quaternion (norm " + std::to_string(norm) + ")");
  }
  return makePose(Eigen::Vector3d(xyz[0], xyz[1], xyz[2]), Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
}
}  // namespace

SensorMounts SensorMounts::defaults()
{
  SensorMounts m;
  m.T_base_bottom_camera = visual_map::defaultBottomCameraMount();
  m.T_base_front_camera = makePose(Eigen::Vector3d(0.21, 0.0, 0.0), Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5));
  m.T_base_sonar =
      makePose(Eigen::Vector3d(0.0, 0.0, -0.03), Eigen::Quaterniond(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0));
  return m;
}

SensorMounts loadSensorMounts(const std::string& frames_yaml_path)
{
  const std::string context = "frames file '" + frames_yaml_path + "'";
  if (!std::filesystem::is_regular_file(frames_yaml_path))
  {
    throw std::runtime_error(context + ": no such file");
  }
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(frames_yaml_path);
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error(context + ": not valid YAML: " + e.what());
  }
  const detail::YamlReader doc(root, context);
  const detail::YamlReader frames = doc.child("frames", true);
  SensorMounts m;
  m.T_base_bottom_camera = readFrame(frames, "bottom_camera");
  m.T_base_front_camera = readFrame(frames, "front_camera");
  m.T_base_sonar = readFrame(frames, "sonar_link");
  return m;
}

}  // namespace ardrone_sim
