#ifndef ARDRONE_COMMON_PARAM_SCHEMA_H
#define ARDRONE_COMMON_PARAM_SCHEMA_H

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace ardrone_common
{
// A configuration that cannot be used: what() is "<context>: key '<key>' <reason>"; key() and reason() give the
// parts (the ROS reader re-words the message with the parameter's full name).
class ParamError : public std::invalid_argument
{
public:
  ParamError(const std::string& context, const std::string& key, const std::string& reason);
  // An error whose message is given whole (the ROS reader's "parameter /ns/key must be ...").
  static ParamError withMessage(const std::string& message, const std::string& key, const std::string& reason);

  const std::string& key() const
  {
    return key_;
  }
  const std::string& reason() const
  {
    return reason_;
  }

private:
  struct Whole
  {
  };
  ParamError(Whole, const std::string& message, const std::string& key, const std::string& reason);

  std::string key_;
  std::string reason_;
};

// The type of a key as the configuration writes it.
enum class ParamType
{
  kNumber,      // a double (an integer is accepted)
  kInteger,     // a whole number (int, int64_t, or uint64_t)
  kBool,        // true / false
  kString,      // any scalar; a number is accepted as its text
  kNumberList,  // a list of numbers (fixed size for std::array and Eigen vectors)
  kIntegerList  // a list of whole numbers
};

// What was declared about one key: enough to check a value and to document it.
struct ParamInfo
{
  std::string key;  // full path, levels joined by the schema's separator
  ParamType type = ParamType::kNumber;
  std::string unit;          // "m", "rad/s", "mm" ... ("" = none)
  std::string doc;           // one sentence: meaning
  std::string default_text;  // the bound field's value when declared, in the file's units
  bool required = false;     // no safe default: must be given
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  bool allow_infinite = false;       // numbers: .inf / -.inf accepted (range still applies)
  std::size_t list_size = 0;         // lists: required length (0 = any)
  std::vector<std::string> choices;  // strings: the accepted values (empty = any)
  double scale = 1.0;                // field value = file value * scale (unit conversion, e.g. mm -> m)

  // The range as text ("> 0", "in [1, 200]", ""); used in messages.
  std::string rangeText() const;
};

// One place where every key of a component is declared once: its type (from the field it is bound to), default
// (the field's value when declared), unit, range and meaning. The schema reads a YAML map (a file, or the ROS
// parameter namespace converted by ardrone_common_ros) into the bound fields, refusing a missing required key, a
// mistyped value or a value out of range with a ParamError naming the key, and returns the keys it does not know
// so that the caller can warn about them. The schema holds references to the fields: it lives no longer than them.
//
//   EkfParams p;
//   ParamSchema s("ardrone_ekf");
//   s.add("history_length_s", p.history_length_s).unit("s").above(0.0).max(60.0).doc("late-fix history");
//   s.add("initial_pose", p.initial_pose).required().doc("x, y, z, yaw of base_link in map");
//   for (const std::string& key : s.readFile("config/ekf.yaml")) std::cerr << "unknown key " << key << "\n";
class ParamSchema
{
public:
  // Declaration of one key, returned by add() so that its properties can be chained.
  class Entry
  {
  public:
    Entry& unit(const std::string& u);
    Entry& doc(const std::string& d);
    Entry& required();
    Entry& min(double lo);               // value >= lo
    Entry& above(double lo);             // value > lo
    Entry& max(double hi);               // value <= hi
    Entry& below(double hi);             // value < hi
    Entry& range(double lo, double hi);  // lo <= value <= hi
    Entry& allowInfinite();              // numbers: .inf is a value (e.g. "no gate")
    Entry& oneOf(const std::vector<std::string>& choices);
    // The file gives the value in another unit: field = file value * s (and the default is shown divided by s).
    Entry& scale(double s);

    const ParamInfo& info() const
    {
      return info_;
    }

  private:
    friend class ParamSchema;
    using ReadFn = std::function<void(const YAML::Node&, const ParamInfo&, const ParamSchema&)>;
    using CheckFn = std::function<void(const ParamInfo&, const ParamSchema&)>;
    using ShowFn = std::function<std::string(const ParamInfo&)>;
    Entry(ParamInfo info, ReadFn read, CheckFn check, ShowFn show);

    ParamInfo info_;
    ReadFn read_;    // parses, checks and assigns a present value
    CheckFn check_;  // checks the field's current value
    ShowFn show_;    // the field's current value as text, in the file's units
  };

  // `context` starts every message ("ardrone_ekf parameters"). `separator` joins the levels of nested keys:
  // '/' as rosparam writes them (controller/velocity_kp), or '.' (noise.velocity.sigma).
  explicit ParamSchema(std::string context, char separator = '/');
  ParamSchema(const ParamSchema&) = delete;
  ParamSchema& operator=(const ParamSchema&) = delete;
  ParamSchema(ParamSchema&&) = default;
  ParamSchema& operator=(ParamSchema&&) = default;

  Entry& add(const std::string& key, double& field);
  Entry& add(const std::string& key, int& field);
  Entry& add(const std::string& key, int64_t& field);
  Entry& add(const std::string& key, uint64_t& field);
  Entry& add(const std::string& key, bool& field);
  Entry& add(const std::string& key, std::string& field);
  Entry& add(const std::string& key, std::vector<double>& field);  // a list of any length
  Entry& add(const std::string& key, Eigen::Vector3d& field);
  template <std::size_t N>
  Entry& add(const std::string& key, std::array<double, N>& field)
  {
    return addDoubles(key, field.data(), N);
  }
  template <std::size_t N>
  Entry& add(const std::string& key, std::array<int, N>& field)
  {
    return addInts(key, field.data(), N);
  }

  // Keys (or sub-trees) under the namespace that other code reads: never reported as unknown.
  ParamSchema& ignore(const std::string& key);

  // Reads a YAML map (null = empty map) into the bound fields. Throws ParamError naming the key for a missing
  // required key, a wrong type, a value out of range, or a nested level that is not a map. Keys present but not
  // declared are returned as full paths (an unknown sub-map leaf by leaf), sorted.
  std::vector<std::string> read(const YAML::Node& root) const;
  // The same from YAML text; a parse error throws ParamError (key "").
  std::vector<std::string> readText(const std::string& yaml_text) const;
  // The same from a file; every message starts with the path. An unreadable file throws ParamError.
  std::vector<std::string> readFile(const std::string& path) const;

  // Checks the bound fields' current values against the declared types and ranges (for Params::validate()):
  // throws ParamError naming the first bad key.
  void check() const;

  // Every declaration, in declaration order.
  std::vector<ParamInfo> params() const;
  std::vector<std::string> keys() const;
  const ParamInfo* find(const std::string& key) const;
  const std::string& context() const
  {
    return context_;
  }
  char separator() const
  {
    return separator_;
  }
  // One line per key: "key (type, unit, range, default D): doc" — for READMEs and --help.
  std::string describe() const;

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

private:
  Entry& push(ParamInfo info, Entry::ReadFn read, Entry::CheckFn check, Entry::ShowFn show);
  Entry& addDoubles(const std::string& key, double* data, std::size_t n);
  Entry& addInts(const std::string& key, int* data, std::size_t n);
  std::vector<std::string> split(const std::string& key) const;
  void listUnknown(const YAML::Node& node, const std::string& prefix, std::vector<std::string>* out) const;

  std::string context_;
  char separator_;
  std::vector<std::unique_ptr<Entry>> entries_;
  std::vector<std::string> ignored_;
};

// Whether a scalar was written as a quoted string ("5", '5'): such a scalar is a string, never a number or a bool.
bool isQuotedString(const YAML::Node& node);

}  // namespace ardrone_common

#endif  // ARDRONE_COMMON_PARAM_SCHEMA_H
