#include "ardrone_ekf/config_yaml.h"

#include "ardrone_common/param_schema.h"

namespace ardrone_ekf
{
namespace
{
void append(const std::vector<std::string>& keys, std::vector<std::string>* out)
{
  if (out != nullptr)
  {
    out->insert(out->end(), keys.begin(), keys.end());
  }
}
}  // namespace

void declareConfig(ardrone_common::ParamSchema& schema, EkfConfig& config)
{
  declareParams(schema, config.ekf);
  declareParams(schema, config.node);
}

EkfConfig parseConfigYaml(const std::string& yaml_text, std::vector<std::string>* unknown_keys)
{
  EkfConfig config;
  ardrone_common::ParamSchema schema("ardrone_ekf parameters");
  declareConfig(schema, config);
  append(schema.readText(yaml_text), unknown_keys);
  return config;
}

EkfConfig loadConfigYaml(const std::string& path, std::vector<std::string>* unknown_keys)
{
  EkfConfig config;
  ardrone_common::ParamSchema schema("ardrone_ekf parameters");
  declareConfig(schema, config);
  append(schema.readFile(path), unknown_keys);
  return config;
}

}  // namespace ardrone_ekf
