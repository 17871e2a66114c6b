// World files: the test world loads with its floor, box and landmarks; bad files are refused
// with a message naming the file and the key; sensor mounts from config/frames.yaml.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "ardrone_sim/mounts.h"
#include "ardrone_sim/world.h"
#include "visual_map/camera_model.h"

namespace ardrone_sim
{
namespace
{
namespace fs = std::filesystem;

const char kDataDir[] = ARDRONE_SIM_TEST_DATA_DIR;

class TempWorld
{
public:
  explicit TempWorld(const std::string& yaml)
  {
    dir_ = fs::temp_directory_path() / ("ardrone_sim_world_test_" + std::to_string(counter_++));
    fs::create_directories(dir_);
    fs::copy_file(std::string(kDataDir) + "/checker_floor.png", dir_ / "checker_floor.png",
                  fs::copy_options::overwrite_existing);
    std::ofstream(dir_ / "world.yaml") << yaml;
  }
  ~TempWorld()
  {
    fs::remove_all(dir_);
  }
  std::string path() const
  {
    return (dir_ / "world.yaml").string();
  }
  fs::path dir() const
  {
    return dir_;
  }

private:
  static int counter_;
  fs::path dir_;
};
int TempWorld::counter_ = 0;

// Expects loadWorld(path) to throw a WorldError whose message contains every fragment.
void expectRefused(const std::string& path, const std::vector<std::string>& fragments)
{
  try
  {
    loadWorld(path);
    FAIL() << "expected a WorldError for " << path;
  }
  catch (const WorldError& e)
  {
    const std::string msg = e.what();
    for (const std::string& f : fragments)
    {
      EXPECT_NE(msg.find(f), std::string::npos) << "message '" << msg << "' lacks '" << f << "'";
    }
  }
}

TEST(World, LoadsTheTestWorld)
{
  const World w = loadWorld(std::string(kDataDir) + "/checker_world.yaml");
  EXPECT_EQ(w.floor.image_rgb.cols, 600);
  EXPECT_EQ(w.floor.image_rgb.rows, 600);
  EXPECT_EQ(w.floor.image_rgb.type(), CV_8UC3);
  EXPECT_DOUBLE_EQ(w.floor.canvas.resolution_m_per_px, 0.005);
  EXPECT_DOUBLE_EQ(w.floor.canvas.origin_m.x(), -1.5);
  EXPECT_DOUBLE_EQ(w.floor.canvas.origin_m.y(), -1.5);
  ASSERT_EQ(w.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(w.obstacles[0].x_m, 0.8);
  EXPECT_DOUBLE_EQ(w.obstacles[0].size_y_m, 0.6);
  EXPECT_DOUBLE_EQ(w.obstacles[0].height_m, 0.3);
  ASSERT_EQ(w.landmarks.size(), 2u);
  EXPECT_DOUBLE_EQ(w.landmarks.at("B").x(), -1.0);
  EXPECT_DOUBLE_EQ(w.landmarks.at("B").y(), 0.5);
  // The surface height: the box top inside its footprint, the floor elsewhere.
  EXPECT_DOUBLE_EQ(w.groundHeight(0.8, 0.0), 0.3);
  EXPECT_DOUBLE_EQ(w.groundHeight(0.99, 0.29), 0.3);
  EXPECT_DOUBLE_EQ(w.groundHeight(1.01, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(w.groundHeight(0.0, 0.0), 0.0);
  // World (0, 0) is a square corner: the lower-left texel of the upper-right square.
  const Eigen::Vector2d px = w.floor.canvas.worldToPixel(Eigen::Vector2d(0.0025, 0.0025));
  EXPECT_DOUBLE_EQ(px.x(), 300.0);
  EXPECT_DOUBLE_EQ(px.y(), 299.0);
}

TEST(World, RefusesAMissingFile)
{
  expectRefused("/nonexistent/world.yaml", {"/nonexistent/world.yaml", "no such file"});
}

TEST(World, RefusesAMissingImage)
{
  TempWorld t("floor: {image: nope.png, resolution: 0.005, origin: [0, 0]}\n");
  expectRefused(t.path(), {t.path(), "floor.image", "nope.png", "does not exist"});
}

TEST(World, RefusesACorruptImage)
{
  TempWorld t("floor: {image: bad.png, resolution: 0.005, origin: [0, 0]}\n");
  std::ofstream(t.dir() / "bad.png") << "not a png at all";
  expectRefused(t.path(), {"floor.image", "bad.png", "not a readable image"});
}

TEST(World, RefusesBadResolutions)
{
  for (const char* res : {"-0.005", "0", "5.0", "abc", "'0.005'", ".nan"})
  {
    TempWorld t(std::string("floor: {image: checker_floor.png, resolution: ") + res + ", origin: [0, 0]}\n");
    expectRefused(t.path(), {t.path(), "floor.resolution"});
  }
  TempWorld missing("floor: {image: checker_floor.png, origin: [0, 0]}\n");
  expectRefused(missing.path(), {"floor.resolution", "is missing"});
}

TEST(World, RefusesBadOrigins)
{
  TempWorld one("floor: {image: checker_floor.png, resolution: 0.005, origin: [0]}\n");
  expectRefused(one.path(), {"floor.origin", "list of 2 numbers"});
  TempWorld text("floor: {image: checker_floor.png, resolution: 0.005, origin: [a, 0]}\n");
  expectRefused(text.path(), {"floor.origin[0]", "number"});
}

TEST(World, RefusesUnknownKeys)
{
  TempWorld top("floor: {image: checker_floor.png, resolution: 0.005, origin: [0, 0]}\nwalls: []\n");
  expectRefused(top.path(), {top.path(), "unknown key 'walls'"});
  TempWorld nested("floor: {image: checker_floor.png, resolution: 0.005, origin: [0, 0], colour: red}\n");
  expectRefused(nested.path(), {"unknown key 'floor.colour'"});
  TempWorld box(
      "floor: {image: checker_floor.png, resolution: 0.005, origin: [0, 0]}\n"
      "obstacles:\n  - {x: 0, y: 0, size_x: 1, size_y: 1, height: 1, yaw: 0.3}\n");
  expectRefused(box.path(), {"unknown key 'obstacles[0].yaw'"});
}

TEST(World, RefusesBadObstaclesAndLandmarks)
{
  TempWorld neg(
      "floor: {image: checker_floor.png, resolution: 0.005, origin: [0, 0]}\n"
      "obstacles:\n  - {x: 0, y: 0, size_x: 1, size_y: -1, height: 1}\n");
  expectRefused(neg.path(), {"obstacles[0].size_y", "> 0"});
  TempWorld missing(
      "floor: {image: checker_floor.png, resolution: 0.005, origin: [0, 0]}\n"
      "obstacles:\n  - {x: 0, y: 0, size_x: 1, size_y: 1}\n");
  expectRefused(missing.path(), {"obstacles[0].height", "is missing"});
  TempWorld not_list(
      "floor: {image: checker_floor.png, resolution: 0.005, origin: [0, 0]}\n"
      "obstacles: {x: 0}\n");
  expectRefused(not_list.path(), {"'obstacles'", "list"});
  TempWorld lm(
      "floor: {image: checker_floor.png, resolution: 0.005, origin: [0, 0]}\n"
      "landmarks: {A: [1, 2, 3]}\n");
  expectRefused(lm.path(), {"landmarks.A", "list of 2 numbers"});
}

TEST(World, RefusesMalformedYaml)
{
  TempWorld t("floor: {image: [unclosed\n");
  expectRefused(t.path(), {t.path(), "not valid YAML"});
  TempWorld list("- 1\n- 2\n");
  expectRefused(list.path(), {"must be a map"});
  TempWorld nofloor("landmarks: {A: [0, 0]}\n");
  expectRefused(nofloor.path(), {"'floor'", "is missing"});
}

TEST(World, MakeWorldChecksItsInput)
{
  EXPECT_THROW(makeWorld(cv::Mat(), 0.01, Eigen::Vector2d::Zero()), WorldError);
  EXPECT_THROW(makeWorld(cv::Mat(10, 10, CV_8UC3), -1.0, Eigen::Vector2d::Zero()), WorldError);
  const World w = makeWorld(cv::Mat(10, 20, CV_8UC3, cv::Scalar::all(7)), 0.1, Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(w.floor.canvas.width_px, 20);
  EXPECT_EQ(w.floor.canvas.height_px, 10);
}

// The suite's frames contract: the mounts the simulator uses by default are config/frames.yaml.
TEST(Mounts, FramesYamlMatchesTheDefaults)
{
  const SensorMounts loaded = loadSensorMounts(ARDRONE_SIM_CONFIG_DIR "/frames.yaml");
  const SensorMounts d = SensorMounts::defaults();
  EXPECT_TRUE(loaded.T_base_bottom_camera.isApprox(d.T_base_bottom_camera, 1e-12));
  EXPECT_TRUE(loaded.T_base_front_camera.isApprox(d.T_base_front_camera, 1e-12));
  EXPECT_TRUE(loaded.T_base_sonar.isApprox(d.T_base_sonar, 1e-12));
  EXPECT_TRUE(d.T_base_bottom_camera.isApprox(visual_map::defaultBottomCameraMount(), 1e-12));
  // Front camera: the optical axis (camera z) is base_link +x, image right (camera x) is -y.
  EXPECT_TRUE((d.T_base_front_camera.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE((d.T_base_front_camera.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  // Sonar: the beam (+x of sonar_link) points straight down.
  EXPECT_TRUE((d.T_base_sonar.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(Mounts, RefusesBadFramesFiles)
{
  EXPECT_THROW(loadSensorMounts("/nonexistent/frames.yaml"), std::runtime_error);
  const fs::path p = fs::temp_directory_path() / "ardrone_sim_frames_test.yaml";
  std::ofstream(p) << "frames:\n  bottom_camera: {xyz: [0, 0, 0], xyzw: [0, 0, 0, 2]}\n";
  try
  {
    loadSensorMounts(p.string());
    FAIL() << "expected a refusal";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("frames.bottom_camera.xyzw"), std::string::npos) << e.what();
  }
  std::ofstream(p) << "frames:\n  bottom_camera: {xyz: [0, 0, 0], xyzw: [0, 0, 0, 1]}\n";
  try
  {
    loadSensorMounts(p.string());
    FAIL() << "expected a refusal";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("frames.front_camera"), std::string::npos) << e.what();
  }
  fs::remove(p);
}

}  // namespace
}  // namespace ardrone_sim
