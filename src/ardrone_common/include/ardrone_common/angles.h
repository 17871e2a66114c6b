#ifndef ARDRONE_COMMON_ANGLES_H
#define ARDRONE_COMMON_ANGLES_H

#include <cmath>

namespace ardrone_common
{
constexpr double kPi = 3.14159265358979323846;

// The angle wrapped into (-pi, pi] (rad); a non-finite angle is returned unchanged.
inline double wrapAngle(double a_rad)
{
  if (!std::isfinite(a_rad))
  {
    return a_rad;
  }
  double w = std::remainder(a_rad, 2.0 * kPi);  // [-pi, pi]
  if (w <= -kPi)
  {
    w += 2.0 * kPi;
  }
  return w;
}

// The shortest signed rotation from `from_rad` to `to_rad`, in (-pi, pi] (rad).
inline double angleDiff(double to_rad, double from_rad)
{
  return wrapAngle(to_rad - from_rad);
}

constexpr double degToRad(double deg)
{
  return deg * kPi / 180.0;
}

constexpr double radToDeg(double rad)
{
  return rad * 180.0 / kPi;
}

}  // namespace ardrone_common

#endif  // ARDRONE_COMMON_ANGLES_H
