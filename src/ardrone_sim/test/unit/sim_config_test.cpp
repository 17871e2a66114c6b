// config/sim.yaml: it loads without unknown keys, its documented defaults are the code's, it
// builds a simulator over the shipped world; bad parameters are refused naming the key.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ardrone_sim/mounts.h"
#include "ardrone_sim/sim_config.h"

namespace ardrone_sim
{
namespace
{
const char kSimYaml[] = ARDRONE_SIM_CONFIG_DIR "/sim.yaml";

YAML::Node shipped()
{
  YAML::Node root = YAML::LoadFile(kSimYaml);
  root["config_dir"] = ARDRONE_SIM_CONFIG_DIR;
  return root;
}

// Expects simConfigFromYaml to refuse `root` with a message containing `fragment`.
void expectRefused(const YAML::Node& root, const std::string& fragment)
{
  try
  {
    simConfigFromYaml(root, nullptr);
    FAIL() << "expected a refusal mentioning '" << fragment << "'";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SimConfig, ShippedYamlLoadsWithoutUnknownKeys)
{
  std::vector<std::string> unknown;
  const SimConfig c = simConfigFromYaml(shipped(), &unknown);
  EXPECT_TRUE(unknown.empty()) << "unknown: " << (unknown.empty() ? "" : unknown.front());
  EXPECT_EQ(c.node.world_file, "worlds/gym.yaml");
  EXPECT_EQ(c.sim.sensors.drone_model, 2);
  EXPECT_EQ(c.sim.video_channel, 1);
}

// The YAML documents the defaults; they must be the code's defaults.
TEST(SimConfig, ShippedValuesAreTheCodeDefaults)
{
  const SimConfig c = simConfigFromYaml(shipped(), nullptr);
  const SimParams d;
  const NodeParams nd;
  const SimParams& s = c.sim;
  EXPECT_EQ(s.seed, d.seed);
  EXPECT_DOUBLE_EQ(c.node.speed, nd.speed);
  EXPECT_DOUBLE_EQ(c.node.navdata_rate_hz, nd.navdata_rate_hz);
  EXPECT_DOUBLE_EQ(c.node.ground_truth_rate_hz, nd.ground_truth_rate_hz);
  EXPECT_DOUBLE_EQ(c.node.cmd_vel_timeout_s, nd.cmd_vel_timeout_s);
  EXPECT_NEAR(s.motion.euler_angle_max_rad, d.motion.euler_angle_max_rad, 1e-4);
  EXPECT_NEAR(s.motion.control_vz_max_mps, d.motion.control_vz_max_mps, 1e-12);
  EXPECT_NEAR(s.motion.control_yaw_radps, d.motion.control_yaw_radps, 1e-3);
  EXPECT_NEAR(s.motion.altitude_max_m, d.motion.altitude_max_m, 1e-12);
  EXPECT_NEAR(s.motion.altitude_min_m, d.motion.altitude_min_m, 1e-12);
  EXPECT_DOUBLE_EQ(s.motion.drag_coefficient_nspm, d.motion.drag_coefficient_nspm);
  EXPECT_DOUBLE_EQ(s.motion.p_theta_rad_per_mps, d.motion.p_theta_rad_per_mps);
  EXPECT_TRUE(s.motion.inertia_kgm2.isApprox(d.motion.inertia_kgm2));
  EXPECT_DOUBLE_EQ(s.motion.takeoff_altitude_m, d.motion.takeoff_altitude_m);
  EXPECT_DOUBLE_EQ(s.motion.battery_flight_time_s, d.motion.battery_flight_time_s);
  EXPECT_DOUBLE_EQ(s.sensors.sonar.cone_half_angle_rad, d.sensors.sonar.cone_half_angle_rad);
  EXPECT_DOUBLE_EQ(s.sensors.sonar.max_incidence_rad, d.sensors.sonar.max_incidence_rad);
  EXPECT_TRUE(s.sensors.magnetic_field_world_t.isApprox(d.sensors.magnetic_field_world_t));
  EXPECT_DOUBLE_EQ(s.bottom_camera.fps, d.bottom_camera.fps);
  EXPECT_EQ(s.render.sky_rgb, d.render.sky_rgb);
  const NoiseParams& n = s.noise;
  EXPECT_DOUBLE_EQ(n.velocity.mean_abs_mps, d.noise.velocity.mean_abs_mps);
  EXPECT_DOUBLE_EQ(n.velocity.norm_variance_m2ps2, d.noise.velocity.norm_variance_m2ps2);
  EXPECT_DOUBLE_EQ(n.velocity.correlation_s, d.noise.velocity.correlation_s);
  EXPECT_DOUBLE_EQ(n.wander.position_sigma_m, d.noise.wander.position_sigma_m);
  EXPECT_DOUBLE_EQ(n.attitude.trim_sigma_rad, d.noise.attitude.trim_sigma_rad);
  EXPECT_DOUBLE_EQ(n.yaw_drift.rate_sigma_radps, d.noise.yaw_drift.rate_sigma_radps);
  EXPECT_DOUBLE_EQ(n.imu.accel_sigma_mps2, d.noise.imu.accel_sigma_mps2);
  EXPECT_DOUBLE_EQ(n.magnetometer.sigma_t, d.noise.magnetometer.sigma_t);
  EXPECT_DOUBLE_EQ(n.white_balance.strength, d.noise.white_balance.strength);
  EXPECT_DOUBLE_EQ(n.video_latency.latency_s, d.noise.video_latency.latency_s);
  EXPECT_DOUBLE_EQ(n.frame_drops.probability, d.noise.frame_drops.probability);
}

TEST(SimConfig, ShippedConfigBuildsASimulatorOverTheGym)
{
  SimConfig c = simConfigFromYaml(shipped(), nullptr);
  loadCalibrations(&c);
  auto world = std::make_shared<World>(loadWorld(c.node.resolve("world_file", c.node.world_file)));
  const SensorMounts mounts = loadSensorMounts(c.node.resolve("frames_file", c.node.frames_file));
  Simulator sim(c.sim, world, mounts);
  EXPECT_TRUE(sim.takeoff());
  for (int i = 0; i < 20; ++i)
  {
    sim.step();
  }
  EXPECT_EQ(sim.truth().flight_state, FlightState::kTakingOff);
}

TEST(SimConfig, DriverUnitsAreConverted)
{
  YAML::Node root = shipped();
  root["control_vz_max"] = 1000;
  root["altitude_max"] = 2000;
  root["euler_angle_max"] = 0.21;
  const SimConfig c = simConfigFromYaml(root, nullptr);
  EXPECT_DOUBLE_EQ(c.sim.motion.control_vz_max_mps, 1.0);
  EXPECT_DOUBLE_EQ(c.sim.motion.altitude_max_m, 2.0);
  EXPECT_DOUBLE_EQ(c.sim.motion.euler_angle_max_rad, 0.21);
}

TEST(SimConfig, RequiredKeysMustBeThere)
{
  YAML::Node root = shipped();
  root.remove("world_file");
  expectRefused(root, "world_file");
  YAML::Node no_frames = shipped();
  no_frames.remove("frames_file");
  expectRefused(no_frames, "frames_file");
  expectRefused(YAML::Node(), "world_file");
}

TEST(SimConfig, MistypedValuesAreRefused)
{
  YAML::Node a = YAML::Load(std::string("{world_file: w.yaml, frames_file: f.yaml, speed: fast}"));
  expectRefused(a, "speed");
  YAML::Node b = YAML::Load(std::string("{world_file: w.yaml, frames_file: f.yaml, seed: '5'}"));
  expectRefused(b, "seed");
  YAML::Node c = YAML::Load(std::string("{world_file: w.yaml, frames_file: f.yaml, drone_model: 2.5}"));
  expectRefused(c, "drone_model");
  YAML::Node d = YAML::Load(std::string("{world_file: w.yaml, frames_file: f.yaml, noise: {enabled: maybe}}"));
  expectRefused(d, "noise.enabled");
  YAML::Node e = YAML::Load(std::string("{world_file: w.yaml, frames_file: f.yaml, noise: 3}"));
  expectRefused(e, "noise");
  YAML::Node f = YAML::Load(std::string("{world_file: w.yaml, frames_file: f.yaml, render: {sky_rgb: [1, 2]}}"));
  expectRefused(f, "render.sky_rgb");
}

TEST(SimConfig, BadValuesAreRefusedNamingTheKey)
{
  YAML::Node a = shipped();
  a["navdata_rate_hz"] = 500.0;
  expectRefused(a, "navdata_rate_hz");
  YAML::Node b = shipped();
  b["drone_model"] = 3;
  expectRefused(b, "drone_model");
  YAML::Node c = shipped();
  c["noise"]["frame_drops"]["probability"] = 1.5;
  expectRefused(c, "frame_drops.probability");
  YAML::Node d = shipped();
  d["motion"]["drag_coefficient_nspm"] = -2.0;
  expectRefused(d, "drag_coefficient_nspm");
  YAML::Node e = shipped();
  e["video_channel"] = 2;
  expectRefused(e, "video_channel");
  YAML::Node f = shipped();
  f["seed"] = -1;
  expectRefused(f, "seed");
}

TEST(SimConfig, UnknownKeysAreReported)
{
  YAML::Node root = shipped();
  root["sped"] = 2.0;
  root["noise"]["image"]["sigmaa"] = 3.0;
  std::vector<std::string> unknown;
  simConfigFromYaml(root, &unknown);
  ASSERT_EQ(unknown.size(), 2u);
  EXPECT_EQ(unknown[0], "noise.image.sigmaa");
  EXPECT_EQ(unknown[1], "sped");
}

TEST(SimConfig, RelativePathsNeedConfigDir)
{
  YAML::Node root = shipped();
  root["config_dir"] = "";
  const SimConfig c = simConfigFromYaml(root, nullptr);
  EXPECT_THROW(c.node.resolve("world_file", c.node.world_file), std::invalid_argument);
  EXPECT_EQ(c.node.resolve("world_file", "/abs/w.yaml"), "/abs/w.yaml");
  YAML::Node cal = shipped();
  cal["bottom_camera"]["calibration_file"] = "nope.yaml";
  SimConfig with_cal = simConfigFromYaml(cal, nullptr);
  try
  {
    loadCalibrations(&with_cal);
    FAIL() << "expected a refusal";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("bottom_camera.calibration_file"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nope.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ardrone_sim

namespace ardrone_sim
{
namespace
{
TEST(SimConfig, CalibrationFilesReplaceTheModelCamera)
{
  YAML::Node root = shipped();
  root["bottom_camera"]["calibration_file"] = ARDRONE_SIM_TEST_DATA_DIR "/bottom_calibration.yaml";
  SimConfig c = simConfigFromYaml(root, nullptr);
  loadCalibrations(&c);
  ASSERT_TRUE(c.sim.bottom_camera.has_calibration);
  const visual_map::PinholeCamera cam = resolveCamera(CameraId::kBottom, 2, c.sim.bottom_camera);
  EXPECT_EQ(cam.intrinsics().width_px, 640);
  EXPECT_EQ(cam.intrinsics().height_px, 360);
  EXPECT_DOUBLE_EQ(cam.intrinsics().fy, 701.7);
  EXPECT_DOUBLE_EQ(cam.intrinsics().cy, 218.7);
  EXPECT_DOUBLE_EQ(cam.intrinsics().distortion[1], 0.052);
  EXPECT_TRUE(cam.hasDistortion());
}
}  // namespace
}  // namespace ardrone_sim
