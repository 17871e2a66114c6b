#ifndef ARDRONE_AUTOPILOT_TEST_UNIT_TEST_DRONE_H
#define ARDRONE_AUTOPILOT_TEST_UNIT_TEST_DRONE_H

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "ardrone_autopilot/command.h"
#include "ardrone_autopilot/velocity_controller.h"
#include "ardrone_autopilot/waypoint_follower.h"

namespace ardrone_autopilot
{
namespace test
{
// A first-order AR.Drone for closed-loop tests (a stand-in for the paper's motion model, not a
// copy of the simulator): in the heading frame the horizontal velocity relaxes towards
// speed_per_tilt_mps * tilt with time constant tau_s; a hover command relaxes it towards zero.
// Climb and turn are rate set-points (control_vz_max, control_yaw). Take-off climbs at
// takeoff_rate_mps to takeoff_altitude_m, landing descends at the same rate to the floor.
class TestDrone
{
public:
  double speed_per_tilt_mps = 8.0;  // deliberately not the controller's 8.9
  double tau_s = 0.6;
  double vz_max_mps = 0.7;
  double yaw_rate_max_rad_s = 1.745;
  double takeoff_rate_mps = 0.5;
  double takeoff_altitude_m = 0.7;
  bool responds_to_takeoff = true;
  double wall_x_m = std::numeric_limits<double>::infinity();  // a wall the drone cannot pass (x <= wall_x_m)

  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();
  Eigen::Vector2d v_mps = Eigen::Vector2d::Zero();  // map frame
  double vz_mps = 0.0;
  double yaw_rad = 0.0;

  void takeoff()
  {
    phase_ = responds_to_takeoff ? Phase::kTakingOff : Phase::kGround;
  }
  void land()
  {
    phase_ = Phase::kLanding;
  }
  bool flying() const
  {
    return phase_ == Phase::kFlying;
  }
  bool onGround() const
  {
    return phase_ == Phase::kGround;
  }

  void step(const DriveCommand& command, double dt_s)
  {
    const DriveCommand c = command.clamped();
    Eigen::Vector2d v_target = Eigen::Vector2d::Zero();
    double yaw_rate = 0.0;
    vz_mps = 0.0;
    switch (phase_)
    {
      case Phase::kGround:
        v_mps.setZero();
        return;
      case Phase::kTakingOff:
        vz_mps = takeoff_rate_mps;
        if (p_m.z() >= takeoff_altitude_m)
        {
          phase_ = Phase::kFlying;
        }
        break;
      case Phase::kLanding:
        vz_mps = -takeoff_rate_mps;
        if (p_m.z() <= 0.0)
        {
          p_m.z() = 0.0;
          phase_ = Phase::kGround;
          v_mps.setZero();
          return;
        }
        break;
      case Phase::kFlying:
        if (!c.hover)
        {
          const double cy = std::cos(yaw_rad);
          const double sy = std::sin(yaw_rad);
          const Eigen::Vector2d tilt_heading(c.tilt_forward, c.tilt_left);
          v_target = speed_per_tilt_mps * Eigen::Vector2d(cy * tilt_heading.x() - sy * tilt_heading.y(),
                                                          sy * tilt_heading.x() + cy * tilt_heading.y());
          vz_mps = c.climb * vz_max_mps;
          yaw_rate = c.turn_left * yaw_rate_max_rad_s;
        }
        break;
    }
    v_mps += (v_target - v_mps) * (1.0 - std::exp(-dt_s / tau_s));
    p_m.head<2>() += v_mps * dt_s;
    if (p_m.x() > wall_x_m)
    {
      p_m.x() = wall_x_m;
      v_mps.x() = std::min(0.0, v_mps.x());
    }
    p_m.z() = std::max(0.0, p_m.z() + vz_mps * dt_s);
    yaw_rad += yaw_rate * dt_s;
  }

  DroneState state(double stamp_s) const
  {
    DroneState s;
    s.stamp_s = stamp_s;
    s.p_map_m = p_m;
    s.v_map_mps = Eigen::Vector3d(v_mps.x(), v_mps.y(), vz_mps);
    s.yaw_rad = yaw_rad;
    return s;
  }

private:
  enum class Phase
  {
    kGround,
    kTakingOff,
    kFlying,
    kLanding,
  };
  Phase phase_ = Phase::kGround;
};

// What happened in a closed-loop run of WaypointFollower against TestDrone.
struct FlightLog
{
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> p_m;
  std::vector<size_t> target;
  std::vector<FollowerState> state;
  std::vector<DriveCommand> command;
  int takeoffs = 0;
  int lands = 0;
  double end_s = 0.0;
};

// Runs follower and drone at dt_s from t = 0 until the follower is done or max_s passes. The
// drone's pose reaches the follower whenever pose_available(t) (always, if empty).
inline FlightLog fly(WaypointFollower* follower, TestDrone* drone, double dt_s, double max_s,
                     const std::function<bool(double)>& pose_available = {})
{
  FlightLog log;
  follower->start(0.0);
  const int steps = static_cast<int>(max_s / dt_s);
  for (int i = 0; i <= steps && !follower->done(); ++i)
  {
    const double t = i * dt_s;
    if (!pose_available || pose_available(t))
    {
      follower->addPose(drone->state(t), t);
    }
    const FollowerOutput out = follower->update(t);
    if (out.action == DroneAction::kTakeoff)
    {
      ++log.takeoffs;
      drone->takeoff();
    }
    else if (out.action == DroneAction::kLand)
    {
      ++log.lands;
      drone->land();
    }
    drone->step(out.send_command ? out.command : DriveCommand::hoverCommand(), dt_s);
    log.t_s.push_back(t);
    log.p_m.push_back(drone->p_m);
    log.target.push_back(follower->targetIndex());
    log.state.push_back(follower->state());
    log.command.push_back(out.command);
    log.end_s = t;
  }
  return log;
}

// Distance (m) from point p to the segment a-b, horizontally.
inline double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + u * d - p).norm();
}

}  // namespace test
}  // namespace ardrone_autopilot

#endif  // ARDRONE_AUTOPILOT_TEST_UNIT_TEST_DRONE_H
