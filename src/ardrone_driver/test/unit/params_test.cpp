#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "ardrone_common/param_schema.h"
#include "ardrone_driver/driver_params.h"

namespace ardrone_driver
{
namespace
{
const char kConfigDir[] = ARDRONE_DRIVER_CONFIG_DIR;

// Each declared key's value, as the schema shows it: a schema declared on p after reading.
std::vector<std::string> fieldTexts(DriverParams p)
{
  ardrone_common::ParamSchema s("driver.yaml");
  declareDriverParams(&s, &p);
  std::vector<std::string> out;
  for (const ardrone_common::ParamInfo& info : s.params())
  {
    out.push_back(info.default_text);
  }
  return out;
}

std::vector<std::string> fieldNames()
{
  DriverParams p;
  ardrone_common::ParamSchema s("driver.yaml");
  declareDriverParams(&s, &p);
  return s.keys();
}

// The ParamError of reading `yaml` with the driver's schema ("" when it is accepted).
std::string readError(const std::string& yaml)
{
  DriverParams p;
  ardrone_common::ParamSchema s("ardrone_driver parameters");
  declareDriverParams(&s, &p);
  try
  {
    s.readText(yaml);
  }
  catch (const ardrone_common::ParamError& e)
  {
    return e.key();
  }
  return "";
}

TEST(DriverYaml, LoadsValidatesAndDocumentsTheDefaults)
{
  const YAML::Node root = YAML::LoadFile(std::string(kConfigDir) + "/driver.yaml");
  ASSERT_TRUE(root.IsMap());
  DriverParams p;
  ardrone_common::ParamSchema schema("driver.yaml");
  declareDriverParams(&schema, &p);
  std::vector<std::string> unknown;
  ASSERT_NO_THROW(unknown = schema.read(root));
  EXPECT_NO_THROW(p.validate());
  // No key the node does not know, and every key the node knows is documented in the file.
  EXPECT_TRUE(unknown.empty()) << "unknown key " << unknown.front();
  for (const std::string& name : fieldNames())
  {
    EXPECT_TRUE(root[name]) << name << " is not documented in config/driver.yaml";
  }
  // The shipped values are the in-class defaults the comments state.
  const std::vector<std::string> shipped = fieldTexts(p);
  const std::vector<std::string> defaults = fieldTexts(DriverParams{});
  const std::vector<std::string> names = fieldNames();
  ASSERT_EQ(shipped.size(), defaults.size());
  for (size_t i = 0; i < shipped.size(); ++i)
  {
    EXPECT_EQ(shipped[i], defaults[i]) << names[i] << " in driver.yaml differs from DriverParams' default";
  }
}

TEST(DriverYaml, ReaderRejectsMistypedAndMissingKeys)
{
  // An unquoted IP is still a string in YAML; the period and the bool are not.
  EXPECT_EQ(readError("{model: 2, drone_ip: 192.168.1.1}"), "");
  EXPECT_EQ(readError("{model: 2, drone_ip: 192.168.1.1, at_period_s: fast}"), "at_period_s");
  EXPECT_EQ(readError("{model: 2, drone_ip: 192.168.1.1, publish_tf: 3}"), "publish_tf");
  // drone_ip and model are required.
  EXPECT_EQ(readError("{model: 2, navdata_port: 5554}"), "drone_ip");
  EXPECT_EQ(readError("{drone_ip: 192.168.1.1, navdata_port: 5554}"), "model");
}

TEST(DriverParams, ValidateNamesTheBadKey)
{
  auto expectBad = [](DriverParams p, const std::string& key)
  {
    try
    {
      p.validate();
      ADD_FAILURE() << "no error for " << key;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  DriverParams p;
  EXPECT_NO_THROW(p.validate());
  p.drone_ip = "192.168.1";
  expectBad(p, "drone_ip");
  p = DriverParams{};
  p.at_period_s = 0.05;
  expectBad(p, "at_period_s");
  p = DriverParams{};
  p.navdata_port = 70000;
  expectBad(p, "navdata_port");
  p = DriverParams{};
  p.sonar_min_range_m = 7.0;
  expectBad(p, "sonar");
  p = DriverParams{};
  p.velocity_stddev_m_s[1] = std::nan("");
  expectBad(p, "velocity_stddev_m_s");
  p = DriverParams{};
  p.bottom_camera_frame_id = "/bottom";
  expectBad(p, "bottom_camera_frame_id");
  p = DriverParams{};
  p.link.cmd_vel_timeout_s = -1.0;
  expectBad(p, "cmd_vel_timeout_s");
}

TEST(FramesYaml, MountsAreFiniteUnitQuaternions)
{
  const YAML::Node root = YAML::LoadFile(std::string(kConfigDir) + "/frames.yaml");
  const YAML::Node frames = root["frames"];
  ASSERT_TRUE(frames.IsMap());
  const DriverParams defaults;
  for (const std::string& child :
       {defaults.bottom_camera_frame_id, defaults.front_camera_frame_id, defaults.sonar_frame_id})
  {
    ASSERT_TRUE(frames[child]) << child << " missing from config/frames.yaml";
    FrameMount m;
    m.child_frame_id = child;
    const YAML::Node xyz = frames[child]["xyz"];
    const YAML::Node q = frames[child]["xyzw"];
    ASSERT_TRUE(xyz.IsSequence() && xyz.size() == 3) << child;
    ASSERT_TRUE(q.IsSequence() && q.size() == 4) << child;
    for (size_t i = 0; i < 3; ++i)
    {
      m.xyz_m[i] = xyz[i].as<double>();
    }
    for (size_t i = 0; i < 4; ++i)
    {
      m.xyzw[i] = q[i].as<double>();
    }
    EXPECT_NO_THROW(m.validate()) << child;
  }
  FrameMount bad;
  bad.child_frame_id = "x";
  bad.xyzw = {0.0, 0.0, 0.0, 0.9};
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

struct CameraFile
{
  const char* file;
  const char* name;
  unsigned width;
  unsigned height;
};

class CameraInfoYaml : public ::testing::TestWithParam<CameraFile>
{
};

TEST_P(CameraInfoYaml, IsAConsistentCameraInfoManagerFile)
{
  const CameraFile c = GetParam();
  const YAML::Node n = YAML::LoadFile(std::string(kConfigDir) + "/camera_info/" + c.file);
  EXPECT_EQ(n["camera_name"].as<std::string>(), c.name);
  EXPECT_EQ(n["image_width"].as<unsigned>(), c.width);
  EXPECT_EQ(n["image_height"].as<unsigned>(), c.height);
  EXPECT_EQ(n["distortion_model"].as<std::string>(), "plumb_bob");
  auto matrix = [&](const char* key, int rows, int cols)
  {
    const YAML::Node m = n[key];
    EXPECT_EQ(m["rows"].as<int>(), rows) << key;
    EXPECT_EQ(m["cols"].as<int>(), cols) << key;
    std::vector<double> d = m["data"].as<std::vector<double>>();
    EXPECT_EQ(d.size(), static_cast<size_t>(rows * cols)) << key;
    return d;
  };
  const std::vector<double> k = matrix("camera_matrix", 3, 3);
  const std::vector<double> dist = matrix("distortion_coefficients", 1, 5);
  const std::vector<double> r = matrix("rectification_matrix", 3, 3);
  const std::vector<double> p = matrix("projection_matrix", 3, 4);
  ASSERT_EQ(k.size(), 9u);
  ASSERT_EQ(p.size(), 12u);
  EXPECT_GT(k[0], 0.0);
  EXPECT_GT(k[4], 0.0);
  EXPECT_NEAR(k[0] / k[4], 1.0, 0.01);  // square pixels
  EXPECT_GT(k[2], 0.0);
  EXPECT_LT(k[2], c.width);
  EXPECT_GT(k[5], 0.0);
  EXPECT_LT(k[5], c.height);
  EXPECT_EQ(k[8], 1.0);
  // P = [K | 0] for an unrectified monocular camera; R = I.
  EXPECT_EQ(p[0], k[0]);
  EXPECT_EQ(p[2], k[2]);
  EXPECT_EQ(p[5], k[4]);
  EXPECT_EQ(p[6], k[5]);
  EXPECT_EQ(p[3], 0.0);
  EXPECT_EQ(r, (std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
  for (double v : dist)
  {
    EXPECT_TRUE(std::isfinite(v));
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, CameraInfoYaml,
                         ::testing::Values(CameraFile{"ardrone2_front.yaml", "ardrone_front", 640, 360},
                                           CameraFile{"ardrone2_bottom.yaml", "ardrone_bottom", 640, 360},
                                           CameraFile{"ardrone1_front.yaml", "ardrone_front", 320, 240},
                                           CameraFile{"ardrone1_bottom.yaml", "ardrone_bottom", 176, 144}));

TEST(ConfigDump, FindsKeysInTheControlPortText)
{
  const std::string dump =
      "general:num_version_config = 1\n"
      "general:num_version_soft = 2.4.8\n"
      "general:ardrone_name = My ARDrone\n"
      "control:euler_angle_max = 2.0943952e-01\n"
      "general:num_version_soft_extra = x\n";
  const std::string with_nul = dump + std::string(1, '\0') + "general:after = nul\n";
  EXPECT_EQ(ardrone_protocol::findConfigValue(with_nul, "general:num_version_soft"), "2.4.8");
  EXPECT_EQ(ardrone_protocol::findConfigValue(with_nul, "general:ardrone_name"), "My ARDrone");
  EXPECT_EQ(ardrone_protocol::findConfigValue(with_nul, "control:euler_angle_max"), "2.0943952e-01");
  EXPECT_EQ(ardrone_protocol::findConfigValue(with_nul, "general:after"), "");  // past the terminating NUL
  EXPECT_EQ(ardrone_protocol::findConfigValue(with_nul, "general:num_version"), "");
  EXPECT_EQ(ardrone_protocol::findConfigValue("= broken\n=\n", "general:x"), "");
}

}  // namespace
}  // namespace ardrone_driver
