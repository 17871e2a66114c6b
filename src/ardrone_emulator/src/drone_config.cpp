#include "ardrone_emulator/drone_config.h"

#include <stdexcept>
#include <utility>

namespace ardrone_emulator
{
DroneConfig::DroneConfig(std::vector<Entry> entries) : entries_(std::move(entries))
{
  for (size_t i = 0; i < entries_.size(); ++i)
  {
    if (!index_.emplace(entries_[i].key, i).second)
    {
      throw std::invalid_argument("DroneConfig: key '" + entries_[i].key + "' listed twice");
    }
  }
}

bool DroneConfig::has(const std::string& key) const
{
  return index_.count(key) != 0;
}

const DroneConfig::Entry& DroneConfig::entry(const std::string& key) const
{
  const auto it = index_.find(key);
  if (it == index_.end())
  {
    throw std::out_of_range("DroneConfig: unknown key '" + key + "'");
  }
  return entries_[it->second];
}

const std::string& DroneConfig::get(const std::string& key) const
{
  return entry(key).value;
}

void DroneConfig::set(const std::string& key, const std::string& value)
{
  const auto it = index_.find(key);
  if (it == index_.end())
  {
    throw std::out_of_range("DroneConfig: unknown key '" + key + "'");
  }
  entries_[it->second].value = value;
}

std::string DroneConfig::dump() const
{
  std::string out;
  for (const Entry& e : entries_)
  {
    out += e.key + " = " + e.value + "\n";
  }
  out.push_back('\0');
  return out;
}

}  // namespace ardrone_emulator
