#ifndef ARDRONE_COMMON_VALIDATION_H
#define ARDRONE_COMMON_VALIDATION_H

#include <array>
#include <string>

namespace ardrone_common
{
// Checks for Params::validate(). Each throws std::invalid_argument "<name> must be <rule>, got <value>", naming
// the parameter so that the message points at the key to fix.

// Throws std::invalid_argument(message) unless ok.
void require(bool ok, const std::string& message);
void requireFinite(const std::string& name, double value);
// > 0 and finite.
void requirePositive(const std::string& name, double value);
// >= 0 and finite.
void requireNonNegative(const std::string& name, double value);
// Finite and lo <= value <= hi; `unit` (if any) follows the bounds in the message.
void requireRange(const std::string& name, double value, double lo, double hi, const std::string& unit = "");
// Finite and 0 < value <= 1.
void requireFraction(const std::string& name, double value);
// > 0; +infinity allowed (a gate in sigmas where .inf means "no gate").
void requirePositiveOrInfinite(const std::string& name, double value);
// A whole number in [lo, hi] (counts kept in doubles).
void requireWhole(const std::string& name, double value, double lo, double hi);
// Not empty.
void requireNonEmpty(const std::string& name, const std::string& value);
// A tf frame id: not empty, no leading '/', no spaces.
void requireFrameId(const std::string& name, const std::string& frame_id);
// Finite components whose norm is 1 within tolerance (x, y, z, w).
void requireUnitQuaternion(const std::string& name, const std::array<double, 4>& xyzw, double tolerance = 1e-3);

}  // namespace ardrone_common

#endif  // ARDRONE_COMMON_VALIDATION_H
