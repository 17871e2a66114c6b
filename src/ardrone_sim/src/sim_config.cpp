#include "ardrone_sim/sim_config.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "ardrone_common/param_schema.h"
#include "ardrone_common/validation.h"

namespace ardrone_sim
{
namespace
{
constexpr char kContext[] = "ardrone_sim parameters";

void declareCamera(ardrone_common::ParamSchema& s, const std::string& name, CameraSetup& c, std::string& calibration)
{
  s.add(name + ".fps", c.fps).unit("Hz");
  s.add(name + ".width_px", c.width_px).unit("px").doc("0 = the model's");
  s.add(name + ".height_px", c.height_px).unit("px");
  s.add(name + ".hfov_rad", c.hfov_rad).unit("rad");
  s.add(name + ".calibration_file", calibration).doc("camera_info YAML replacing the model's camera");
}

void declareNoise(ardrone_common::ParamSchema& s, NoiseParams& n)
{
  s.add("noise.enabled", n.enabled).doc("false = every noise source off");
  s.add("noise.velocity.enabled", n.velocity.enabled);
  s.add("noise.velocity.mean_abs_mps", n.velocity.mean_abs_mps).unit("m/s");
  s.add("noise.velocity.norm_variance_m2ps2", n.velocity.norm_variance_m2ps2).unit("m^2/s^2");
  s.add("noise.velocity.correlation_s", n.velocity.correlation_s).unit("s");
  s.add("noise.velocity.intensity_correlation_s", n.velocity.intensity_correlation_s).unit("s");
  s.add("noise.velocity.vertical_sigma_mps", n.velocity.vertical_sigma_mps).unit("m/s");
  s.add("noise.wander.enabled", n.wander.enabled);
  s.add("noise.wander.position_sigma_m", n.wander.position_sigma_m).unit("m");
  s.add("noise.wander.vertical_position_sigma_m", n.wander.vertical_position_sigma_m).unit("m");
  s.add("noise.wander.angular_frequency_radps", n.wander.angular_frequency_radps).unit("rad/s");
  s.add("noise.attitude.enabled", n.attitude.enabled);
  s.add("noise.attitude.sigma_rad", n.attitude.sigma_rad).unit("rad");
  s.add("noise.attitude.correlation_s", n.attitude.correlation_s).unit("s");
  s.add("noise.attitude.trim_sigma_rad", n.attitude.trim_sigma_rad).unit("rad");
  s.add("noise.yaw_drift.enabled", n.yaw_drift.enabled);
  s.add("noise.yaw_drift.rate_sigma_radps", n.yaw_drift.rate_sigma_radps).unit("rad/s");
  s.add("noise.yaw_drift.correlation_s", n.yaw_drift.correlation_s).unit("s");
  s.add("noise.imu.enabled", n.imu.enabled);
  s.add("noise.imu.gyro_sigma_radps", n.imu.gyro_sigma_radps).unit("rad/s");
  s.add("noise.imu.accel_sigma_mps2", n.imu.accel_sigma_mps2).unit("m/s^2");
  s.add("noise.sonar.enabled", n.sonar.enabled);
  s.add("noise.sonar.sigma_m", n.sonar.sigma_m).unit("m");
  s.add("noise.sonar.altitude_sigma_m", n.sonar.altitude_sigma_m).unit("m");
  s.add("noise.magnetometer.enabled", n.magnetometer.enabled);
  s.add("noise.magnetometer.sigma_t", n.magnetometer.sigma_t).unit("T");
  s.add("noise.barometer.enabled", n.barometer.enabled);
  s.add("noise.barometer.sigma_pa", n.barometer.sigma_pa).unit("Pa");
  s.add("noise.image.enabled", n.image.enabled);
  s.add("noise.image.sigma", n.image.sigma).unit("grey levels");
  s.add("noise.white_balance.enabled", n.white_balance.enabled);
  s.add("noise.white_balance.time_constant_s", n.white_balance.time_constant_s).unit("s");
  s.add("noise.white_balance.strength", n.white_balance.strength);
  s.add("noise.motion_blur.enabled", n.motion_blur.enabled);
  s.add("noise.motion_blur.exposure_s", n.motion_blur.exposure_s).unit("s");
  s.add("noise.video_latency.enabled", n.video_latency.enabled);
  s.add("noise.video_latency.latency_s", n.video_latency.latency_s).unit("s");
  s.add("noise.video_latency.jitter_s", n.video_latency.jitter_s).unit("s");
  s.add("noise.frame_drops.enabled", n.frame_drops.enabled);
  s.add("noise.frame_drops.probability", n.frame_drops.probability);
}
}  // namespace

void declareSimConfig(ardrone_common::ParamSchema& s, SimConfig& c)
{
  NodeParams& n = c.node;
  SimParams& sim = c.sim;
  MotionParams& m = sim.motion;
  SonarParams& so = sim.sensors.sonar;
  s.add("world_file", n.world_file).required().doc("world YAML (config/worlds/)");
  s.add("frames_file", n.frames_file).required().doc("config/frames.yaml");
  s.add("config_dir", n.config_dir).doc("directory relative paths resolve against");
  s.add("speed", n.speed).doc("sim seconds per wall second; <= 0: as fast as possible");
  s.add("navdata_rate_hz", n.navdata_rate_hz).unit("Hz");
  s.add("ground_truth_rate_hz", n.ground_truth_rate_hz).unit("Hz");
  s.add("publish_ground_truth_tf", n.publish_ground_truth_tf);
  s.add("cmd_vel_timeout_s", n.cmd_vel_timeout_s).unit("s").doc("0 = never hover on silence");
  s.add("lockstep.enabled", n.lockstep).doc("sim time waits for the pipeline after each bottom frame");
  s.add("lockstep.topics", n.lockstep_topics).doc("space-separated topics whose header stamps say a frame is done");
  s.add("lockstep.timeout_s", n.lockstep_timeout_s).unit("s").doc("wall seconds before a frame is counted late");

  s.add("drone_model", sim.sensors.drone_model).doc("1 or 2");
  s.add("seed", sim.seed);
  s.add("video_channel", sim.video_channel).doc("0 front, 1 bottom");
  s.add("initial_pose.x", sim.initial_pose.x_m).unit("m");
  s.add("initial_pose.y", sim.initial_pose.y_m).unit("m");
  s.add("initial_pose.z", sim.initial_pose.z_m).unit("m");
  s.add("initial_pose.yaw", sim.initial_pose.yaw_rad).unit("rad");

  // ardrone_autonomy's names keep their units.
  s.add("euler_angle_max", m.euler_angle_max_rad).unit("rad");
  s.add("control_vz_max", m.control_vz_max_mps).unit("mm/s").scale(1e-3);
  s.add("control_yaw", m.control_yaw_radps).unit("rad/s");
  s.add("altitude_max", m.altitude_max_m).unit("mm").scale(1e-3);
  s.add("altitude_min", m.altitude_min_m).unit("mm").scale(1e-3);
  s.add("motion.mass_kg", m.mass_kg).unit("kg");
  s.add("motion.dimensions_m", m.dimensions_m).unit("m");
  s.add("motion.inertia_kgm2", m.inertia_kgm2).unit("kg m^2");
  s.add("motion.drag_coefficient_nspm", m.drag_coefficient_nspm).unit("N s/m");
  s.add("motion.rotational_drag_factor", m.rotational_drag_factor);
  s.add("motion.p_theta_rad_per_mps", m.p_theta_rad_per_mps).unit("rad per m/s");
  s.add("motion.velocity_gain_mps_per_deg", m.velocity_gain_mps_per_deg).unit("m/s per deg");
  s.add("motion.takeoff_altitude_m", m.takeoff_altitude_m).unit("m");
  s.add("motion.takeoff_climb_rate_mps", m.takeoff_climb_rate_mps).unit("m/s");
  s.add("motion.landing_descent_rate_mps", m.landing_descent_rate_mps).unit("m/s");
  s.add("motion.vertical_accel_max_mps2", m.vertical_accel_max_mps2).unit("m/s^2");
  s.add("battery.flight_time_s", m.battery_flight_time_s).unit("s");
  s.add("battery.initial_percent", m.battery_initial_percent).unit("%");
  s.add("battery.low_percent", m.battery_low_percent).unit("%");
  s.add("battery.full_voltage_v", m.battery_full_voltage_v).unit("V");
  s.add("battery.empty_voltage_v", m.battery_empty_voltage_v).unit("V");

  s.add("sonar.rate_hz", so.rate_hz).unit("Hz");
  s.add("sonar.cone_half_angle_rad", so.cone_half_angle_rad).unit("rad");
  s.add("sonar.rings", so.rings);
  s.add("sonar.traces_per_ring", so.traces_per_ring);
  s.add("sonar.max_incidence_rad", so.max_incidence_rad).unit("rad");
  s.add("sonar.min_range_m", so.min_range_m).unit("m");
  s.add("sonar.max_range_m", so.max_range_m).unit("m");
  s.add("environment.magnetic_field_t", sim.sensors.magnetic_field_world_t).unit("T");
  s.add("environment.sea_level_pressure_pa", sim.sensors.sea_level_pressure_pa).unit("Pa");
  s.add("environment.temperature_c", sim.sensors.temperature_c).unit("degC");

  declareCamera(s, "bottom_camera", sim.bottom_camera, n.bottom_calibration_file);
  declareCamera(s, "front_camera", sim.front_camera, n.front_calibration_file);
  s.add("render.sky_rgb", sim.render.sky_rgb).range(0, 255);
  s.add("render.box_rgb", sim.render.box_rgb).range(0, 255);
  s.add("render.mipmaps", sim.render.mipmaps);
  declareNoise(s, sim.noise);
}

void NodeParams::validate() const
{
  try
  {
    ardrone_common::requireNonEmpty("world_file", world_file);
    ardrone_common::requireNonEmpty("frames_file", frames_file);
    ardrone_common::requireFinite("speed", speed);
    ardrone_common::requireRange("navdata_rate_hz", navdata_rate_hz, 1.0, 200.0, "Hz");
    ardrone_common::requireRange("ground_truth_rate_hz", ground_truth_rate_hz, 1.0, 200.0, "Hz");
    ardrone_common::requireNonNegative("cmd_vel_timeout_s", cmd_vel_timeout_s);
    ardrone_common::requireRange("lockstep.timeout_s", lockstep_timeout_s, 0.01, 600.0, "s");
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string(kContext) + ": " + e.what());
  }
}

