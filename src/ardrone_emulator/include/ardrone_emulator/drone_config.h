#ifndef ARDRONE_EMULATOR_DRONE_CONFIG_H
#define ARDRONE_EMULATOR_DRONE_CONFIG_H

#include <map>
#include <string>
#include <vector>

namespace ardrone_emulator
{
// Category of a configuration key (docs/PROTOCOL.md §3.1): COMMON keys are global; the others
// live in the active multiconfig ids (application, user profile, session).
enum class ConfigCategory
{
  kCommon,
  kAppli,
  kUser,
  kSession
};

// The emulated drone's configuration: every `section:key` with its value as text, in the order
// the configuration dump lists them. Knows which keys are read-only and which category each key
// has; the semantics of the values (ranges, side effects) are DroneFirmware's.
class DroneConfig
{
public:
  struct Entry
  {
    std::string key;
    std::string value;
    ConfigCategory category = ConfigCategory::kCommon;
    bool read_only = false;
  };

  DroneConfig() = default;
  explicit DroneConfig(std::vector<Entry> entries);

  bool has(const std::string& key) const;
  // Throws std::out_of_range for an unknown key.
  const Entry& entry(const std::string& key) const;
  const std::string& get(const std::string& key) const;
  // Sets a known key (read-only ones too: the firmware updates them); throws std::out_of_range
  // for an unknown key.
  void set(const std::string& key, const std::string& value);

  // The dump AT*CTRL=4 sends over TCP 5559: "section:key = value" lines, LF-terminated, then the
  // NUL byte that ends the dump.
  std::string dump() const;
  const std::vector<Entry>& entries() const
  {
    return entries_;
  }

private:
  std::vector<Entry> entries_;
  std::map<std::string, size_t> index_;
};

}  // namespace ardrone_emulator

#endif  // ARDRONE_EMULATOR_DRONE_CONFIG_H
