// The parameter reader of ardrone_ekf_node: shipped keys read with their types, a missing required
// key and mistyped keys refused with the key's name, unknown keys reported.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "ardrone_ekf/ros/param_reader.h"

namespace ardrone_ekf
{
namespace
{
ros::NodeHandle freshNamespace(const std::string& name)
{
  ros::NodeHandle nh("~/" + name);
  nh.setParam("initial_pose", std::vector<double>{1.0, 2.0, 0.5, 0.25});
  return nh;
}

std::string errorOf(const ros::NodeHandle& nh)
{
  try
  {
    readConfig(nh, nullptr);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ParamReader, ReadsTypedValuesAndIntegersAsNumbers)
{
  ros::NodeHandle nh = freshNamespace("good");
  nh.setParam("history_length_s", 3);  // an int where a double is expected is fine
  nh.setParam("fuse_accel", false);
  nh.setParam("velocity_frame", "body");
  nh.setParam("map_frame", "world");
  std::vector<std::string> unknown;
  const EkfConfig c = readConfig(nh, &unknown);
  EXPECT_TRUE(unknown.empty());
  EXPECT_DOUBLE_EQ(c.ekf.initial_pose[1], 2.0);
  EXPECT_DOUBLE_EQ(c.ekf.history_length_s, 3.0);
  EXPECT_FALSE(c.ekf.fuse_accel);
  EXPECT_EQ(c.ekf.velocity_frame, "body");
  EXPECT_EQ(c.node.map_frame, "world");
  EXPECT_DOUBLE_EQ(c.ekf.gate_pose_sigma, EkfParams().gate_pose_sigma);
}

TEST(ParamReader, MissingRequiredAndMistypedKeysAreRefusedByName)
{
  ros::NodeHandle missing("~/missing");
  missing.setParam("history_length_s", 2.0);
  EXPECT_NE(errorOf(missing).find("initial_pose"), std::string::npos) << errorOf(missing);

  ros::NodeHandle short_pose = freshNamespace("short_pose");
  short_pose.setParam("initial_pose", std::vector<double>{1.0, 2.0});
  EXPECT_NE(errorOf(short_pose).find("list of 4 numbers"), std::string::npos) << errorOf(short_pose);

  ros::NodeHandle string_for_number = freshNamespace("string_for_number");
  string_for_number.setParam("gate_pose_sigma", "five");
  EXPECT_NE(errorOf(string_for_number).find("gate_pose_sigma"), std::string::npos);

  ros::NodeHandle number_for_bool = freshNamespace("number_for_bool");
  number_for_bool.setParam("fuse_pose", 1);
  EXPECT_NE(errorOf(number_for_bool).find("fuse_pose"), std::string::npos);

  ros::NodeHandle invalid = freshNamespace("invalid");
  invalid.setParam("history_length_s", -1.0);
  EXPECT_NE(errorOf(invalid).find("history_length_s"), std::string::npos);
}

TEST(ParamReader, UnknownKeysAreReported)
{
  ros::NodeHandle nh = freshNamespace("unknown");
  nh.setParam("history_lenght_s", 2.0);
  nh.setParam("nested/thing", 1);
  nh.setParam("diagnostic_period", 1.0);  // read by diagnostic_updater, not unknown
  std::vector<std::string> unknown;
  readConfig(nh, &unknown);
  ASSERT_EQ(unknown.size(), 2u);
  EXPECT_NE(std::find(unknown.begin(), unknown.end(), "history_lenght_s"), unknown.end());
  EXPECT_NE(std::find(unknown.begin(), unknown.end(), "nested/thing"), unknown.end());
}

}  // namespace ardrone_ekf

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "ekf_param_reader_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
