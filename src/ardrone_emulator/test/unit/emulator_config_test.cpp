// The emulator's shipped parameters: config/sim.yaml + config/emulator.yaml load
// and validate with no unknown key; the shipped emulated-camera calibrations describe the stream
// picture of the cameras config/sim.yaml configures; bad values are refused with their key named.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ardrone_emulator/emulator_params.h"
#include "ardrone_emulator/video_stream.h"
#include "ardrone_sim/camera.h"

namespace ardrone_emulator
{
namespace
{
constexpr char kConfigDir[] = ARDRONE_CONFIG_DIR;

// config/sim.yaml with emulator.yaml under `emulator`, as the launch file loads them.
YAML::Node shippedTree()
{
  YAML::Node root = YAML::LoadFile(std::string(kConfigDir) + "/sim.yaml");
  root["config_dir"] = kConfigDir;
  root["emulator"] = YAML::LoadFile(std::string(kConfigDir) + "/emulator.yaml");
  return root;
}

void expectInvalid(const std::string& key, const std::string& yaml_value, const std::string& message_part)
{
  YAML::Node root = shippedTree();
  root["emulator"][key] = YAML::Load(yaml_value);
  try
  {
    emulatorConfigFromYaml(root, nullptr);
    ADD_FAILURE() << key << ": " << yaml_value << " was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
  }
}

TEST(EmulatorConfig, ShippedYamlsLoadAndValidateWithoutUnknownKeys)
{
  std::vector<std::string> unknown;
  const EmulatorConfig c = emulatorConfigFromYaml(shippedTree(), &unknown);
  EXPECT_TRUE(unknown.empty()) << "first unknown key: " << (unknown.empty() ? "" : unknown.front());
  const EmulatorParams defaults;
  EXPECT_EQ(c.emulator.bind_ip, defaults.bind_ip);
  EXPECT_EQ(c.emulator.navdata_port, 5554);
  EXPECT_EQ(c.emulator.at_port, 5556);
  EXPECT_EQ(c.emulator.video_port, 5555);
  EXPECT_EQ(c.emulator.control_port, 5559);
  EXPECT_DOUBLE_EQ(c.emulator.com_watchdog_s, 0.05);
  EXPECT_EQ(c.emulator.com_lost_timeout_s, 2);
  EXPECT_EQ(c.emulator.com_lost_action, ComLostAction::kLand);
  EXPECT_EQ(c.sim.sim.sensors.drone_model, 2);
  EXPECT_TRUE(c.ignored.empty()) << "sim.yaml's speed is 1";
}

TEST(EmulatorConfig, ShippedCalibrationsDescribeTheStreamOfTheConfiguredCameras)
{
  EmulatorConfig c = emulatorConfigFromYaml(shippedTree(), nullptr);
  ardrone_sim::loadCalibrations(&c.sim);
  const struct
  {
    ardrone_sim::CameraId id;
    const ardrone_sim::CameraSetup& setup;
    const char* file;
  } cams[] = {{ardrone_sim::CameraId::kBottom, c.sim.sim.bottom_camera, "ardrone2_bottom_emulated.yaml"},
              {ardrone_sim::CameraId::kFront, c.sim.sim.front_camera, "ardrone2_front_emulated.yaml"}};
  for (const auto& cam : cams)
  {
    const visual_map::CameraIntrinsics stream =
        streamIntrinsics(ardrone_sim::resolveCamera(cam.id, c.sim.sim.sensors.drone_model, cam.setup).intrinsics());
    const visual_map::CameraIntrinsics shipped =
        ardrone_sim::loadCameraCalibration(std::string(kConfigDir) + "/camera_info/" + cam.file);
    EXPECT_EQ(compareIntrinsics(shipped, stream, 1e-3), "") << cam.file << "; regenerate with:\n"
                                                            << cameraInfoYaml(stream, "ardrone_x");
  }
}

// The AR.Drone 1.0 (drone_model 1) sends its camera images unscaled: the shipped 1.0 calibrations are
// the simulated cameras' own intrinsics (bottom 176x144, front 320x240).
TEST(EmulatorConfig, ShippedArdrone1CalibrationsDescribeTheSimulatedCameras)
{
  YAML::Node root = shippedTree();
  root["drone_model"] = 1;
  EmulatorConfig c = emulatorConfigFromYaml(root, nullptr);
  ardrone_sim::loadCalibrations(&c.sim);
  ASSERT_EQ(c.sim.sim.sensors.drone_model, 1);
  const struct
  {
    ardrone_sim::CameraId id;
    const ardrone_sim::CameraSetup& setup;
    const char* file;
    int width;
  } cams[] = {{ardrone_sim::CameraId::kBottom, c.sim.sim.bottom_camera, "ardrone1_bottom_emulated.yaml", 176},
              {ardrone_sim::CameraId::kFront, c.sim.sim.front_camera, "ardrone1_front_emulated.yaml", 320}};
  for (const auto& cam : cams)
  {
    const visual_map::CameraIntrinsics camera = ardrone_sim::resolveCamera(cam.id, 1, cam.setup).intrinsics();
    EXPECT_EQ(camera.width_px, cam.width);
    const visual_map::CameraIntrinsics shipped =
        ardrone_sim::loadCameraCalibration(std::string(kConfigDir) + "/camera_info/" + cam.file);
    EXPECT_EQ(compareIntrinsics(shipped, camera, 1e-3), "") << cam.file << "; regenerate with:\n"
                                                            << cameraInfoYaml(camera, "ardrone_x");
  }
}

TEST(EmulatorConfig, BadValuesAreRefusedNamingTheKey)
{
  expectInvalid("navdata_port", "70000", "navdata_port");
  expectInvalid("video_port", "5554", "must be distinct");
  expectInvalid("bind_ip", "\"localhost\"", "bind_ip");
  expectInvalid("com_watchdog_s", "0.0", "com_watchdog_s");
  expectInvalid("com_lost_action", "\"explode\"", "com_lost_action");
  expectInvalid("com_lost_timeout_s", "\"2\"", "com_lost_timeout_s");
  expectInvalid("video_bitrate_kbps", "50", "video_bitrate_kbps");
  expectInvalid("demo_subsampling", "0", "demo_subsampling");

  YAML::Node root = shippedTree();
  root["drone_model"] = 3;
  EXPECT_THROW(emulatorConfigFromYaml(root, nullptr), std::invalid_argument);

  root = shippedTree();
  root["emulator"]["navdata_prot"] = 5554;
  root["speed"] = 4.0;
  std::vector<std::string> unknown;
  const EmulatorConfig c = emulatorConfigFromYaml(root, &unknown);
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown[0], "emulator.navdata_prot");
  ASSERT_EQ(c.ignored.size(), 1u);
  EXPECT_NE(c.ignored[0].find("speed"), std::string::npos);
}

}  // namespace
}  // namespace ardrone_emulator
