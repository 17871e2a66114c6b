#ifndef ARDRONE_SIM_SONAR_H
#define ARDRONE_SIM_SONAR_H

#include <vector>

#include <Eigen/Geometry>

#include "ardrone_sim/world.h"

namespace ardrone_sim
{
// The sonar of section 3.1.2: one trace along the beam, then `rings` cones of `traces_per_ring`
// traces each, out to cone_half_angle_rad; the reading is the minimum range over the traces. A
// trace whose angle to the surface normal exceeds max_incidence_rad (alpha_maxIncidence, e.g. a
// grazing hit on a box side) returns nothing, as does a range outside [min_range_m, max_range_m].
struct SonarParams
{
  double rate_hz = 25.0;  // pic:ultrasound_freq 8 = 25 Hz
  double cone_half_angle_rad = 0.26;
  int rings = 2;
  int traces_per_ring = 8;
  double max_incidence_rad = 1.0;
  double min_range_m = 0.0;
  double max_range_m = 6.0;

  void validate() const;
};

struct SonarEcho
{
  bool valid = false;      // at least one trace returned an echo
  double range_m = 0.0;    // minimum range over the traces (max_range_m when not valid)
  int traces_hit = 0;      // traces that returned an echo
  int traces_grazing = 0;  // traces ignored for their incidence angle
};

class Sonar
{
public:
  explicit Sonar(const SonarParams& params);

  // Echo for a sonar at T_world_sonar (beam along its +x) over the floor z = 0 and the boxes.
  SonarEcho measure(const World& world, const Eigen::Isometry3d& T_world_sonar) const;
  // Unit trace directions in the sonar frame, the beam first.
  const std::vector<Eigen::Vector3d>& traces() const
  {
    return traces_;
  }
  const SonarParams& params() const
  {
    return params_;
  }

private:
  SonarParams params_;
  std::vector<Eigen::Vector3d> traces_;
};

// Nearest intersection of the ray o + t d (t > 0) with a box standing on the floor; sets the
// outward face normal. Returns false when the ray misses or starts inside the box.
bool intersectBox(const Obstacle& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double* t,
                  Eigen::Vector3d* normal);

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_SONAR_H
