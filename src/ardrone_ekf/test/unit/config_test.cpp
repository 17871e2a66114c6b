// Loads the shipped config/ekf.yaml and validates it; checks the loader's refusals.
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ardrone_common/param_schema.h"
#include "ardrone_ekf/config_yaml.h"

namespace ardrone_ekf
{
TEST(Config, ShippedYamlLoadsHasNoUnknownKeysAndValidates)
{
  std::vector<std::string> unknown;
  const EkfConfig config = loadConfigYaml(EKF_CONFIG_YAML, &unknown);
  EXPECT_TRUE(unknown.empty()) << "unknown key: " << unknown.front();
  EXPECT_NO_THROW(config.ekf.validate());
  EXPECT_NO_THROW(config.node.validate());
  // The file writes the defaults: it must agree with the in-class defaults.
  EkfConfig defaults;
  EXPECT_EQ(config.ekf.history_length_s, defaults.ekf.history_length_s);
  EXPECT_EQ(config.ekf.gate_pose_sigma, defaults.ekf.gate_pose_sigma);
  EXPECT_EQ(config.ekf.sonar_mount_xyzw, defaults.ekf.sonar_mount_xyzw);
  EXPECT_EQ(config.ekf.velocity_frame, defaults.ekf.velocity_frame);
  EXPECT_EQ(config.node.map_frame, "map");
  EXPECT_EQ(config.node.odom_frame, "odom");
  EXPECT_EQ(config.node.base_frame, "base_link");
}

TEST(Config, EveryParameterIsInTheShippedYaml)
{
  // Each key must be documented in the shipped file.
  EkfConfig c;
  ardrone_common::ParamSchema schema("test");
  declareConfig(schema, c);
  const std::vector<std::string> keys = schema.keys();
  // Every key but initial_pose is optional.
  std::vector<std::string> unknown;
  EXPECT_NO_THROW(parseConfigYaml("initial_pose: [0, 0, 0, 0]\n", &unknown));
  EXPECT_TRUE(unknown.empty());
  EXPECT_GT(keys.size(), 45u);
  std::ifstream in(EKF_CONFIG_YAML);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string& key : keys)
  {
    EXPECT_NE(text.find("\n" + key + ":"), std::string::npos) << key << " is not in config/ekf.yaml";
  }
}

TEST(Config, LoaderRefusesMistypedAndMissingKeysAndReportsUnknownOnes)
{
  std::vector<std::string> unknown;
  try
  {
    parseConfigYaml("initial_pose: [0, 0, 0, 0]\ngate_pose_sigma: five\n", &unknown);
    FAIL() << "a string for a number was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("gate_pose_sigma"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseConfigYaml("initial_pose: [0, 0, 0]\n", &unknown), std::invalid_argument);
  EXPECT_THROW(parseConfigYaml("initial_pose: [0, 0, 0, 0]\nfuse_pose: 3\n", &unknown), std::invalid_argument);
  EXPECT_THROW(parseConfigYaml("gate_pose_sigma: 5\n", &unknown), std::invalid_argument);
  EXPECT_THROW(parseConfigYaml("initial_pose: [0, 0, 0, 0\n", &unknown), std::invalid_argument);
  EXPECT_THROW(loadConfigYaml("/nonexistent/ekf.yaml", &unknown), std::invalid_argument);
  unknown.clear();
  const EkfConfig c =
      parseConfigYaml("initial_pose: [1, 2, 0.5, 0.1]\nhistory_lenght_s: 3\ngate_pose_sigma: .inf\n", &unknown);
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown[0], "history_lenght_s");
  EXPECT_DOUBLE_EQ(c.ekf.initial_pose[1], 2.0);
  EXPECT_TRUE(std::isinf(c.ekf.gate_pose_sigma));
  EXPECT_NO_THROW(c.ekf.validate());
  // pose_recovery_fixes is a count: whole, 0 (never) to 20.
  EkfParams p = c.ekf;
  p.pose_recovery_fixes = 2.5;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.pose_recovery_fixes = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.pose_recovery_fixes = 0.0;
  EXPECT_NO_THROW(p.validate());
}

}  // namespace ardrone_ekf
