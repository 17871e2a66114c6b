#include "ardrone_driver/ros/param_reader.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <random>
#include <set>
#include <stdexcept>

#include "ardrone_protocol/at_commands.h"

namespace ardrone_driver
{
namespace
{
const char* typeName(XmlRpc::XmlRpcValue::Type t)
{
  switch (t)
  {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return "bool";
    case XmlRpc::XmlRpcValue::TypeInt:
      return "int";
    case XmlRpc::XmlRpcValue::TypeDouble:
      return "double";
    case XmlRpc::XmlRpcValue::TypeString:
      return "string";
    case XmlRpc::XmlRpcValue::TypeArray:
      return "list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "dictionary";
    default:
      return "other";
  }
}

bool asDouble(XmlRpc::XmlRpcValue& v, double& out)
{
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
  {
    out = static_cast<double>(v);
    return true;
  }
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
  {
    out = static_cast<int>(v);
    return true;
  }
  return false;
}

// Reads each visited key, collecting every error before failing.
class Reader
{
public:
  explicit Reader(const ros::NodeHandle& pnh) : pnh_(pnh) {}

  template <class T>
  void operator()(const char* name, T& field, bool required)
  {
    known.insert(name);
    XmlRpc::XmlRpcValue v;
    if (!pnh_.getParam(name, v))
    {
      if (required)
      {
        errors.push_back("missing required parameter " + pnh_.resolveName(name));
      }
      return;
    }
    if (!read(v, field))
    {
      errors.push_back("parameter " + pnh_.resolveName(name) + " must be " + expected(field) + ", got " +
                       typeName(v.getType()));
    }
  }

  std::set<std::string> known;
  std::vector<std::string> errors;

private:
  static bool read(XmlRpc::XmlRpcValue& v, std::string& f)
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
    {
      return false;
    }
    f = static_cast<std::string>(v);
    return true;
  }
  static bool read(XmlRpc::XmlRpcValue& v, int& f)
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeInt)
    {
      return false;
    }
    f = static_cast<int>(v);
    return true;
  }
  static bool read(XmlRpc::XmlRpcValue& v, double& f)
  {
    return asDouble(v, f);
  }
  static bool read(XmlRpc::XmlRpcValue& v, bool& f)
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
    {
      return false;
    }
    f = static_cast<bool>(v);
    return true;
  }
  static bool read(XmlRpc::XmlRpcValue& v, std::array<double, 3>& f)
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() != 3)
    {
      return false;
    }
    std::array<double, 3> tmp{};
    for (int i = 0; i < 3; ++i)
    {
      if (!asDouble(v[i], tmp[static_cast<size_t>(i)]))
      {
        return false;
      }
    }
    f = tmp;
    return true;
  }
  static const char* expected(const std::string&)
  {
    return "a string";
  }
  static const char* expected(const int&)
  {
    return "an int";
  }
  static const char* expected(const double&)
  {
    return "a number";
  }
  static const char* expected(const bool&)
  {
    return "a bool (true/false)";
  }
  static const char* expected(const std::array<double, 3>&)
  {
    return "a list of 3 numbers";
  }

  ros::NodeHandle pnh_;
};

std::string randomConfigId()
{
  std::random_device rd;
  return ardrone_protocol::toConfigId(static_cast<uint32_t>(rd()));
}

bool readVector(XmlRpc::XmlRpcValue& v, double* out, int n)
{
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() != n)
  {
    return false;
  }
  for (int i = 0; i < n; ++i)
  {
    if (!asDouble(v[i], out[i]))
    {
      return false;
    }
  }
  return true;
}
}  // namespace

DriverParams readDriverParams(const ros::NodeHandle& pnh, std::vector<std::string>& unknown_keys)
{
  DriverParams p;
  Reader reader(pnh);
  visitDriverParams(p, reader);
  if (!reader.errors.empty())
  {
    std::string all;
    for (const std::string& e : reader.errors)
    {
      all += (all.empty() ? "" : "; ") + e;
    }
    throw std::invalid_argument(all);
  }
  if (p.link.session_id.empty())
  {
    p.link.session_id = randomConfigId();
  }
  p.validate();

  unknown_keys.clear();
  std::vector<std::string> names;
  ros::NodeHandle(pnh).getParamNames(names);
  const std::string prefix = pnh.getNamespace() + "/";
  for (const std::string& n : names)
  {
    if (n.compare(0, prefix.size(), prefix) != 0)
    {
      continue;
    }
    const std::string key = n.substr(prefix.size());
    const std::string top = key.substr(0, key.find('/'));
    if (top != "frames" && reader.known.count(top) == 0)
    {
      unknown_keys.push_back(key);
    }
  }
  return p;
}

std::vector<FrameMount> readFrameMounts(const ros::NodeHandle& pnh, const std::string& ns,
                                        const std::vector<std::string>& required)
{
  std::vector<FrameMount> mounts;
  for (const std::string& child : required)
  {
    const std::string base = ns + "/" + child;
    XmlRpc::XmlRpcValue xyz;
    XmlRpc::XmlRpcValue xyzw;
    if (!pnh.getParam(base + "/xyz", xyz) || !pnh.getParam(base + "/xyzw", xyzw))
    {
      throw std::invalid_argument("missing " + pnh.resolveName(base) +
                                  "/{xyz, xyzw}: load config/frames.yaml under the driver's namespace");
    }
    FrameMount m;
    m.child_frame_id = child;
    if (!readVector(xyz, m.xyz_m.data(), 3) || !readVector(xyzw, m.xyzw.data(), 4))
    {
      throw std::invalid_argument(pnh.resolveName(base) + ": xyz must be 3 numbers and xyzw 4 numbers");
    }
    m.validate();
    mounts.push_back(m);
  }
  return mounts;
}

}  // namespace ardrone_driver
