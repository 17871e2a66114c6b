#include "ardrone_ekf/ros/param_reader.h"

#include <array>
#include <set>
#include <sstream>
#include <stdexcept>

#include <XmlRpcValue.h>

namespace ardrone_ekf
{
namespace
{
// Parameters under the node's namespace that other code reads (diagnostic_updater).
const std::set<std::string> kForeignKeys = {"diagnostic_period"};

std::invalid_argument mistyped(const std::string& key, const char* expected)
{
  return std::invalid_argument("parameter ~" + key + " must be " + expected);
}

bool isNumber(const XmlRpc::XmlRpcValue& v)
{
  return v.getType() == XmlRpc::XmlRpcValue::TypeDouble || v.getType() == XmlRpc::XmlRpcValue::TypeInt;
}

double toDouble(XmlRpc::XmlRpcValue& v)
{
  return v.getType() == XmlRpc::XmlRpcValue::TypeInt ? static_cast<double>(static_cast<int>(v))
                                                     : static_cast<double>(v);
}

class RosReader
{
public:
  explicit RosReader(const ros::NodeHandle& nh) : nh_(nh) {}

  template <class T>
  void operator()(const char* key, T& field)
  {
    known_.insert(key);
    XmlRpc::XmlRpcValue v;
    if (!nh_.getParam(key, v))
    {
      if (isRequiredKey(key))
      {
        throw std::invalid_argument(std::string("missing required parameter ~") + key);
      }
      return;
    }
    read(key, v, field);
  }

  const std::set<std::string>& known() const
  {
    return known_;
  }

private:
  static void read(const std::string& key, XmlRpc::XmlRpcValue& v, double& field)
  {
    if (!isNumber(v))
    {
      throw mistyped(key, "a number");
    }
    field = toDouble(v);
  }

  static void read(const std::string& key, XmlRpc::XmlRpcValue& v, bool& field)
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
    {
      throw mistyped(key, "true or false");
    }
    field = static_cast<bool>(v);
  }

  static void read(const std::string& key, XmlRpc::XmlRpcValue& v, std::string& field)
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
    {
      throw mistyped(key, "a string");
    }
    field = static_cast<std::string>(v);
  }

  template <size_t N>
  static void read(const std::string& key, XmlRpc::XmlRpcValue& v, std::array<double, N>& field)
  {
    std::ostringstream expected;
    expected << "a list of " << N << " numbers";
    if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() != static_cast<int>(N))
    {
      throw mistyped(key, expected.str().c_str());
    }
    for (size_t i = 0; i < N; ++i)
    {
      if (!isNumber(v[static_cast<int>(i)]))
      {
        throw mistyped(key, expected.str().c_str());
      }
      field[i] = toDouble(v[static_cast<int>(i)]);
    }
  }

  const ros::NodeHandle& nh_;
  std::set<std::string> known_;
};
}  // namespace

EkfConfig readConfig(const ros::NodeHandle& private_nh, std::vector<std::string>* unknown_keys)
{
  EkfConfig config;
  RosReader reader(private_nh);
  forEachParam(config.ekf, reader);
  forEachParam(config.node, reader);
  config.ekf.validate();
  config.node.validate();
  if (unknown_keys != nullptr)
  {
    std::vector<std::string> names;
    ros::NodeHandle(private_nh).getParamNames(names);
    const std::string prefix = private_nh.getNamespace() + "/";
    std::set<std::string> reported;
    for (const std::string& name : names)
    {
      if (name.compare(0, prefix.size(), prefix) != 0)
      {
        continue;
      }
      const std::string key = name.substr(prefix.size());
      const std::string top = key.substr(0, key.find('/'));
      if (reader.known().count(top) == 0 && kForeignKeys.count(top) == 0 && reported.insert(key).second)
      {
        unknown_keys->push_back(key);
      }
    }
  }
  return config;
}

}  // namespace ardrone_ekf
