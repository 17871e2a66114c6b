#include "yaml_reader.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace ardrone_sim
{
namespace detail
{
bool isQuotedString(const YAML::Node& n)
{
  return n.IsScalar() && n.Tag() == "!";
}

YamlReader::YamlReader(const YAML::Node& node, std::string context, std::string prefix)
    : node_(node),
      context_(std::move(context)),
      prefix_(std::move(prefix)),
      used_(std::make_shared<std::set<std::string>>())
{
  if (node_ && !node_.IsNull() && !node_.IsMap())
  {
    std::ostringstream os;
    os << context_ << ": "
       << (prefix_.empty() ? std::string("the document") : "key '" + prefix_.substr(0, prefix_.size() - 1) + "'")
       << " must be a map";
    throw std::runtime_error(os.str());
  }
}

void YamlReader::fail(const std::string& key, const std::string& what) const
{
  throw std::runtime_error(context_ + ": key '" + path(key) + "' " + what);
}

bool YamlReader::has(const std::string& key) const
{
  return node_ && node_.IsMap() && node_[key];
}

YAML::Node YamlReader::get(const std::string& key) const
{
  used_->insert(path(key));
  if (!node_ || !node_.IsMap())
  {
    return YAML::Node();
  }
  return node_[key];
}

YAML::Node YamlReader::require(const std::string& key) const
{
  YAML::Node n = get(key);
  if (!n || n.IsNull())
  {
    fail(key, "is missing");
  }
  return n;
}

double YamlReader::toDouble(const YAML::Node& n, const std::string& key) const
{
  if (!n.IsScalar() || isQuotedString(n))
  {
    fail(key, "must be a number");
  }
  const std::string& text = n.Scalar();
  if (text == ".nan" || text == ".NaN" || text == ".NAN")
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  try
  {
    return n.as<double>();
  }
  catch (const YAML::Exception&)
  {
    fail(key, "must be a number, got '" + text + "'");
  }
}

double YamlReader::getDouble(const std::string& key) const
{
  const double v = toDouble(require(key), key);
  if (!std::isfinite(v))
  {
    fail(key, "must be a finite number");
  }
  return v;
}

double YamlReader::getDouble(const std::string& key, double fallback) const
{
  YAML::Node n = get(key);
  if (!n || n.IsNull())
  {
    return fallback;
  }
  return getDouble(key);
}

int YamlReader::getInt(const std::string& key) const
{
  YAML::Node n = require(key);
  if (!n.IsScalar() || isQuotedString(n))
  {
    fail(key, "must be an integer");
  }
  try
  {
    return n.as<int>();
  }
  catch (const YAML::Exception&)
  {
    fail(key, "must be an integer, got '" + n.Scalar() + "'");
  }
}

int YamlReader::getInt(const std::string& key, int fallback) const
{
  YAML::Node n = get(key);
  if (!n || n.IsNull())
  {
    return fallback;
  }
  return getInt(key);
}

bool YamlReader::getBool(const std::string& key, bool fallback) const
{
  YAML::Node n = get(key);
  if (!n || n.IsNull())
  {
    return fallback;
  }
  if (!n.IsScalar() || isQuotedString(n))
  {
    fail(key, "must be true or false");
  }
  try
  {
    return n.as<bool>();
  }
  catch (const YAML::Exception&)
  {
    fail(key, "must be true or false, got '" + n.Scalar() + "'");
  }
}

std::string YamlReader::getString(const std::string& key) const
{
  YAML::Node n = require(key);
  if (!n.IsScalar())
  {
    fail(key, "must be a string");
  }
  return n.Scalar();
}

std::string YamlReader::getString(const std::string& key, const std::string& fallback) const
{
  YAML::Node n = get(key);
  if (!n || n.IsNull())
  {
    return fallback;
  }
  return getString(key);
}

std::vector<double> YamlReader::getDoubles(const std::string& key, int size) const
{
  YAML::Node n = require(key);
  if (!n.IsSequence() || (size >= 0 && static_cast<int>(n.size()) != size))
  {
    fail(key, size >= 0 ? "must be a list of " + std::to_string(size) + " numbers"
                        : std::string("must be a list of numbers"));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i)
  {
    const std::string item = key + "[" + std::to_string(i) + "]";
    const double v = toDouble(n[i], item);
    if (!std::isfinite(v))
    {
      fail(item, "must be a finite number");
    }
    out.push_back(v);
  }
  return out;
}

std::vector<double> YamlReader::getDoubles(const std::string& key, int size, const std::vector<double>& fallback) const
{
  YAML::Node n = get(key);
  if (!n || n.IsNull())
  {
    return fallback;
  }
  return getDoubles(key, size);
}

YamlReader YamlReader::child(const std::string& key, bool required) const
{
  YAML::Node n = required ? require(key) : get(key);
  if (n && !n.IsNull() && !n.IsMap())
  {
    fail(key, "must be a map");
  }
  YamlReader out(n ? n : YAML::Node(), context_, path(key) + ".");
  out.used_ = used_;
  return out;
}

std::vector<std::string> YamlReader::keys() const
{
  std::vector<std::string> out;
  if (node_ && node_.IsMap())
  {
    for (const auto& kv : node_)
    {
      out.push_back(kv.first.Scalar());
    }
  }
  return out;
}

std::vector<std::string> YamlReader::unknownKeys() const
{
  std::vector<std::string> out;
  // Walk this map; descend into sub-maps that were read as children (their prefix was used).
  struct Walker
  {
    const std::set<std::string>& used;
    std::vector<std::string>& out;
    void walk(const YAML::Node& n, const std::string& prefix)
    {
      for (const auto& kv : n)
      {
        const std::string full = prefix + kv.first.Scalar();
        if (used.count(full) == 0)
        {
          out.push_back(full);
        }
        else if (kv.second.IsMap() && hasUsedChild(full + "."))
        {
          walk(kv.second, full + ".");
        }
      }
    }
    bool hasUsedChild(const std::string& prefix) const
    {
      auto it = used.lower_bound(prefix);
      return it != used.end() && it->compare(0, prefix.size(), prefix) == 0;
    }
  };
  if (node_ && node_.IsMap())
  {
    Walker{*used_, out}.walk(node_, prefix_);
  }
  return out;
}

}  // namespace detail
}  // namespace ardrone_sim