std::string NodeParams::resolve(const std::string& key, const std::string& path) const
{
  const std::filesystem::path p(path);
  if (p.is_absolute())
  {
    return path;
  }
  if (config_dir.empty())
  {
    throw std::invalid_argument(std::string(kContext) + ": " + key + " '" + path +
                                "' is relative and config_dir is not set (give an absolute path or config_dir)");
  }
  return (std::filesystem::path(config_dir) / p).string();
}

SimConfig simConfigFromYaml(const YAML::Node& root, std::vector<std::string>* unknown_keys)
{
  SimConfig c;
  ardrone_common::ParamSchema schema(kContext, '.');
  declareSimConfig(schema, c);
  const std::vector<std::string> unknown = schema.read(root);
  if (unknown_keys != nullptr)
  {
    *unknown_keys = unknown;
  }
  c.node.validate();
  try
  {
    c.sim.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string(kContext) + ": " + e.what());
  }
  return c;
}

void loadCalibrations(SimConfig* config)
{
  const NodeParams& n = config->node;
  const std::pair<const std::string*, CameraSetup*> cams[] = {{&n.bottom_calibration_file, &config->sim.bottom_camera},
                                                              {&n.front_calibration_file, &config->sim.front_camera}};
  const char* keys[] = {"bottom_camera.calibration_file", "front_camera.calibration_file"};
  for (int i = 0; i < 2; ++i)
  {
    if (cams[i].first->empty())
    {
      continue;
    }
    const std::string path = n.resolve(keys[i], *cams[i].first);
    try
    {
      cams[i].second->calibration = loadCameraCalibration(path);
      cams[i].second->has_calibration = true;
    }
    catch (const std::runtime_error& e)
    {
      throw std::invalid_argument(std::string(kContext) + ": " + keys[i] + ": " + e.what());
    }
  }
}

}  // namespace ardrone_sim
