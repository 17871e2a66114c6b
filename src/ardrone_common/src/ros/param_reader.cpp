#include "ardrone_common/ros/param_reader.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <ros/console.h>
#include <ros/param.h>

namespace ardrone_common
{
namespace
{
YAML::Node quoted(const std::string& text)
{
  YAML::Node n(text);
  n.SetTag("!");
  return n;
}

std::string doubleText(double v)
{
  if (std::isnan(v))
  {
    return ".nan";
  }
  if (std::isinf(v))
  {
    return v > 0.0 ? ".inf" : "-.inf";
  }
  std::ostringstream os;
  os << std::setprecision(17) << v;
  std::string text = os.str();
  if (text.find_first_of(".e") == std::string::npos)
  {
    text += ".0";
  }
  return text;
}

std::string slashed(std::string key, char separator)
{
  std::replace(key.begin(), key.end(), separator, '/');
  return key;
}
}  // namespace

YAML::Node toYaml(const XmlRpc::XmlRpcValue& value)
{
  XmlRpc::XmlRpcValue v = value;  // the accessors are non-const
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(std::string(static_cast<bool>(v) ? "true" : "false"));
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(std::to_string(static_cast<int>(v)));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return YAML::Node(doubleText(static_cast<double>(v)));
    case XmlRpc::XmlRpcValue::TypeString:
      return quoted(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray:
    {
      YAML::Node n(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i)
      {
        n.push_back(toYaml(v[i]));
      }
      return n;
    }
    case XmlRpc::XmlRpcValue::TypeStruct:
    {
      YAML::Node n(YAML::NodeType::Map);
      for (auto it = v.begin(); it != v.end(); ++it)
      {
        n[it->first] = toYaml(it->second);
      }
      return n;
    }
    default:
      // Dates and binary blobs have no place in the parameters: a quoted marker refuses them.
      return quoted("<unsupported parameter type>");
  }
}

YAML::Node namespaceToYaml(const ros::NodeHandle& nh)
{
  XmlRpc::XmlRpcValue params;
  if (ros::param::get(nh.getNamespace(), params) && params.getType() == XmlRpc::XmlRpcValue::TypeStruct)
  {
    return toYaml(params);
  }
  return YAML::Node(YAML::NodeType::Map);
}

std::vector<std::string> readParams(const ParamSchema& schema, const ros::NodeHandle& nh, bool warn_unknown)
{
  const std::string ns = nh.getNamespace();
  std::vector<std::string> unknown;
  try
  {
    unknown = schema.read(namespaceToYaml(nh));
  }
  catch (const ParamError& e)
  {
    if (e.key().empty())
    {
      throw ParamError("parameters under " + ns, "", e.reason());
    }
    const std::string key = slashed(e.key(), schema.separator());
    throw ParamError::withMessage("parameter " + ns + "/" + key + " " + e.reason(), key, e.reason());
  }
  for (std::string& key : unknown)
  {
    key = slashed(key, schema.separator());
    if (warn_unknown)
    {
      ROS_WARN_NAMED("params", "%s: unknown parameter %s/%s (ignored)", schema.context().c_str(), ns.c_str(),
                     key.c_str());
    }
  }
  return unknown;
}

}  // namespace ardrone_common
