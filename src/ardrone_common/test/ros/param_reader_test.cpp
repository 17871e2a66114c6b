// readParams() on a live parameter server: rosparam's types map onto the schema's (an int is a number, a double is
// not an integer, a string is never a number), errors name the full parameter, unknown keys come back relative to
// the namespace with '/' whatever the schema's separator.
#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "ardrone_common/ros/param_reader.h"

namespace ardrone_common
{
namespace
{
struct Params
{
  double rate_hz = 30.0;
  int rings = 3;
  bool enabled = true;
  std::string frame = "map";
  std::array<double, 3> xyz{{0.0, 0.0, 0.0}};
  double kp = 0.5;
  double gate = 5.0;
};

void declare(ParamSchema& s, Params& p, const std::string& sep)
{
  s.add("rate_hz", p.rate_hz).range(5.0, 200.0);
  s.add("rings", p.rings);
  s.add("enabled", p.enabled);
  s.add("frame", p.frame).required();
  s.add("xyz", p.xyz);
  s.add("controller" + sep + "kp", p.kp).min(0.0);
  s.add("gate", p.gate).above(0.0).allowInfinite();
}

ros::NodeHandle fresh(const std::string& name)
{
  ros::NodeHandle nh("~/" + name);
  nh.setParam("frame", "odom");
  return nh;
}

std::string errorOf(const ros::NodeHandle& nh)
{
  Params p;
  ParamSchema s("test");
  declare(s, p, "/");
  try
  {
    readParams(s, nh, false);
  }
  catch (const ParamError& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RosParamReader, ReadsRosparamTypes)
{
  ros::NodeHandle nh = fresh("good");
  nh.setParam("rate_hz", 50);  // an int where a number is expected
  nh.setParam("rings", 4);
  nh.setParam("enabled", false);
  nh.setParam("xyz", std::vector<double>{0.1, -0.2, 0.3});
  nh.setParam("controller/kp", 1.25);
  nh.setParam("gate", std::numeric_limits<double>::infinity());
  Params p;
  ParamSchema s("test");
  declare(s, p, "/");
  EXPECT_TRUE(readParams(s, nh).empty());
  EXPECT_DOUBLE_EQ(p.rate_hz, 50.0);
  EXPECT_EQ(p.rings, 4);
  EXPECT_FALSE(p.enabled);
  EXPECT_EQ(p.frame, "odom");
  EXPECT_DOUBLE_EQ(p.xyz[1], -0.2);
  EXPECT_DOUBLE_EQ(p.kp, 1.25);
  EXPECT_TRUE(std::isinf(p.gate));
}

TEST(RosParamReader, ErrorsNameTheFullParameter)
{
  const std::string ns = ros::NodeHandle("~").getNamespace();
  ros::NodeHandle missing("~/missing");
  missing.setParam("rate_hz", 10.0);
  EXPECT_EQ(errorOf(missing), "parameter " + ns + "/missing/frame is missing (required)");

  ros::NodeHandle string_for_number = fresh("string_for_number");
  string_for_number.setParam("rate_hz", "50");
  EXPECT_EQ(errorOf(string_for_number), "parameter " + ns + "/string_for_number/rate_hz must be a number");

  ros::NodeHandle double_for_int = fresh("double_for_int");
  double_for_int.setParam("rings", 4.0);
  EXPECT_NE(errorOf(double_for_int).find("/double_for_int/rings must be an integer"), std::string::npos);

  ros::NodeHandle int_for_bool = fresh("int_for_bool");
  int_for_bool.setParam("enabled", 1);
  EXPECT_NE(errorOf(int_for_bool).find("/int_for_bool/enabled must be true or false"), std::string::npos);

  ros::NodeHandle out_of_range = fresh("out_of_range");
  out_of_range.setParam("rate_hz", 500.0);
  EXPECT_EQ(errorOf(out_of_range), "parameter " + ns + "/out_of_range/rate_hz must be in [5, 200], got 500");

  ros::NodeHandle short_list = fresh("short_list");
  short_list.setParam("xyz", std::vector<double>{1.0, 2.0});
  EXPECT_NE(errorOf(short_list).find("/short_list/xyz must be a list of 3 numbers"), std::string::npos);

  ros::NodeHandle nested = fresh("nested");
  nested.setParam("controller/kp", -1.0);
  EXPECT_NE(errorOf(nested).find("/nested/controller/kp must be >= 0"), std::string::npos) << errorOf(nested);
}

TEST(RosParamReader, UnknownKeysComeBackWithSlashes)
{
  ros::NodeHandle nh = fresh("unknown");
  nh.setParam("rate_hx", 2.0);
  nh.setParam("controller/kq", 1.0);
  nh.setParam("diagnostic_period", 1.0);
  Params p;
  ParamSchema s("test", '.');
  declare(s, p, ".");
  s.ignore("diagnostic_period");
  const std::vector<std::string> unknown = readParams(s, nh);
  EXPECT_EQ(unknown, (std::vector<std::string>{"controller/kq", "rate_hx"}));
}

TEST(RosParamReader, EmptyNamespaceReadsAsNoKeys)
{
  double x = 2.0;
  ParamSchema s("test");
  s.add("x", x);
  EXPECT_TRUE(readParams(s, ros::NodeHandle("~/nothing_here")).empty());
  EXPECT_DOUBLE_EQ(x, 2.0);
  EXPECT_TRUE(namespaceToYaml(ros::NodeHandle("~/nothing_here")).IsMap());
}

}  // namespace ardrone_common

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "ardrone_common_param_reader_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
