#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "visual_map/params.h"

namespace visual_map
{
namespace
{
TEST(Params, ShippedYamlHasEveryKeyAndValidates)
{
  const YAML::Node root = YAML::LoadFile(VISUAL_MAP_CONFIG_YAML);
  ExtractorNodeParams ep;
  ardrone_common::ParamSchema es("extractor");
  declareParams(es, ep);
  EXPECT_TRUE(es.read(root).empty());
  EXPECT_NO_THROW(ep.validate());
  EXPECT_EQ(ep.extractor.type, DetectorType::kSift);

  MapperNodeParams mp;
  ardrone_common::ParamSchema ms("mapper");
  declareParams(ms, mp);
  EXPECT_TRUE(ms.read(root).empty());
  EXPECT_NO_THROW(mp.validate());
  // Every declared key is in the file.
  for (const std::string& key : ms.keys())
  {
    const std::string section = key.substr(0, key.find('/'));
    EXPECT_TRUE(root[section][key.substr(key.find('/') + 1)]) << key;
  }
  for (const std::string& key : es.keys())
    EXPECT_TRUE(root["extractor"][key.substr(key.find('/') + 1)]) << key;
}

TEST(Params, BadValuesAreRefusedNamingTheKey)
{
  MapperNodeParams mp;
  ardrone_common::ParamSchema ms("mapper");
  declareParams(ms, mp);
  try
  {
    ms.readText("texture: {overlap: blend}");
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("texture/overlap"), std::string::npos) << e.what();
  }
  const std::vector<std::string> unknown = ms.readText("mapper: {nonsense: 1}");
  ASSERT_EQ(unknown.size(), 1u);
  MapperNodeParams bad;
  bad.save_on_exit = true;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  ExtractorNodeParams ep;
  ep.detector = "SURF";
  EXPECT_THROW(ep.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace visual_map
