#ifndef ARDRONE_SIM_SRC_YAML_READER_H
#define ARDRONE_SIM_SRC_YAML_READER_H

#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace ardrone_sim
{
namespace detail
{
// Strict, typed access to one YAML map: every error names the document (`context`) and the full
// key path; a quoted string is not accepted where a number or a bool is expected; keys that were
// never asked for can be listed (unknown keys). Throws std::runtime_error.
class YamlReader
{
public:
  YamlReader(const YAML::Node& node, std::string context, std::string prefix = "");

  bool has(const std::string& key) const;

  double getDouble(const std::string& key) const;
  double getDouble(const std::string& key, double fallback) const;
  int getInt(const std::string& key) const;
  int getInt(const std::string& key, int fallback) const;
  bool getBool(const std::string& key, bool fallback) const;
  std::string getString(const std::string& key) const;
  std::string getString(const std::string& key, const std::string& fallback) const;
  // A sequence of exactly `size` numbers (size < 0: any length).
  std::vector<double> getDoubles(const std::string& key, int size) const;
  std::vector<double> getDoubles(const std::string& key, int size, const std::vector<double>& fallback) const;

  // The raw node under `key` (marked as read; null when absent).
  YAML::Node raw(const std::string& key) const
  {
    return get(key);
  }

  // A nested map; `required` false returns an empty reader when the key is absent.
  YamlReader child(const std::string& key, bool required = false) const;
  // Keys of this map in document order.
  std::vector<std::string> keys() const;
  const YAML::Node& node() const
  {
    return node_;
  }
  std::string path(const std::string& key) const
  {
    return prefix_ + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  // Full paths of keys present in this map (and in children read through child()) that were
  // never read.
  std::vector<std::string> unknownKeys() const;

private:
  YAML::Node get(const std::string& key) const;
  YAML::Node require(const std::string& key) const;
  double toDouble(const YAML::Node& n, const std::string& key) const;

  YAML::Node node_;
  std::string context_;
  std::string prefix_;
  std::shared_ptr<std::set<std::string>> used_;  // full key paths read, shared with children
};

// Whether a scalar was written as a quoted string in the document (YAML tag "!").
bool isQuotedString(const YAML::Node& n);

}  // namespace detail
}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_SRC_YAML_READER_H
