#include "ardrone_sim/sim_config.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "validation.h"
#include "yaml_reader.h"

namespace ardrone_sim
{
namespace
{
constexpr char kContext[] = "ardrone_sim parameters";

Eigen::Vector3d vector3(const detail::YamlReader& r, const std::string& key, const Eigen::Vector3d& fallback)
{
  const std::vector<double> v = r.getDoubles(key, 3, {fallback.x(), fallback.y(), fallback.z()});
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::array<int, 3> rgb(const detail::YamlReader& r, const std::string& key, const std::array<int, 3>& fallback)
{
  const std::vector<double> v = r.getDoubles(
      key, 3, {static_cast<double>(fallback[0]), static_cast<double>(fallback[1]), static_cast<double>(fallback[2])});
  std::array<int, 3> out;
  for (int i = 0; i < 3; ++i)
  {
    if (v[i] != std::floor(v[i]) || v[i] < 0.0 || v[i] > 255.0)
    {
      r.fail(key, "must hold three integers in [0, 255]");
    }
    out[i] = static_cast<int>(v[i]);
  }
  return out;
}

void readCamera(const detail::YamlReader& r, CameraSetup* c, std::string* calibration_file)
{
  c->fps = r.getDouble("fps", c->fps);
  c->width_px = r.getInt("width_px", c->width_px);
  c->height_px = r.getInt("height_px", c->height_px);
  c->hfov_rad = r.getDouble("hfov_rad", c->hfov_rad);
  *calibration_file = r.getString("calibration_file", "");
}

void readNoise(const detail::YamlReader& r, NoiseParams* n)
{
  n->enabled = r.getBool("enabled", n->enabled);
  const detail::YamlReader v = r.child("velocity");
  n->velocity.enabled = v.getBool("enabled", n->velocity.enabled);
  n->velocity.mean_abs_mps = v.getDouble("mean_abs_mps", n->velocity.mean_abs_mps);
  n->velocity.norm_variance_m2ps2 = v.getDouble("norm_variance_m2ps2", n->velocity.norm_variance_m2ps2);
  n->velocity.correlation_s = v.getDouble("correlation_s", n->velocity.correlation_s);
  n->velocity.intensity_correlation_s = v.getDouble("intensity_correlation_s", n->velocity.intensity_correlation_s);
  n->velocity.vertical_sigma_mps = v.getDouble("vertical_sigma_mps", n->velocity.vertical_sigma_mps);
  const detail::YamlReader w = r.child("wander");
  n->wander.enabled = w.getBool("enabled", n->wander.enabled);
  n->wander.position_sigma_m = w.getDouble("position_sigma_m", n->wander.position_sigma_m);
  n->wander.vertical_position_sigma_m = w.getDouble("vertical_position_sigma_m", n->wander.vertical_position_sigma_m);
  n->wander.angular_frequency_radps = w.getDouble("angular_frequency_radps", n->wander.angular_frequency_radps);
  const detail::YamlReader a = r.child("attitude");
  n->attitude.enabled = a.getBool("enabled", n->attitude.enabled);
  n->attitude.sigma_rad = a.getDouble("sigma_rad", n->attitude.sigma_rad);
  n->attitude.correlation_s = a.getDouble("correlation_s", n->attitude.correlation_s);
  n->attitude.trim_sigma_rad = a.getDouble("trim_sigma_rad", n->attitude.trim_sigma_rad);
  const detail::YamlReader y = r.child("yaw_drift");
  n->yaw_drift.enabled = y.getBool("enabled", n->yaw_drift.enabled);
  n->yaw_drift.rate_sigma_radps = y.getDouble("rate_sigma_radps", n->yaw_drift.rate_sigma_radps);
  n->yaw_drift.correlation_s = y.getDouble("correlation_s", n->yaw_drift.correlation_s);
  const detail::YamlReader i = r.child("imu");
  n->imu.enabled = i.getBool("enabled", n->imu.enabled);
  n->imu.gyro_sigma_radps = i.getDouble("gyro_sigma_radps", n->imu.gyro_sigma_radps);
  n->imu.accel_sigma_mps2 = i.getDouble("accel_sigma_mps2", n->imu.accel_sigma_mps2);
  const detail::YamlReader s = r.child("sonar");
  n->sonar.enabled = s.getBool("enabled", n->sonar.enabled);
  n->sonar.sigma_m = s.getDouble("sigma_m", n->sonar.sigma_m);
  n->sonar.altitude_sigma_m = s.getDouble("altitude_sigma_m", n->sonar.altitude_sigma_m);
  const detail::YamlReader m = r.child("magnetometer");
  n->magnetometer.enabled = m.getBool("enabled", n->magnetometer.enabled);
  n->magnetometer.sigma_t = m.getDouble("sigma_t", n->magnetometer.sigma_t);
  const detail::YamlReader b = r.child("barometer");
  n->barometer.enabled = b.getBool("enabled", n->barometer.enabled);
  n->barometer.sigma_pa = b.getDouble("sigma_pa", n->barometer.sigma_pa);
  const detail::YamlReader im = r.child("image");
  n->image.enabled = im.getBool("enabled", n->image.enabled);
  n->image.sigma = im.getDouble("sigma", n->image.sigma);
  const detail::YamlReader wb = r.child("white_balance");
  n->white_balance.enabled = wb.getBool("enabled", n->white_balance.enabled);
  n->white_balance.time_constant_s = wb.getDouble("time_constant_s", n->white_balance.time_constant_s);
  n->white_balance.strength = wb.getDouble("strength", n->white_balance.strength);
  const detail::YamlReader mb = r.child("motion_blur");
  n->motion_blur.enabled = mb.getBool("enabled", n->motion_blur.enabled);
  n->motion_blur.exposure_s = mb.getDouble("exposure_s", n->motion_blur.exposure_s);
  const detail::YamlReader vl = r.child("video_latency");
  n->video_latency.enabled = vl.getBool("enabled", n->video_latency.enabled);
  n->video_latency.latency_s = vl.getDouble("latency_s", n->video_latency.latency_s);
  n->video_latency.jitter_s = vl.getDouble("jitter_s", n->video_latency.jitter_s);
  const detail::YamlReader fd = r.child("frame_drops");
  n->frame_drops.enabled = fd.getBool("enabled", n->frame_drops.enabled);
  n->frame_drops.probability = fd.getDouble("probability", n->frame_drops.probability);
}
}  // namespace

void NodeParams::validate() const
{
  if (world_file.empty())
  {
    throw std::invalid_argument(std::string(kContext) + ": world_file must name a world YAML");
  }
  if (frames_file.empty())
  {
    throw std::invalid_argument(std::string(kContext) + ": frames_file must name config/frames.yaml");
  }
  detail::requireFinite("NodeParams", "speed", speed);
  detail::requireRange("NodeParams", "navdata_rate_hz", navdata_rate_hz, 1.0, 200.0, "must be in [1, 200] Hz");
  detail::requireRange("NodeParams", "ground_truth_rate_hz", ground_truth_rate_hz, 1.0, 200.0,
                       "must be in [1, 200] Hz");
  detail::requireNonNegative("NodeParams", "cmd_vel_timeout_s", cmd_vel_timeout_s);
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
  SimParams& s = c.sim;
  NodeParams& n = c.node;
  try
  {
    const detail::YamlReader r(root, kContext);
    n.world_file = r.getString("world_file");
    n.frames_file = r.getString("frames_file");
    n.config_dir = r.getString("config_dir", "");
    n.speed = r.getDouble("speed", n.speed);
    n.navdata_rate_hz = r.getDouble("navdata_rate_hz", n.navdata_rate_hz);
    n.ground_truth_rate_hz = r.getDouble("ground_truth_rate_hz", n.ground_truth_rate_hz);
    n.publish_ground_truth_tf = r.getBool("publish_ground_truth_tf", n.publish_ground_truth_tf);
    n.cmd_vel_timeout_s = r.getDouble("cmd_vel_timeout_s", n.cmd_vel_timeout_s);

    s.sensors.drone_model = r.getInt("drone_model", s.sensors.drone_model);
    const int seed = r.getInt("seed", static_cast<int>(s.seed));
    if (seed < 0)
    {
      r.fail("seed", "must be >= 0");
    }
    s.seed = static_cast<uint64_t>(seed);
    s.video_channel = r.getInt("video_channel", s.video_channel);
    const detail::YamlReader pose = r.child("initial_pose");
    s.initial_pose.x_m = pose.getDouble("x", s.initial_pose.x_m);
    s.initial_pose.y_m = pose.getDouble("y", s.initial_pose.y_m);
    s.initial_pose.z_m = pose.getDouble("z", s.initial_pose.z_m);
    s.initial_pose.yaw_rad = pose.getDouble("yaw", s.initial_pose.yaw_rad);

    MotionParams& m = s.motion;
    m.euler_angle_max_rad = r.getDouble("euler_angle_max", m.euler_angle_max_rad);
    m.control_vz_max_mps = 1e-3 * r.getDouble("control_vz_max", 1e3 * m.control_vz_max_mps);
    m.control_yaw_radps = r.getDouble("control_yaw", m.control_yaw_radps);
    m.altitude_max_m = 1e-3 * r.getDouble("altitude_max", 1e3 * m.altitude_max_m);
    m.altitude_min_m = 1e-3 * r.getDouble("altitude_min", 1e3 * m.altitude_min_m);
    const detail::YamlReader mo = r.child("motion");
    m.mass_kg = mo.getDouble("mass_kg", m.mass_kg);
    m.dimensions_m = vector3(mo, "dimensions_m", m.dimensions_m);
    m.inertia_kgm2 = vector3(mo, "inertia_kgm2", m.inertia_kgm2);
    m.drag_coefficient_nspm = mo.getDouble("drag_coefficient_nspm", m.drag_coefficient_nspm);
    m.rotational_drag_factor = mo.getDouble("rotational_drag_factor", m.rotational_drag_factor);
    m.p_theta_rad_per_mps = mo.getDouble("p_theta_rad_per_mps", m.p_theta_rad_per_mps);
    m.velocity_gain_mps_per_deg = mo.getDouble("velocity_gain_mps_per_deg", m.velocity_gain_mps_per_deg);
    m.takeoff_altitude_m = mo.getDouble("takeoff_altitude_m", m.takeoff_altitude_m);
    m.takeoff_climb_rate_mps = mo.getDouble("takeoff_climb_rate_mps", m.takeoff_climb_rate_mps);
    m.landing_descent_rate_mps = mo.getDouble("landing_descent_rate_mps", m.landing_descent_rate_mps);
    m.vertical_accel_max_mps2 = mo.getDouble("vertical_accel_max_mps2", m.vertical_accel_max_mps2);
    const detail::YamlReader ba = r.child("battery");
    m.battery_flight_time_s = ba.getDouble("flight_time_s", m.battery_flight_time_s);
    m.battery_initial_percent = ba.getDouble("initial_percent", m.battery_initial_percent);
    m.battery_low_percent = ba.getDouble("low_percent", m.battery_low_percent);
    m.battery_full_voltage_v = ba.getDouble("full_voltage_v", m.battery_full_voltage_v);
    m.battery_empty_voltage_v = ba.getDouble("empty_voltage_v", m.battery_empty_voltage_v);

    SonarParams& so = s.sensors.sonar;
    const detail::YamlReader sr = r.child("sonar");
    so.rate_hz = sr.getDouble("rate_hz", so.rate_hz);
    so.cone_half_angle_rad = sr.getDouble("cone_half_angle_rad", so.cone_half_angle_rad);
    so.rings = sr.getInt("rings", so.rings);
    so.traces_per_ring = sr.getInt("traces_per_ring", so.traces_per_ring);
    so.max_incidence_rad = sr.getDouble("max_incidence_rad", so.max_incidence_rad);
    so.min_range_m = sr.getDouble("min_range_m", so.min_range_m);
    so.max_range_m = sr.getDouble("max_range_m", so.max_range_m);
    const detail::YamlReader env = r.child("environment");
    s.sensors.magnetic_field_world_t = vector3(env, "magnetic_field_t", s.sensors.magnetic_field_world_t);
    s.sensors.sea_level_pressure_pa = env.getDouble("sea_level_pressure_pa", s.sensors.sea_level_pressure_pa);
    s.sensors.temperature_c = env.getDouble("temperature_c", s.sensors.temperature_c);

    readCamera(r.child("bottom_camera"), &s.bottom_camera, &n.bottom_calibration_file);
    readCamera(r.child("front_camera"), &s.front_camera, &n.front_calibration_file);
    const detail::YamlReader re = r.child("render");
    s.render.sky_rgb = rgb(re, "sky_rgb", s.render.sky_rgb);
    s.render.box_rgb = rgb(re, "box_rgb", s.render.box_rgb);
    s.render.mipmaps = re.getBool("mipmaps", s.render.mipmaps);
    readNoise(r.child("noise"), &s.noise);

    if (unknown_keys != nullptr)
    {
      *unknown_keys = r.unknownKeys();
    }
  }
  catch (const std::runtime_error& e)
  {
    throw std::invalid_argument(e.what());
  }
  n.validate();
  try
  {
    s.validate();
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
