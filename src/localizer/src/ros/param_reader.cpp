#include "localizer/ros/param_reader.h"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include <XmlRpcValue.h>

namespace localizer
{
namespace
{
// Parameters under the node's namespace that other code reads.
const std::set<std::string> kForeignKeys = {"diagnostic_period", "image_transport"};

std::invalid_argument mistyped(const std::string& key, const char* expected)
{
  return std::invalid_argument("parameter ~" + key + " must be " + expected);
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
    if (nh_.getParam(key, v))
    {
      read(key, v, field);
    }
  }

  const std::set<std::string>& known() const
  {
    return known_;
  }

private:
  static void read(const std::string& key, XmlRpc::XmlRpcValue& v, double& field)
  {
    if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    {
      field = static_cast<double>(static_cast<int>(v));
    }
    else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    {
      field = static_cast<double>(v);
    }
    else
    {
      throw mistyped(key, "a number");
    }
  }
  static void read(const std::string& key, XmlRpc::XmlRpcValue& v, int& field)
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeInt)
    {
      throw mistyped(key, "an integer");
    }
    field = static_cast<int>(v);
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

  const ros::NodeHandle& nh_;
  std::set<std::string> known_;
};

bool positive(double v)
{
  return v > 0.0 && std::isfinite(v);
}
}  // namespace

void NodeParams::validate() const
{
  std::ostringstream err;
  if (map_frame.empty() || base_frame.empty())
  {
    err << "map_frame and base_frame must not be empty";
  }
  else if (!(tf_timeout_s >= 0.0 && std::isfinite(tf_timeout_s)))
  {
    err << "tf_timeout_s must be >= 0 (got " << tf_timeout_s << ")";
  }
  else if (!positive(covariance_max_age_s))
  {
    err << "covariance_max_age_s must be positive (got " << covariance_max_age_s << ")";
  }
  else if (!positive(default_sigma_xy_m) || !positive(default_sigma_yaw_rad))
  {
    err << "default_sigma_xy_m and default_sigma_yaw_rad must be positive";
  }
  else if (!std::isfinite(marker_z_m))
  {
    err << "marker_z_m must be finite";
  }
  else if (!positive(stale_after_s))
  {
    err << "stale_after_s must be positive (got " << stale_after_s << ")";
  }
  if (!err.str().empty())
  {
    throw std::invalid_argument("localizer node parameters: " + err.str());
  }
}

LocalizerConfig readConfig(const ros::NodeHandle& private_nh, std::vector<std::string>* unknown_keys)
{
  LocalizerConfig config;
  std::string mode = toString(config.core.mode);
  RosReader reader(private_nh);
  forEachParam(config, mode, reader);
  if (!parseMode(mode, &config.core.mode))
  {
    throw std::invalid_argument("parameter ~mode must be paper or refined (got '" + mode + "')");
  }
  config.core.validate();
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
      if (reader.known().count(top) == 0 && kForeignKeys.count(top) == 0 && reported.insert(top).second)
      {
        unknown_keys->push_back(key);
      }
    }
  }
  return config;
}

}  // namespace localizer
