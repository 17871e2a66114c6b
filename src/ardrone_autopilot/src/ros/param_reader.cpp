#include "ardrone_autopilot/ros/param_reader.h"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <type_traits>

#include <XmlRpcValue.h>
#include <ros/param.h>

namespace ardrone_autopilot
{
namespace
{
std::string typeName(const XmlRpc::XmlRpcValue& v)
{
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return "a boolean";
    case XmlRpc::XmlRpcValue::TypeInt:
      return "an integer";
    case XmlRpc::XmlRpcValue::TypeDouble:
      return "a floating-point number";
    case XmlRpc::XmlRpcValue::TypeString:
      return "a string";
    case XmlRpc::XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "a map";
    default:
      return "an unsupported value";
  }
}

[[noreturn]] void mistyped(const std::string& name, const char* want, const XmlRpc::XmlRpcValue& v)
{
  throw std::invalid_argument("parameter " + name + " must be " + want + ", got " + typeName(v));
}

void assign(XmlRpc::XmlRpcValue& v, const std::string& name, double* out)
{
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
  {
    *out = static_cast<double>(v);
  }
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
  {
    *out = static_cast<int>(v);
  }
  else
  {
    mistyped(name, "a number", v);
  }
}

void assign(XmlRpc::XmlRpcValue& v, const std::string& name, int* out)
{
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt)
  {
    mistyped(name, "an integer", v);
  }
  *out = static_cast<int>(v);
}

void assign(XmlRpc::XmlRpcValue& v, const std::string& name, int64_t* out)
{
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
  {
    *out = static_cast<int>(v);
    return;
  }
  // XML-RPC integers are 32-bit; larger whole numbers arrive as doubles.
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
  {
    const double d = static_cast<double>(v);
    if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9.0e15)
    {
      *out = static_cast<int64_t>(d);
      return;
    }
  }
  mistyped(name, "a whole number", v);
}

void assign(XmlRpc::XmlRpcValue& v, const std::string& name, bool* out)
{
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
  {
    mistyped(name, "a boolean", v);
  }
  *out = static_cast<bool>(v);
}

void assign(XmlRpc::XmlRpcValue& v, const std::string& name, std::string* out)
{
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
  {
    mistyped(name, "a string", v);
  }
  *out = static_cast<std::string>(v);
}
}  // namespace

AutopilotConfig readConfig(const ros::NodeHandle& private_nh, std::vector<std::string>* unknown)
{
  AutopilotConfig config;
  const std::vector<ParamSpec> table = paramTable(&config);
  const std::string ns = private_nh.getNamespace();
  std::set<std::string> known;
  for (const ParamSpec& spec : table)
  {
    const std::string full = ns + "/" + spec.key;
    known.insert(full);
    XmlRpc::XmlRpcValue value;
    if (!private_nh.getParam(spec.key, value))
    {
      if (spec.required)
      {
        throw std::invalid_argument("missing required parameter " + full);
      }
      continue;
    }
    std::visit([&value, &full](auto* field) { assign(value, full, field); }, spec.target);
  }
  std::vector<std::string> names;
  if (unknown && ros::param::getParamNames(names))
  {
    for (const std::string& n : names)
    {
      if (n.compare(0, ns.size() + 1, ns + "/") == 0 && known.count(n) == 0)
      {
        unknown->push_back(n);
      }
    }
  }
  config.validate();
  return config;
}

}  // namespace ardrone_autopilot
