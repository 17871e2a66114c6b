#include "ardrone_common/validation.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace ardrone_common
{
namespace
{
[[noreturn]] void fail(const std::string& name, const std::string& rule, double value)
{
  std::ostringstream os;
  os << name << " must be " << rule << ", got " << std::setprecision(12) << value;
  throw std::invalid_argument(os.str());
}

std::string bound(double v)
{
  std::ostringstream os;
  os << std::setprecision(12) << v;
  return os.str();
}
}  // namespace

void require(bool ok, const std::string& message)
{
  if (!ok)
  {
    throw std::invalid_argument(message);
  }
}

void requireFinite(const std::string& name, double value)
{
  if (!std::isfinite(value))
  {
    fail(name, "finite", value);
  }
}

void requirePositive(const std::string& name, double value)
{
  if (!(std::isfinite(value) && value > 0.0))
  {
    fail(name, "> 0 and finite", value);
  }
}

void requireNonNegative(const std::string& name, double value)
{
  if (!(std::isfinite(value) && value >= 0.0))
  {
    fail(name, ">= 0 and finite", value);
  }
}

void requireRange(const std::string& name, double value, double lo, double hi, const std::string& unit)
{
  if (!(std::isfinite(value) && value >= lo && value <= hi))
  {
    fail(name, "in [" + bound(lo) + ", " + bound(hi) + "]" + (unit.empty() ? "" : " " + unit), value);
  }
}

void requireFraction(const std::string& name, double value)
{
  if (!(std::isfinite(value) && value > 0.0 && value <= 1.0))
  {
    fail(name, "in (0, 1]", value);
  }
}

void requirePositiveOrInfinite(const std::string& name, double value)
{
  if (!(value > 0.0))
  {
    fail(name, "> 0 (.inf for none)", value);
  }
}

void requireWhole(const std::string& name, double value, double lo, double hi)
{
  if (!(std::isfinite(value) && value >= lo && value <= hi && value == std::floor(value)))
  {
    fail(name, "a whole number in [" + bound(lo) + ", " + bound(hi) + "]", value);
  }
}

void requireNonEmpty(const std::string& name, const std::string& value)
{
  if (value.empty())
  {
    throw std::invalid_argument(name + " must not be empty");
  }
}

void requireFrameId(const std::string& name, const std::string& frame_id)
{
  if (frame_id.empty() || frame_id.front() == '/' || frame_id.find(' ') != std::string::npos)
  {
    throw std::invalid_argument(name + " must be a tf frame id without leading '/' or spaces, got '" + frame_id + "'");
  }
}

void requireUnitQuaternion(const std::string& name, const std::array<double, 4>& xyzw, double tolerance)
{
  double norm_sq = 0.0;
  for (double v : xyzw)
  {
    requireFinite(name, v);
    norm_sq += v * v;
  }
  if (std::abs(std::sqrt(norm_sq) - 1.0) > tolerance)
  {
    fail(name, "a unit quaternion (x, y, z, w); its norm", std::sqrt(norm_sq));
  }
}

}  // namespace ardrone_common
