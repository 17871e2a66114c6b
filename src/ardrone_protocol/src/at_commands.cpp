#include "ardrone_protocol/at_commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace ardrone_protocol
{
namespace
{
// Argument signature of every command the suite speaks: i = int, f = float bits, s = quoted string.
struct CommandSpec
{
  const char* name;
  const char* signature;
};

constexpr CommandSpec kCommandSpecs[] = {
    {"REF", "i"},          {"PCMD", "iffff"}, {"PCMD_MAG", "iffffff"}, {"FTRIM", ""},  {"CALIB", "i"}, {"CONFIG", "ss"},
    {"CONFIG_IDS", "sss"}, {"COMWDG", ""},    {"CTRL", "ii"},          {"LED", "ifi"}, {"ANIM", "ii"},
};

const CommandSpec* findSpec(const std::string& name)
{
  for (const CommandSpec& spec : kCommandSpecs)
  {
    if (name == spec.name)
    {
      return &spec;
    }
  }
  return nullptr;
}

void checkString(const std::string& text)
{
  if (text.find_first_of("\"\r\n") != std::string::npos)
  {
    throw std::invalid_argument("AT string argument may not contain '\"', CR or LF: " + text);
  }
}

// Strict decimal int parse (optional leading '-'), range-checked into [lo, hi].
bool parseDecimal(const std::string& text, int64_t lo, int64_t hi, int64_t& value)
{
  if (text.empty() || text.size() > 11)
  {
    return false;
  }
  size_t i = 0;
  bool negative = false;
  if (text[0] == '-')
  {
    negative = true;
    i = 1;
    if (text.size() == 1)
    {
      return false;
    }
  }
  int64_t v = 0;
  for (; i < text.size(); ++i)
  {
    if (text[i] < '0' || text[i] > '9')
    {
      return false;
    }
    v = v * 10 + (text[i] - '0');
  }
  v = negative ? -v : v;
  if (v < lo || v > hi)
  {
    return false;
  }
  value = v;
  return true;
}

// Splits the text after "seq" into arguments, honouring quotes (a quoted value may hold commas).
bool splitArguments(const std::string& text, std::vector<AtArgument>& args, bool& unterminated)
{
  unterminated = false;
  size_t i = 0;
  while (i <= text.size())
  {
    AtArgument arg;
    if (i < text.size() && text[i] == '"')
    {
      const size_t close = text.find('"', i + 1);
      if (close == std::string::npos)
      {
        unterminated = true;
        return false;
      }
      arg.text = text.substr(i + 1, close - i - 1);
      arg.quoted = true;
      i = close + 1;
      if (i < text.size() && text[i] != ',')
      {
        return false;
      }
    }
    else
    {
      const size_t comma = text.find(',', i);
      const size_t end = comma == std::string::npos ? text.size() : comma;
      arg.text = text.substr(i, end - i);
      if (arg.text.find('"') != std::string::npos)
      {
        return false;
      }
      i = end;
    }
    args.push_back(arg);
    if (i >= text.size())
    {
      break;
    }
    ++i;  // skip the comma
    if (i == text.size())
    {
      return false;  // trailing comma
    }
  }
  return true;
}

bool matchesSignature(const std::vector<AtArgument>& args, const char* signature)
{
  const size_t n = std::strlen(signature);
  if (args.size() != n)
  {
    return false;
  }
  for (size_t i = 0; i < n; ++i)
  {
    int64_t unused = 0;
    if (signature[i] == 's')
    {
      if (!args[i].quoted)
      {
        return false;
      }
    }
    else if (args[i].quoted || !parseDecimal(args[i].text, std::numeric_limits<int32_t>::min(),
                                             std::numeric_limits<int32_t>::max(), unused))
    {
      return false;
    }
  }
  return true;
}

// Clamped to [-1, 1]; -0 becomes +0 so that a zero travels as "0", not as -2147483648.
float clampUnit(double v)
{
  if (v == 0.0)
  {
    return 0.0f;
  }
  return static_cast<float>(std::min(1.0, std::max(-1.0, v)));
}
}  // namespace

int32_t floatAsInt32(float value)
{
  int32_t bits = 0;
  static_assert(sizeof(bits) == sizeof(value), "float must be 32 bits");
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

float int32AsFloat(int32_t bits)
{
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

bool isFinite(const VelocityCommand& cmd)
{
  return std::isfinite(cmd.linear_x) && std::isfinite(cmd.linear_y) && std::isfinite(cmd.linear_z) &&
         std::isfinite(cmd.angular_x) && std::isfinite(cmd.angular_y) && std::isfinite(cmd.angular_z);
}

PcmdArgs hoverPcmd()
{
  return PcmdArgs{};
}

bool isHoverCommand(const VelocityCommand& cmd)
{
  return std::fabs(cmd.linear_x) < kHoverEpsilon && std::fabs(cmd.linear_y) < kHoverEpsilon &&
         std::fabs(cmd.linear_z) < kHoverEpsilon && std::fabs(cmd.angular_z) < kHoverEpsilon && cmd.angular_x == 0.0 &&
         cmd.angular_y == 0.0;
}

PcmdArgs cmdVelToPcmd(const VelocityCommand& cmd)
{
  if (isHoverCommand(cmd))
  {
    return hoverPcmd();
  }
  PcmdArgs out;
  out.flag = kPcmdProgressive;
  out.roll = clampUnit(-cmd.linear_y);
  out.pitch = clampUnit(-cmd.linear_x);
  out.gaz = clampUnit(cmd.linear_z);
  out.yaw = clampUnit(-cmd.angular_z);
  return out;
}

AtEncoder::AtEncoder(uint32_t first_sequence) : next_sequence_(first_sequence) {}

std::string AtEncoder::start(const char* name)
{
  std::string out = "AT*";
  out += name;
  out += '=';
  out += std::to_string(next_sequence_++);
  return out;
}

std::string AtEncoder::ref(bool start_bit, bool select_bit)
{
  return refRaw(refWord(start_bit, select_bit));
}

std::string AtEncoder::refRaw(uint32_t input)
{
  return start("REF") + ',' + std::to_string(static_cast<int32_t>(input)) + '\r';
}

std::string AtEncoder::pcmd(const PcmdArgs& a)
{
  return start("PCMD") + ',' + std::to_string(a.flag) + ',' + std::to_string(floatAsInt32(a.roll)) + ',' +
         std::to_string(floatAsInt32(a.pitch)) + ',' + std::to_string(floatAsInt32(a.gaz)) + ',' +
         std::to_string(floatAsInt32(a.yaw)) + '\r';
}

std::string AtEncoder::pcmdMag(const PcmdArgs& a)
{
  return start("PCMD_MAG") + ',' + std::to_string(a.flag) + ',' + std::to_string(floatAsInt32(a.roll)) + ',' +
         std::to_string(floatAsInt32(a.pitch)) + ',' + std::to_string(floatAsInt32(a.gaz)) + ',' +
         std::to_string(floatAsInt32(a.yaw)) + ',' + std::to_string(floatAsInt32(a.psi)) + ',' +
         std::to_string(floatAsInt32(a.psi_accuracy)) + '\r';
}

std::string AtEncoder::ftrim()
{
  return start("FTRIM") + '\r';
}

std::string AtEncoder::calib(int device)
{
  return start("CALIB") + ',' + std::to_string(device) + '\r';
}

std::string AtEncoder::config(const std::string& key, const std::string& value)
{
  checkString(key);
  checkString(value);
  return start("CONFIG") + ",\"" + key + "\",\"" + value + "\"\r";
}

std::string AtEncoder::configIds(const std::string& session_id, const std::string& user_id,
                                 const std::string& application_id)
{
  checkString(session_id);
  checkString(user_id);
  checkString(application_id);
  return start("CONFIG_IDS") + ",\"" + session_id + "\",\"" + user_id + "\",\"" + application_id + "\"\r";
}

std::string AtEncoder::comwdg()
{
  return start("COMWDG") + '\r';
}

std::string AtEncoder::ctrl(int mode)
{
  return start("CTRL") + ',' + std::to_string(mode) + ",0\r";
}

std::string AtEncoder::led(int animation, float frequency_hz, int duration_s)
{
  return start("LED") + ',' + std::to_string(animation) + ',' + std::to_string(floatAsInt32(frequency_hz)) + ',' +
         std::to_string(duration_s) + '\r';
}

std::string AtEncoder::anim(int animation, int duration_ms)
{
  return start("ANIM") + ',' + std::to_string(animation) + ',' + std::to_string(duration_ms) + '\r';
}

std::vector<std::string> packDatagrams(const std::vector<std::string>& commands, size_t max_bytes)
{
  std::vector<std::string> datagrams;
  std::string current;
  for (const std::string& cmd : commands)
  {
    if (cmd.size() > max_bytes)
    {
      throw std::invalid_argument("AT command of " + std::to_string(cmd.size()) + " bytes exceeds the " +
                                  std::to_string(max_bytes) + "-byte datagram limit");
    }
    if (current.size() + cmd.size() > max_bytes)
    {
      datagrams.push_back(current);
      current.clear();
    }
    current += cmd;
  }
  if (!current.empty())
  {
    datagrams.push_back(current);
  }
  return datagrams;
}

const char* toString(AtParseError error)
{
  switch (error)
  {
    case AtParseError::kDatagramTooLong:
      return "datagram_too_long";
    case AtParseError::kMissingPrefix:
      return "missing_prefix";
    case AtParseError::kMissingTerminator:
      return "missing_terminator";
    case AtParseError::kUnknownCommand:
      return "unknown_command";
    case AtParseError::kBadSequence:
      return "bad_sequence";
    case AtParseError::kBadArgument:
      return "bad_argument";
    case AtParseError::kUnterminatedString:
      return "unterminated_string";
    case AtParseError::kCount:
      break;
  }
  return "unknown";
}

uint64_t AtParser::totalErrors() const
{
  uint64_t total = 0;
  for (uint64_t n : errors_)
  {
    total += n;
  }
  return total;
}

std::vector<AtCommand> AtParser::parse(const std::string& datagram)
{
  return parse(reinterpret_cast<const uint8_t*>(datagram.data()), datagram.size());
}

std::vector<AtCommand> AtParser::parse(const uint8_t* data, size_t size)
{
  std::vector<AtCommand> out;
  if (size > kMaxAtDatagramBytes)
  {
    count(AtParseError::kDatagramTooLong);
    return out;
  }
  size_t begin = 0;
  while (begin < size)
  {
    const uint8_t* cr = static_cast<const uint8_t*>(std::memchr(data + begin, '\r', size - begin));
    if (cr == nullptr)
    {
      count(AtParseError::kMissingTerminator);
      break;
    }
    const size_t end = static_cast<size_t>(cr - data);
    const std::string text(reinterpret_cast<const char*>(data + begin), end - begin);
    begin = end + 1;
    AtCommand cmd;
    if (parseOne(text, cmd))
    {
      ++commands_parsed_;
      out.push_back(std::move(cmd));
    }
  }
  return out;
}

bool AtParser::parseOne(const std::string& text, AtCommand& out)
{
  if (text.compare(0, 3, "AT*") != 0)
  {
    count(AtParseError::kMissingPrefix);
    return false;
  }
  const size_t eq = text.find('=', 3);
  if (eq == std::string::npos)
  {
    // Every command carries at least a sequence number.
    count(findSpec(text.substr(3)) ? AtParseError::kBadSequence : AtParseError::kUnknownCommand);
    return false;
  }
  out.name = text.substr(3, eq - 3);
  const CommandSpec* spec = findSpec(out.name);
  if (spec == nullptr)
  {
    count(AtParseError::kUnknownCommand);
    return false;
  }
  const size_t comma = text.find(',', eq + 1);
  const std::string seq_text = text.substr(eq + 1, comma == std::string::npos ? std::string::npos : comma - eq - 1);
  int64_t seq = 0;
  if (!parseDecimal(seq_text, 0, std::numeric_limits<uint32_t>::max(), seq))
  {
    count(AtParseError::kBadSequence);
    return false;
  }
  out.sequence = static_cast<uint32_t>(seq);
  if (comma != std::string::npos)
  {
    bool unterminated = false;
    if (!splitArguments(text.substr(comma + 1), out.args, unterminated))
    {
      count(unterminated ? AtParseError::kUnterminatedString : AtParseError::kBadArgument);
      return false;
    }
  }
  if (!matchesSignature(out.args, spec->signature))
  {
    count(AtParseError::kBadArgument);
    return false;
  }
  return true;
}

bool argInt(const AtCommand& cmd, size_t index, int32_t& value)
{
  int64_t v = 0;
  if (index >= cmd.args.size() || cmd.args[index].quoted ||
      !parseDecimal(cmd.args[index].text, std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max(), v))
  {
    return false;
  }
  value = static_cast<int32_t>(v);
  return true;
}

bool argFloat(const AtCommand& cmd, size_t index, float& value)
{
  int32_t bits = 0;
  if (!argInt(cmd, index, bits))
  {
    return false;
  }
  value = int32AsFloat(bits);
  return true;
}

bool decodeRef(const AtCommand& cmd, uint32_t& input)
{
  int32_t v = 0;
  if (cmd.name != "REF" || !argInt(cmd, 0, v))
  {
    return false;
  }
  input = static_cast<uint32_t>(v);
  return true;
}

bool decodePcmd(const AtCommand& cmd, PcmdArgs& args)
{
  const bool mag = cmd.name == "PCMD_MAG";
  if (!mag && cmd.name != "PCMD")
  {
    return false;
  }
  PcmdArgs a;
  if (!argInt(cmd, 0, a.flag) || !argFloat(cmd, 1, a.roll) || !argFloat(cmd, 2, a.pitch) || !argFloat(cmd, 3, a.gaz) ||
      !argFloat(cmd, 4, a.yaw))
  {
    return false;
  }
  if (mag && (!argFloat(cmd, 5, a.psi) || !argFloat(cmd, 6, a.psi_accuracy)))
  {
    return false;
  }
  args = a;
  return true;
}

bool decodeConfig(const AtCommand& cmd, std::string& key, std::string& value)
{
  if (cmd.name != "CONFIG" || cmd.args.size() != 2 || !cmd.args[0].quoted || !cmd.args[1].quoted)
  {
    return false;
  }
  key = cmd.args[0].text;
  value = cmd.args[1].text;
  return true;
}

bool decodeCtrl(const AtCommand& cmd, int& mode)
{
  int32_t v = 0;
  if (cmd.name != "CTRL" || !argInt(cmd, 0, v))
  {
    return false;
  }
  mode = v;
  return true;
}

int ledServiceTypeToAnimation(int service_type)
{
  // ardrone_autonomy exposes 14 of the SDK's 21 animations and renumbers the last three.
  static constexpr int kMap[14] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 18, 19, 20};
  const int t = ((service_type % 14) + 14) % 14;
  return kMap[t];
}

int flightAnimationDefaultDurationMs(int animation)
{
  // MAYDAY_TIMEOUT of the SDK (docs/PROTOCOL.md §2.5).
  static constexpr int kDurations[20] = {1000, 1000, 1000, 1000, 1000, 1000, 5000, 5000, 2000, 5000,
                                         5000, 5000, 5000, 5000, 5000, 5000, 15,   15,   15,   15};
  if (animation < 0 || animation >= 20)
  {
    return -1;
  }
  return kDurations[animation];
}

uint32_t crc32(const std::string& text)
{
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char c : text)
  {
    crc ^= c;
    for (int k = 0; k < 8; ++k)
    {
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
  }
  return ~crc;
}

std::string toConfigId(uint32_t value)
{
  char buf[9];
  std::snprintf(buf, sizeof(buf), "%08x", value);
  return std::string(buf);
}

}  // namespace ardrone_protocol
