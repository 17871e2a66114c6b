// config/localizer.yaml as shipped gives the documented defaults; mistyped, unknown and invalid keys
// are reported by name.
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "localizer/ros/param_reader.h"

namespace localizer
{
namespace
{
TEST(Config, ShippedYamlIsTheDefaults)
{
  std::vector<std::string> unknown;
  const LocalizerConfig c = readConfig(ros::NodeHandle("/shipped"), &unknown);
  EXPECT_TRUE(unknown.empty()) << unknown.front();
  const LocalizerParams d;
  EXPECT_EQ(c.core.mode, d.mode);
  EXPECT_EQ(c.core.mode, Mode::kRefined);
  EXPECT_EQ(c.core.ransac_iterations, d.ransac_iterations);
  EXPECT_EQ(c.core.theta_d_m, d.theta_d_m);
  EXPECT_EQ(c.core.fix_confidence, d.fix_confidence);
  EXPECT_EQ(c.core.yaw_confidence, d.yaw_confidence);
  EXPECT_EQ(c.core.window_max_margin_m, d.window_max_margin_m);
  EXPECT_EQ(c.core.lost_after_failures, d.lost_after_failures);
  EXPECT_EQ(c.core.reloc_min_inliers, d.reloc_min_inliers);
  EXPECT_EQ(c.node.odometry_topic, NodeParams().odometry_topic);
  EXPECT_EQ(c.node.default_sigma_xy_m, NodeParams().default_sigma_xy_m);
}

TEST(Config, BadKeysAreNamed)
{
  auto message = [](const char* ns)
  {
    try
    {
      readConfig(ros::NodeHandle(ns), nullptr);
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("/mistyped").find("ransac_iterations"), std::string::npos) << message("/mistyped");
  EXPECT_NE(message("/bad_mode").find("clever"), std::string::npos) << message("/bad_mode");
  EXPECT_NE(message("/invalid").find("window_max_margin_m"), std::string::npos) << message("/invalid");
  std::vector<std::string> unknown;
  readConfig(ros::NodeHandle("/unknown"), &unknown);
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown[0], "ransac_iteration");
}

}  // namespace
}  // namespace localizer

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "localizer_config_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
