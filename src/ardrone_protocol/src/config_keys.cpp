#include "ardrone_protocol/config_keys.h"

#include <sstream>

namespace ardrone_protocol
{
const char* videoChannelName(int channel)
{
  switch (channel)
  {
    case 0:
      return "front";
    case 1:
      return "bottom";
    case 2:
      return "front with bottom inset";
    case 3:
      return "bottom with front inset";
    default:
      return "unknown";
  }
}

std::string findConfigValue(const std::string& dump, const std::string& key)
{
  std::istringstream lines(dump.substr(0, dump.find('\0')));
  std::string line;
  while (std::getline(lines, line))
  {
    const size_t eq = line.find('=');
    if (eq == std::string::npos || eq == 0)
    {
      continue;
    }
    const size_t kb = line.find_first_not_of(" \t");
    const size_t ke = line.find_last_not_of(" \t", eq - 1);
    if (kb == std::string::npos || ke == std::string::npos || kb > ke || line.compare(kb, ke - kb + 1, key) != 0 ||
        ke - kb + 1 != key.size())
    {
      continue;
    }
    const size_t vb = line.find_first_not_of(" \t", eq + 1);
    if (vb == std::string::npos)
    {
      return "";
    }
    const size_t ve = line.find_last_not_of(" \t\r");
    return line.substr(vb, ve - vb + 1);
  }
  return "";
}

}  // namespace ardrone_protocol
