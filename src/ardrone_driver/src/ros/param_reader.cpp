#include "ardrone_driver/ros/param_reader.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <random>
#include <stdexcept>

#include "ardrone_common/ros/param_reader.h"
#include "ardrone_protocol/at_commands.h"

namespace ardrone_driver
{
namespace
{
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
  ardrone_common::ParamSchema schema("ardrone_driver parameters");
  declareDriverParams(&schema, &p);
  schema.ignore("frames");  // the static mounts, read by readFrameMounts
  unknown_keys = ardrone_common::readParams(schema, pnh, false);
  if (p.link.session_id.empty())
  {
    p.link.session_id = randomConfigId();
  }
  p.validate();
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
