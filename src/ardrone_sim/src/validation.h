#ifndef ARDRONE_SIM_SRC_VALIDATION_H
#define ARDRONE_SIM_SRC_VALIDATION_H

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ardrone_sim
{
namespace detail
{
// Helpers for Params::validate(): each throws std::invalid_argument "<where>: <name> = <value>
// (<rule>)".
[[noreturn]] inline void fail(const std::string& where, const std::string& name, double value, const char* rule)
{
  std::ostringstream os;
  os << where << ": " << name << " = " << value << " (" << rule << ")";
  throw std::invalid_argument(os.str());
}

inline void requireFinite(const std::string& where, const std::string& name, double value)
{
  if (!std::isfinite(value))
  {
    fail(where, name, value, "must be finite");
  }
}

inline void requirePositive(const std::string& where, const std::string& name, double value)
{
  if (!std::isfinite(value) || value <= 0.0)
  {
    fail(where, name, value, "must be > 0");
  }
}

inline void requireNonNegative(const std::string& where, const std::string& name, double value)
{
  if (!std::isfinite(value) || value < 0.0)
  {
    fail(where, name, value, "must be >= 0");
  }
}

inline void requireRange(const std::string& where, const std::string& name, double value, double lo, double hi,
                         const char* rule)
{
  if (!std::isfinite(value) || value < lo || value > hi)
  {
    fail(where, name, value, rule);
  }
}

}  // namespace detail
}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_SRC_VALIDATION_H
