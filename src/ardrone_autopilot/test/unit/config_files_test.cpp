#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ardrone_autopilot/autopilot_config.h"
#include "ardrone_autopilot/flight_plan.h"
#include "ardrone_autopilot/waypoint_follower.h"
#include "ardrone_common/param_schema.h"
#include "test_drone.h"

namespace ardrone_autopilot
{
namespace
{
namespace fs = std::filesystem;

const char kConfigDir[] = SUITE_CONFIG_DIR;

AutopilotConfig shippedConfig()
{
  AutopilotConfig config;
  applyYaml(YAML::LoadFile(std::string(kConfigDir) + "/autopilot.yaml"), &config, false);
  return config;
}

std::vector<fs::path> yamlFilesIn(const fs::path& dir)
{
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
  {
    for (const auto& entry : fs::directory_iterator(dir))
    {
      if (entry.path().extension() == ".yaml")
      {
        files.push_back(entry.path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ShippedConfig, AutopilotYamlLoadsAndValidates)
{
  AutopilotConfig config;
  ASSERT_NO_THROW(applyYaml(YAML::LoadFile(std::string(kConfigDir) + "/autopilot.yaml"), &config, false));
  // flight_file is the launch's to give (an absolute path); every other required key is here.
  const YAML::Node root = YAML::LoadFile(std::string(kConfigDir) + "/autopilot.yaml");
  ardrone_common::ParamSchema schema("test");
  declareConfig(schema, config, true);
  for (const ardrone_common::ParamInfo& spec : schema.params())
  {
    if (spec.required && spec.key != "flight_file")
    {
      EXPECT_TRUE(static_cast<bool>(root[spec.key])) << "autopilot.yaml lacks required key " << spec.key;
    }
  }
  config.flight_file = std::string(kConfigDir) + "/flights/eight.yaml";
  EXPECT_NO_THROW(config.validate());
  EXPECT_EQ(config.poseTopic(), "/ground_truth/odometry");
}

TEST(ShippedConfig, ApplyYamlRefusesUnknownAndMistypedKeys)
{
  AutopilotConfig config;
  EXPECT_THROW(applyYaml(YAML::Load("controller: {velocity_kq: 1.0}"), &config, false), std::invalid_argument);
  EXPECT_THROW(applyYaml(YAML::Load("rounds: two"), &config, false), std::invalid_argument);
  EXPECT_THROW(applyYaml(YAML::Load("rounds: 1.5"), &config, false), std::invalid_argument);
  EXPECT_THROW(applyYaml(YAML::Load("use_navdata: maybe"), &config, false), std::invalid_argument);
  EXPECT_THROW(applyYaml(YAML::Load("rounds: 1"), &config, true), std::invalid_argument);  // no flight_file
  try
  {
    applyYaml(YAML::Load("follower: {pose_timeout: 1.0}"), &config, false);
    FAIL() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("unknown key 'follower/pose_timeout'"), std::string::npos) << e.what();
  }
  AutopilotConfig bad;
  applyYaml(YAML::Load("pose_source: gps"), &bad, false);
  bad.flight_file = "x.yaml";
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(ShippedConfig, EveryFlightFileParsesAndPassesTheLimits)
{
  const AutopilotConfig config = shippedConfig();
  const auto files = yamlFilesIn(fs::path(kConfigDir) / "flights");
  ASSERT_GE(files.size(), 3u);
  for (const auto& file : files)
  {
    SCOPED_TRACE(file.string());
    FlightPlan plan;
    ASSERT_NO_THROW(plan = loadFlightPlan(file.string()));
    EXPECT_NO_THROW(checkFlightPlan(plan, config.limits));
  }
}

TEST(ShippedConfig, EightIsThePapersFigure10)
{
  const FlightPlan plan = loadFlightPlan(std::string(kConfigDir) + "/flights/eight.yaml");
  EXPECT_TRUE(plan.closed);
  EXPECT_NEAR(plan.roundLength2dM(), 32.0, 1e-9);
  const std::vector<std::pair<std::string, Eigen::Vector2d>> landmarks{
      {"A", {0, 1}}, {"B", {-6, 1}}, {"C", {-6, -1}}, {"D", {0, -1}}, {"E", {0, 1}}, {"F", {6, 1}}, {"G", {6, -1}}};
  for (const auto& lm : landmarks)
  {
    bool found = false;
    for (const Waypoint& w : plan.waypoints)
    {
      if (w.name == lm.first)
      {
        found = true;
        EXPECT_NEAR(w.x_m, lm.second.x(), 1e-12) << lm.first;
        EXPECT_NEAR(w.y_m, lm.second.y(), 1e-12) << lm.first;
        EXPECT_GE(w.z_m, 0.7);
        EXPECT_LE(w.z_m, 0.85);
      }
    }
    EXPECT_TRUE(found) << "no waypoint named " << lm.first;
  }
}

TEST(ShippedConfig, EightWaypointsMatchTheWorldLandmarks)
{
  const auto worlds = yamlFilesIn(fs::path(kConfigDir) / "worlds");
  const FlightPlan plan = loadFlightPlan(std::string(kConfigDir) + "/flights/eight.yaml");
  int compared = 0;
  for (const auto& file : worlds)
  {
    const YAML::Node landmarks = YAML::LoadFile(file.string())["landmarks"];
    if (!landmarks || !landmarks.IsMap())
    {
      continue;
    }
    for (const Waypoint& w : plan.waypoints)
    {
      if (landmarks[w.name])
      {
        const auto xy = landmarks[w.name].as<std::vector<double>>();
        ASSERT_GE(xy.size(), 2u);
        EXPECT_NEAR(w.x_m, xy[0], 1e-9) << file << " landmark " << w.name;
        EXPECT_NEAR(w.y_m, xy[1], 1e-9) << file << " landmark " << w.name;
        ++compared;
      }
    }
  }
  if (compared == 0)
  {
    GTEST_SKIP() << "no world file with the landmarks A-G in " << kConfigDir << "/worlds";
  }
}

TEST(ShippedConfig, ShippedEightFliesOnTheTestDrone)
{
  const AutopilotConfig config = shippedConfig();
  const FlightPlan plan = loadFlightPlan(std::string(kConfigDir) + "/flights/eight.yaml");
  const std::vector<Waypoint> path = plan.expandRounds(1);
  WaypointFollower follower(config.follower, config.controller, path);
  test::TestDrone drone;
  drone.p_m = Eigen::Vector3d(path.front().x_m, path.front().y_m, 0.0);
  const test::FlightLog log = test::fly(&follower, &drone, 1.0 / config.rate_hz, 200.0);
  ASSERT_TRUE(follower.succeeded()) << follower.failure();
  for (size_t i = 0; i < path.size(); ++i)
  {
    double closest = std::numeric_limits<double>::infinity();
    for (const auto& p : log.p_m)
    {
      closest = std::min(closest, std::hypot(p.x() - path[i].x_m, p.y() - path[i].y_m));
    }
    EXPECT_LT(closest, 0.3) << path[i].name;
  }
  // The paper: one round in about 75 s (take-off and landing included here).
  EXPECT_NEAR(log.end_s, 75.0, 12.0);
}

}  // namespace
}  // namespace ardrone_autopilot
