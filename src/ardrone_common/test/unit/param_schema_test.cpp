// The parameter schema: every type read and checked, defaults kept, required keys, ranges, nesting with either
// separator, unit scaling, unknown keys, messages that name the key, files, and the checks behind validate().
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ardrone_common/param_schema.h"

namespace ardrone_common
{
namespace
{
struct Params
{
  double speed_mps = 1.5;
  int rings = 3;
  int64_t duration_ms = 100;
  uint64_t seed = 7;
  bool enabled = true;
  std::string frame = "heading";
  std::array<double, 4> pose{{0.0, 0.0, 0.0, 0.0}};
  std::vector<double> weights{1.0, 2.0};
  Eigen::Vector3d field_t{1.0, 2.0, 3.0};
  std::array<int, 3> rgb{{10, 20, 30}};
  double gate_sigma = 5.0;
  double vz_max_mps = 0.7;
  double nested_kp = 0.5;
  double deeper_ki = 0.1;
};

void declare(ParamSchema& s, Params& p)
{
  s.add("speed_mps", p.speed_mps).unit("m/s").above(0.0).max(5.0).doc("cruise speed");
  s.add("rings", p.rings).range(1, 16);
  s.add("duration_ms", p.duration_ms).min(0);
  s.add("seed", p.seed);
  s.add("enabled", p.enabled);
  s.add("frame", p.frame).oneOf({"heading", "body"});
  s.add("pose", p.pose).required().doc("x y z yaw");
  s.add("weights", p.weights).min(0.0);
  s.add("field_t", p.field_t);
  s.add("rgb", p.rgb).range(0, 255);
  s.add("gate_sigma", p.gate_sigma).above(0.0).allowInfinite();
  s.add("control_vz_max", p.vz_max_mps).unit("mm/s").scale(1e-3).range(200.0, 2000.0);
  s.add("controller/kp", p.nested_kp).min(0.0);
  s.add("controller/inner/ki", p.deeper_ki).min(0.0);
}

std::string errorOf(const std::string& yaml)
{
  Params p;
  ParamSchema s("test parameters");
  declare(s, p);
  try
  {
    s.readText(yaml);
  }
  catch (const ParamError& e)
  {
    return e.what();
  }
  return "";
}

const char kPose[] = "pose: [1, 2, 3, 0.5]\n";
}  // namespace

TEST(ParamSchema, ReadsEveryTypeAndKeepsDefaultsForAbsentKeys)
{
  Params p;
  ParamSchema s("test parameters");
  declare(s, p);
  const std::vector<std::string> unknown =
      s.readText(std::string(kPose) +
                 "speed_mps: 2\nrings: 4\nduration_ms: 5000000000\nseed: 42\nenabled: false\nframe: body\n"
                 "weights: [0.5, 0.25, 0]\nfield_t: [1e-5, 0, -4e-5]\nrgb: [0, 128, 255]\ngate_sigma: .inf\n"
                 "control_vz_max: 1000\ncontroller: {kp: 2.5, inner: {ki: 0.01}}\n");
  EXPECT_TRUE(unknown.empty());
  EXPECT_DOUBLE_EQ(p.speed_mps, 2.0);
  EXPECT_EQ(p.rings, 4);
  EXPECT_EQ(p.duration_ms, 5000000000LL);
  EXPECT_EQ(p.seed, 42u);
  EXPECT_FALSE(p.enabled);
  EXPECT_EQ(p.frame, "body");
  EXPECT_EQ(p.pose, (std::array<double, 4>{{1.0, 2.0, 3.0, 0.5}}));
  EXPECT_EQ(p.weights, (std::vector<double>{0.5, 0.25, 0.0}));
  EXPECT_DOUBLE_EQ(p.field_t.z(), -4e-5);
  EXPECT_EQ(p.rgb, (std::array<int, 3>{{0, 128, 255}}));
  EXPECT_TRUE(std::isinf(p.gate_sigma));
  EXPECT_DOUBLE_EQ(p.vz_max_mps, 1.0);  // mm/s in the file, m/s in the field
  EXPECT_DOUBLE_EQ(p.nested_kp, 2.5);
  EXPECT_DOUBLE_EQ(p.deeper_ki, 0.01);

  Params d;
  ParamSchema defaults("test parameters");
  declare(defaults, d);
  defaults.readText(kPose);
  EXPECT_DOUBLE_EQ(d.speed_mps, 1.5);
  EXPECT_EQ(d.frame, "heading");
  EXPECT_DOUBLE_EQ(d.vz_max_mps, 0.7);
  EXPECT_DOUBLE_EQ(d.nested_kp, 0.5);
}

TEST(ParamSchema, MissingRequiredAndMistypedKeysAreRefusedByName)
{
  EXPECT_EQ(errorOf(kPose), "");
  EXPECT_EQ(errorOf("speed_mps: 2\n"), "test parameters: key 'pose' is missing (required)");
  EXPECT_EQ(errorOf(std::string(kPose) + "speed_mps: fast\n"),
            "test parameters: key 'speed_mps' must be a number, got 'fast'");
  // A quoted scalar is a string: never a number or a bool.
  EXPECT_EQ(errorOf(std::string(kPose) + "speed_mps: '2'\n"), "test parameters: key 'speed_mps' must be a number");
  EXPECT_EQ(errorOf(std::string(kPose) + "enabled: 'true'\n"), "test parameters: key 'enabled' must be true or false");
  EXPECT_EQ(errorOf(std::string(kPose) + "enabled: 3\n"),
            "test parameters: key 'enabled' must be true or false, got '3'");
  EXPECT_EQ(errorOf(std::string(kPose) + "rings: 2.5\n"), "test parameters: key 'rings' must be an integer, got '2.5'");
  EXPECT_EQ(errorOf(std::string(kPose) + "frame: [a]\n"), "test parameters: key 'frame' must be a string");
  EXPECT_EQ(errorOf("pose: [1, 2, 3]\n"), "test parameters: key 'pose' must be a list of 4 numbers");
  EXPECT_EQ(errorOf("pose: [1, 2, x, 4]\n"), "test parameters: key 'pose[2]' must be a number, got 'x'");
  EXPECT_EQ(errorOf("pose: 5\n"), "test parameters: key 'pose' must be a list of 4 numbers");
  EXPECT_EQ(errorOf(std::string(kPose) + "rgb: [1, 2]\n"), "test parameters: key 'rgb' must be a list of 3 integers");
  EXPECT_EQ(errorOf(std::string(kPose) + "controller: 3\n"), "test parameters: key 'controller' must be a map");
  EXPECT_EQ(errorOf(std::string(kPose) + "controller: {inner: 1}\n"),
            "test parameters: key 'controller/inner' must be a map");
  EXPECT_EQ(errorOf("- a\n- b\n"), "test parameters: the configuration must be a map of keys");
  EXPECT_NE(errorOf("pose: [1, 2\n").find("YAML parse error"), std::string::npos);
}

TEST(ParamSchema, ValuesOutOfRangeAreRefusedByName)
{
  EXPECT_EQ(errorOf(std::string(kPose) + "speed_mps: 0\n"),
            "test parameters: key 'speed_mps' must be in (0, 5] m/s, got 0");
  EXPECT_EQ(errorOf(std::string(kPose) + "speed_mps: .inf\n"),
            "test parameters: key 'speed_mps' must be a finite number, got .inf");
  EXPECT_EQ(errorOf(std::string(kPose) + "speed_mps: .nan\n"),
            "test parameters: key 'speed_mps' must be a finite number, got .nan");
  EXPECT_EQ(errorOf(std::string(kPose) + "rings: 17\n"), "test parameters: key 'rings' must be in [1, 16], got 17");
  EXPECT_EQ(errorOf(std::string(kPose) + "seed: -1\n"), "test parameters: key 'seed' must be >= 0, got -1");
  EXPECT_EQ(errorOf(std::string(kPose) + "frame: world\n"),
            "test parameters: key 'frame' must be one of 'heading', 'body', got 'world'");
  EXPECT_EQ(errorOf(std::string(kPose) + "weights: [1, -1]\n"),
            "test parameters: key 'weights[1]' must be >= 0, got -1");
  EXPECT_EQ(errorOf(std::string(kPose) + "rgb: [0, 256, 0]\n"),
            "test parameters: key 'rgb[1]' must be in [0, 255], got 256");
  EXPECT_EQ(errorOf(std::string(kPose) + "gate_sigma: -.inf\n"),
            "test parameters: key 'gate_sigma' must be > 0, got -.inf");
  EXPECT_EQ(errorOf(std::string(kPose) + "control_vz_max: 5000\n"),
            "test parameters: key 'control_vz_max' must be in [200, 2000] mm/s, got 5000");
  EXPECT_EQ(errorOf(std::string(kPose) + "controller: {inner: {ki: -1}}\n"),
            "test parameters: key 'controller/inner/ki' must be >= 0, got -1");
}

TEST(ParamSchema, UnknownKeysAreReturnedSortedWithTheirFullPath)
{
  Params p;
  ParamSchema s("test parameters");
  declare(s, p);
  s.ignore("diagnostic_period").ignore("frames");
  const std::vector<std::string> unknown = s.readText(std::string(kPose) +
                                                      "sped: 1\ncontroller: {kq: 1, inner: {ki: 0.1, kd: 2}}\n"
                                                      "diagnostic_period: 1\nframes: {sonar_link: {xyz: [0, 0, 0]}}\n"
                                                      "another: {deep: {key: 1}}\n");
  EXPECT_EQ(unknown, (std::vector<std::string>{"another/deep/key", "controller/inner/kd", "controller/kq", "sped"}));
}

TEST(ParamSchema, DotSeparatedNesting)
{
  double sigma = 1.0;
  bool on = false;
  ParamSchema s("ardrone_sim parameters", '.');
  s.add("noise.image.sigma", sigma).min(0.0);
  s.add("noise.enabled", on);
  EXPECT_EQ(s.readText("noise: {enabled: true, image: {sigma: 3, sigmaa: 1}}\nsped: 2\n"),
            (std::vector<std::string>{"noise.image.sigmaa", "sped"}));
  EXPECT_DOUBLE_EQ(sigma, 3.0);
  EXPECT_TRUE(on);
  try
  {
    s.readText("noise: {enabled: maybe}\n");
    FAIL();
  }
  catch (const ParamError& e)
  {
    EXPECT_EQ(e.key(), "noise.enabled");
    EXPECT_EQ(e.reason(), "must be true or false, got 'maybe'");
  }
}

TEST(ParamSchema, NullDocumentIsAnEmptyMap)
{
  Params p;
  ParamSchema s("test parameters");
  declare(s, p);
  EXPECT_THROW(s.read(YAML::Node()), ParamError);  // pose is required
  double x = 2.0;
  ParamSchema optional("opt");
  optional.add("x", x);
  EXPECT_TRUE(optional.read(YAML::Node()).empty());
  EXPECT_TRUE(optional.readText("").empty());
  EXPECT_TRUE(optional.readText("x:\n").empty());  // a null value is an absent key
  EXPECT_DOUBLE_EQ(x, 2.0);
}

TEST(ParamSchema, CheckValidatesTheFieldsCurrentValues)
{
  Params p;
  ParamSchema s("test parameters");
  declare(s, p);
  EXPECT_NO_THROW(s.check());
  p.speed_mps = -1.0;
  try
  {
    s.check();
    FAIL();
  }
  catch (const ParamError& e)
  {
    EXPECT_EQ(e.key(), "speed_mps");
  }
  p.speed_mps = 1.0;
  p.vz_max_mps = 3.0;  // 3000 mm/s
  EXPECT_THROW(s.check(), ParamError);
  p.vz_max_mps = 1.0;
  p.frame = "sideways";
  EXPECT_THROW(s.check(), ParamError);
  p.frame = "body";
  p.pose[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(s.check(), ParamError);
}

TEST(ParamSchema, DeclarationsDocumentTheKeys)
{
  Params p;
  ParamSchema s("test parameters");
  declare(s, p);
  EXPECT_EQ(s.keys().size(), 14u);
  EXPECT_EQ(s.keys().front(), "speed_mps");
  const ParamInfo* speed = s.find("speed_mps");
  ASSERT_NE(speed, nullptr);
  EXPECT_EQ(speed->unit, "m/s");
  EXPECT_EQ(speed->default_text, "1.5");
  EXPECT_EQ(speed->rangeText(), "in (0, 5]");
  EXPECT_EQ(s.find("control_vz_max")->default_text, "700");  // in the file's unit
  EXPECT_TRUE(s.find("pose")->required);
  EXPECT_EQ(s.find("nope"), nullptr);
  const std::string text = s.describe();
  EXPECT_NE(text.find("speed_mps (number, m/s, in (0, 5], default 1.5): cruise speed"), std::string::npos) << text;
  EXPECT_NE(text.find("pose (list of 4 numbers, required): x y z yaw"), std::string::npos) << text;
  EXPECT_THROW(s.add("speed_mps", p.speed_mps), std::logic_error);
}

TEST(ParamSchema, FilesNameThemselvesInErrors)
{
  Params p;
  ParamSchema s("test parameters");
  declare(s, p);
  try
  {
    s.readFile("/nonexistent/params.yaml");
    FAIL();
  }
  catch (const ParamError& e)
  {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/params.yaml"), std::string::npos) << e.what();
  }
  const std::string path = ::testing::TempDir() + "/ardrone_common_schema_test.yaml";
  {
    std::ofstream out(path);
    out << kPose << "rings: many\n";
  }
  try
  {
    s.readFile(path);
    FAIL();
  }
  catch (const ParamError& e)
  {
    EXPECT_EQ(std::string(e.what()), path + ": test parameters: key 'rings' must be an integer, got 'many'");
    EXPECT_EQ(e.key(), "rings");
  }
  std::remove(path.c_str());
}

}  // namespace ardrone_common
