#include "ardrone_sim/sonar.h"

#include <cmath>
#include <limits>

#include "validation.h"

namespace ardrone_sim
{
void SonarParams::validate() const
{
  const std::string w = "SonarParams";
  detail::requireRange(w, "rate_hz", rate_hz, 1.0, 200.0, "must be in [1, 200] Hz");
  detail::requireRange(w, "cone_half_angle_rad", cone_half_angle_rad, 0.0, 1.0, "must be in [0, 1] rad");
  detail::requireRange(w, "rings", rings, 0, 20, "must be in [0, 20]");
  detail::requireRange(w, "traces_per_ring", traces_per_ring, 1, 64, "must be in [1, 64]");
  detail::requireRange(w, "max_incidence_rad", max_incidence_rad, 0.0, M_PI / 2.0, "must be in [0, pi/2] rad");
  detail::requireNonNegative(w, "min_range_m", min_range_m);
  detail::requirePositive(w, "max_range_m", max_range_m);
  if (max_range_m <= min_range_m)
  {
    detail::fail(w, "max_range_m", max_range_m, "must be > min_range_m");
  }
}

bool intersectBox(const Obstacle& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double* t,
                  Eigen::Vector3d* normal)
{
  const Eigen::Vector3d lo(box.x_m - 0.5 * box.size_x_m, box.y_m - 0.5 * box.size_y_m, 0.0);
  const Eigen::Vector3d hi(box.x_m + 0.5 * box.size_x_m, box.y_m + 0.5 * box.size_y_m, box.height_m);
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  int near_axis = -1;
  double near_sign = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(dir[a]) < 1e-15)
    {
      if (origin[a] < lo[a] || origin[a] > hi[a])
      {
        return false;
      }
      continue;
    }
    double t0 = (lo[a] - origin[a]) / dir[a];
    double t1 = (hi[a] - origin[a]) / dir[a];
    double sign = -1.0;  // entering through the low face: outward normal -axis
    if (t0 > t1)
    {
      std::swap(t0, t1);
      sign = 1.0;
    }
    if (t0 > t_near)
    {
      t_near = t0;
      near_axis = a;
      near_sign = sign;
    }
    t_far = std::min(t_far, t1);
    if (t_near > t_far)
    {
      return false;
    }
  }
  if (near_axis < 0 || t_near <= 0.0)
  {
    return false;  // parallel to all slabs inside, or the origin is inside the box
  }
  *t = t_near;
  *normal = Eigen::Vector3d::Zero();
  (*normal)[near_axis] = near_sign;
  return true;
}

Sonar::Sonar(const SonarParams& params) : params_(params)
{
  params_.validate();
  traces_.emplace_back(1.0, 0.0, 0.0);
  for (int r = 1; r <= params_.rings; ++r)
  {
    const double alpha = params_.cone_half_angle_rad * r / params_.rings;
    for (int j = 0; j < params_.traces_per_ring; ++j)
    {
      const double phi = 2.0 * M_PI * j / params_.traces_per_ring;
      traces_.emplace_back(std::cos(alpha), std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi));
    }
  }
}

SonarEcho Sonar::measure(const World& world, const Eigen::Isometry3d& T_world_sonar) const
{
  SonarEcho echo;
  echo.range_m = params_.max_range_m;
  const Eigen::Vector3d origin = T_world_sonar.translation();
  const double cos_max = std::cos(params_.max_incidence_rad);
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& trace : traces_)
  {
    const Eigen::Vector3d d = T_world_sonar.linear() * trace;
    double t_hit = std::numeric_limits<double>::infinity();
    Eigen::Vector3d n_hit = Eigen::Vector3d::UnitZ();
    if (d.z() < 0.0 && origin.z() > 0.0)
    {
      t_hit = -origin.z() / d.z();
    }
    for (const Obstacle& box : world.obstacles)
    {
      double t = 0.0;
      Eigen::Vector3d n;
      if (intersectBox(box, origin, d, &t, &n) && t < t_hit)
      {
        t_hit = t;
        n_hit = n;
      }
    }
    if (!std::isfinite(t_hit))
    {
      continue;
    }
    if (std::abs(d.dot(n_hit)) < cos_max)
    {
      ++echo.traces_grazing;
      continue;
    }
    if (t_hit < params_.min_range_m || t_hit > params_.max_range_m)
    {
      continue;
    }
    ++echo.traces_hit;
    best = std::min(best, t_hit);
  }
  if (echo.traces_hit > 0)
  {
    echo.valid = true;
    echo.range_m = best;
  }
  return echo;
}

}  // namespace ardrone_sim
