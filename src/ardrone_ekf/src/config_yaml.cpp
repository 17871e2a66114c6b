#include "ardrone_ekf/config_yaml.h"

#include <array>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace ardrone_ekf
{
namespace
{
// Reads each known key from a YAML mapping into its field, checking its type.
class YamlReader
{
public:
  explicit YamlReader(const YAML::Node& root) : root_(root) {}

  template <class T>
  void operator()(const char* key, T& field)
  {
    known_.insert(key);
    const YAML::Node node = root_[key];
    if (!node)
    {
      if (isRequiredKey(key))
      {
        throw std::invalid_argument(std::string("missing required key '") + key + "'");
      }
      return;
    }
    read(key, node, field);
  }

  const std::set<std::string>& known() const
  {
    return known_;
  }

private:
  static void read(const char* key, const YAML::Node& node, double& field)
  {
    try
    {
      if (!node.IsScalar())
      {
        throw YAML::Exception(node.Mark(), "not a scalar");
      }
      field = node.as<double>();
    }
    catch (const YAML::Exception&)
    {
      throw std::invalid_argument(std::string("key '") + key + "' must be a number");
    }
  }

  static void read(const char* key, const YAML::Node& node, bool& field)
  {
    try
    {
      if (!node.IsScalar())
      {
        throw YAML::Exception(node.Mark(), "not a scalar");
      }
      field = node.as<bool>();
    }
    catch (const YAML::Exception&)
    {
      throw std::invalid_argument(std::string("key '") + key + "' must be true or false");
    }
  }

  static void read(const char* key, const YAML::Node& node, std::string& field)
  {
    if (!node.IsScalar())
    {
      throw std::invalid_argument(std::string("key '") + key + "' must be a string");
    }
    field = node.as<std::string>();
  }

  template <size_t N>
  static void read(const char* key, const YAML::Node& node, std::array<double, N>& field)
  {
    if (!node.IsSequence() || node.size() != N)
    {
      std::ostringstream ss;
      ss << "key '" << key << "' must be a list of " << N << " numbers";
      throw std::invalid_argument(ss.str());
    }
    for (size_t i = 0; i < N; ++i)
    {
      read(key, node[i], field[i]);
    }
  }

  const YAML::Node& root_;
  std::set<std::string> known_;
};
}  // namespace

EkfConfig parseConfigYaml(const std::string& yaml_text, std::vector<std::string>* unknown_keys)
{
  YAML::Node root;
  try
  {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::Exception& e)
  {
    throw std::invalid_argument(std::string("YAML parse error: ") + e.what());
  }
  EkfConfig config;
  if (root.IsNull())
  {
    root = YAML::Node(YAML::NodeType::Map);
  }
  if (!root.IsMap())
  {
    throw std::invalid_argument("the configuration must be a YAML mapping of keys");
  }
  YamlReader reader(root);
  forEachParam(config.ekf, reader);
  forEachParam(config.node, reader);
  if (unknown_keys != nullptr)
  {
    for (const auto& kv : root)
    {
      const std::string key = kv.first.as<std::string>();
      if (reader.known().count(key) == 0)
      {
        unknown_keys->push_back(key);
      }
    }
  }
  return config;
}

EkfConfig loadConfigYaml(const std::string& path, std::vector<std::string>* unknown_keys)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::invalid_argument("cannot read configuration file '" + path + "'");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  try
  {
    return parseConfigYaml(ss.str(), unknown_keys);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

}  // namespace ardrone_ekf
