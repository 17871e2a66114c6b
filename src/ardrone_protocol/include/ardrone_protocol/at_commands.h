#ifndef ARDRONE_PROTOCOL_AT_COMMANDS_H
#define ARDRONE_PROTOCOL_AT_COMMANDS_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ardrone_protocol
{
// IEEE-754 bit pattern of a float32 reinterpreted as int32, the way AT commands carry floats
// (docs/PROTOCOL.md §1.5): -0.8f -> -1085485875.
int32_t floatAsInt32(float value);
// Inverse of floatAsInt32.
float int32AsFloat(int32_t bits);

// AT*REF input word (docs/PROTOCOL.md §2.2): the SDK's always-set base bits, plus START
// (take off / stay flying) and SELECT (emergency toggle).
constexpr uint32_t kRefBase = 0x11540000u;
constexpr uint32_t kRefSelectBit = 1u << 8;
constexpr uint32_t kRefStartBit = 1u << 9;
// REF word for the START and SELECT bits: land 290717696, take off 290718208, emergency 290717952.
constexpr uint32_t refWord(bool start, bool select)
{
  return kRefBase | (start ? kRefStartBit : 0u) | (select ? kRefSelectBit : 0u);
}

// AT*PCMD flag bits (docs/PROTOCOL.md §2.3).
constexpr int32_t kPcmdProgressive = 1 << 0;
constexpr int32_t kPcmdCombinedYaw = 1 << 1;
constexpr int32_t kPcmdMagneto = 1 << 2;

// AT*CTRL modes (docs/PROTOCOL.md §2.4).
constexpr int kCtrlNoControl = 0;
constexpr int kCtrlConfigGet = 4;
constexpr int kCtrlAck = 5;
constexpr int kCtrlCustomConfigGet = 6;

// Maximum AT datagram size; a longer datagram is rejected whole by the drone (docs/PROTOCOL.md §1.5).
constexpr size_t kMaxAtDatagramBytes = 1024;

// Progressive command: every value is a fraction in [-1, 1] of the drone's configured maximum
// (roll/pitch of control:euler_angle_max, gaz of control_vz_max, yaw of control_yaw). Drone axes:
// negative pitch = nose down = forward, negative roll = bank left, negative yaw = turn left.
struct PcmdArgs
{
  int32_t flag = 0;
  float roll = 0.0f;
  float pitch = 0.0f;
  float gaz = 0.0f;
  float yaw = 0.0f;
  // AT*PCMD_MAG only: controller heading and its accuracy, normalised to [-1, 1].
  float psi = 0.0f;
  float psi_accuracy = 0.0f;
};

// A geometry_msgs/Twist as ardrone_autonomy reads it (docs/PROTOCOL.md §7.3), without ROS types.
struct VelocityCommand
{
  double linear_x = 0.0;
  double linear_y = 0.0;
  double linear_z = 0.0;
  double angular_x = 0.0;
  double angular_y = 0.0;
  double angular_z = 0.0;
};

// True when every field of the command is finite.
bool isFinite(const VelocityCommand& cmd);

// The hover threshold of ardrone_autonomy's cmd_vel (docs/PROTOCOL.md §7.3): a component counts as
// zero when its magnitude is strictly below 1e-6.
constexpr double kHoverEpsilon = 1e-6;

// The hover rule, the one both the driver and the emulator's simulator apply: auto-hover when
// |linear.x|, |linear.y|, |linear.z| and |angular.z| are all < kHoverEpsilon and angular.x and
// angular.y are exactly zero (a non-zero angular.x or .y asks for zero tilt without hover).
bool isHoverCommand(const VelocityCommand& cmd);

// ardrone_autonomy's cmd_vel -> PCMD mapping: each field clamped to [-1, 1]; roll = -linear.y,
// pitch = -linear.x, gaz = linear.z, yaw = -angular.z; hover (flag 0, all zero) under
// isHoverCommand(); otherwise flag 1 (progressive, combined yaw off). The caller must reject
// non-finite commands first (isFinite).
PcmdArgs cmdVelToPcmd(const VelocityCommand& cmd);

// A hover PCMD (flag 0, zero tilt and rates).
PcmdArgs hoverPcmd();

// Formats AT commands, each terminated by CR, with one increasing sequence number per command
// (starting at 1, which resets the drone's counter). Strings may not contain '"', CR or LF;
// formatting such a string throws std::invalid_argument.
class AtEncoder
{
public:
  explicit AtEncoder(uint32_t first_sequence = 1);

  std::string ref(bool start, bool select);
  std::string refRaw(uint32_t input);
  std::string pcmd(const PcmdArgs& args);
  std::string pcmdMag(const PcmdArgs& args);
  std::string ftrim();
  // Device 0 = magnetometer.
  std::string calib(int device);
  std::string config(const std::string& key, const std::string& value);
  // Multiconfig ids (8 lowercase hex digits each), sent right before a CONFIG that needs them.
  std::string configIds(const std::string& session_id, const std::string& user_id, const std::string& application_id);
  std::string comwdg();
  // AT*CTRL=seq,mode,0
  std::string ctrl(int mode);
  // LED animation id (docs/PROTOCOL.md §2.5), frequency in Hz (sent as float bits), duration in s.
  std::string led(int animation, float frequency_hz, int duration_s);
  // Flight animation id and duration in ms.
  std::string anim(int animation, int duration_ms);

  uint32_t nextSequence() const
  {
    return next_sequence_;
  }
  void resetSequence(uint32_t first_sequence = 1)
  {
    next_sequence_ = first_sequence;
  }

private:
  std::string start(const char* name);
  uint32_t next_sequence_;
};

// Packs commands into as few datagrams as possible, in order, each at most max_bytes long; a
// command is never split. Throws std::invalid_argument if one command alone is longer than max_bytes.
std::vector<std::string> packDatagrams(const std::vector<std::string>& commands,
                                       size_t max_bytes = kMaxAtDatagramBytes);

// One argument of a parsed AT command: the text between commas, with the quotes of a string
// argument removed (quoted = true).
struct AtArgument
{
  std::string text;
  bool quoted = false;
};

// One parsed AT command, e.g. AT*PCMD=5,1,0,0,0,0 -> name "PCMD", sequence 5, five arguments.
struct AtCommand
{
  std::string name;
  uint32_t sequence = 0;
  std::vector<AtArgument> args;
};

// Why the parser dropped a datagram or a command.
enum class AtParseError : int
{
  kDatagramTooLong = 0,  // datagram > 1024 bytes: the drone rejects it whole
  kMissingPrefix,        // command does not start with "AT*"
  kMissingTerminator,    // trailing bytes without a CR
  kUnknownCommand,       // name not in the command set this suite speaks
  kBadSequence,          // sequence number missing, not decimal or out of range
  kBadArgument,          // argument count or type wrong for the command
  kUnterminatedString,   // a quoted argument without its closing quote
  kCount
};
const char* toString(AtParseError error);

// Parses AT datagrams the way the drone reads them (for the emulator and the tests): commands end
// with CR, arguments are comma-separated, strings are quoted, floats travel as int32 bit patterns.
// Every malformed command is counted by reason and dropped; the rest of the datagram is kept.
class AtParser
{
public:
  std::vector<AtCommand> parse(const uint8_t* data, size_t size);
  std::vector<AtCommand> parse(const std::string& datagram);

  uint64_t errorCount(AtParseError error) const
  {
    return errors_[static_cast<size_t>(error)];
  }
  uint64_t totalErrors() const;
  uint64_t commandsParsed() const
  {
    return commands_parsed_;
  }

private:
  bool parseOne(const std::string& text, AtCommand& out);
  void count(AtParseError error)
  {
    ++errors_[static_cast<size_t>(error)];
  }

  std::array<uint64_t, static_cast<size_t>(AtParseError::kCount)> errors_{};
  uint64_t commands_parsed_ = 0;
};

// Typed views of parsed commands. Each returns false (leaving the output untouched) when the
// command is not of that name or its arguments do not convert.
bool argInt(const AtCommand& cmd, size_t index, int32_t& value);
bool argFloat(const AtCommand& cmd, size_t index, float& value);
bool decodeRef(const AtCommand& cmd, uint32_t& input);
bool decodePcmd(const AtCommand& cmd, PcmdArgs& args);
bool decodeConfig(const AtCommand& cmd, std::string& key, std::string& value);
bool decodeCtrl(const AtCommand& cmd, int& mode);

// ardrone_autonomy's LedAnim service type (taken modulo 14) -> the SDK's LED animation id.
int ledServiceTypeToAnimation(int service_type);
// Default duration in ms of a flight animation id 0..19; -1 for an unknown id.
int flightAnimationDefaultDurationMs(int animation);

// CRC-32 (IEEE 802.3, reflected, as zlib) of a string, used for multiconfig ids.
uint32_t crc32(const std::string& text);
// 8 lowercase hex digits, the multiconfig id format.
std::string toConfigId(uint32_t value);

}  // namespace ardrone_protocol

#endif  // ARDRONE_PROTOCOL_AT_COMMANDS_H
