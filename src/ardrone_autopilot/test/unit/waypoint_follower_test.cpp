#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ardrone_autopilot/waypoint_follower.h"
#include "test_drone.h"

namespace ardrone_autopilot
{
namespace
{
Waypoint wp(const std::string& name, double x, double y, double speed = 0.5, double hold = 0.0)
{
  Waypoint w;
  w.name = name;
  w.x_m = x;
  w.y_m = y;
  w.z_m = 0.8;
  w.speed_mps = speed;
  w.hold_s = hold;
  return w;
}

// One round of the paper's Figure 10 8-shape from A back to A (32 m).
std::vector<Waypoint> eight()
{
  return {wp("A", 0, 1), wp("B", -6, 1), wp("C", -6, -1), wp("D", 0, -1), wp("E", 0, 1),
          wp("F", 6, 1), wp("G", 6, -1), wp("D2", 0, -1), wp("A", 0, 1)};
}

constexpr double kDt = 1.0 / 30.0;

TEST(WaypointFollower, FliesTheEightThroughEveryCorner)
{
  test::TestDrone drone;
  drone.p_m = Eigen::Vector3d(0.0, 1.0, 0.0);  // on the ground at A
  WaypointFollower follower(FollowerParams(), ControllerParams(), eight());
  const test::FlightLog log = test::fly(&follower, &drone, kDt, 200.0);

  ASSERT_TRUE(follower.done()) << follower.statusText(log.end_s);
  EXPECT_TRUE(follower.succeeded()) << follower.failure();
  EXPECT_EQ(log.takeoffs, 1);
  EXPECT_EQ(log.lands, 1);
  EXPECT_LT(drone.p_m.z(), FollowerParams().landed_altitude_m);

  // Every corner passed within 0.3 m (measured on the drone's true track).
  const auto path = eight();
  for (size_t i = 0; i < path.size(); ++i)
  {
    double closest = std::numeric_limits<double>::infinity();
    for (const auto& p : log.p_m)
    {
      closest = std::min(closest, std::hypot(p.x() - path[i].x_m, p.y() - path[i].y_m));
    }
    EXPECT_LT(closest, 0.3) << "waypoint " << i << " " << path[i].name;
    EXPECT_LT(follower.closestApproachM()[i], 0.3) << "waypoint " << i;
  }
  // While flying the legs, the track stays close to the 8-shape polyline.
  double worst_deviation = 0.0;
  for (size_t k = 0; k < log.p_m.size(); ++k)
  {
    if (log.state[k] != FollowerState::kFlying || log.target[k] == 0)
    {
      continue;
    }
    const Eigen::Vector2d p = log.p_m[k].head<2>();
    double d = std::numeric_limits<double>::infinity();
    for (size_t i = 1; i < path.size(); ++i)
    {
      d = std::min(d, test::distanceToSegment(p, {path[i - 1].x_m, path[i - 1].y_m}, {path[i].x_m, path[i].y_m}));
    }
    worst_deviation = std::max(worst_deviation, d);
  }
  EXPECT_LT(worst_deviation, 0.3);
  // 32 m at 0.5 m/s with braking into eight corners: about the paper's 75 s per round.
  EXPECT_GT(log.end_s, 64.0);
  EXPECT_LT(log.end_s, 95.0);
}

TEST(WaypointFollower, SwitchesWaypointsInOrder)
{
  test::TestDrone drone;
  drone.p_m = Eigen::Vector3d(0.0, 1.0, 0.0);
  WaypointFollower follower(FollowerParams(), ControllerParams(), eight());
  const test::FlightLog log = test::fly(&follower, &drone, kDt, 200.0);
  ASSERT_TRUE(follower.succeeded());
  std::vector<size_t> visited{log.target.front()};
  for (size_t t : log.target)
  {
    if (t != visited.back())
    {
      visited.push_back(t);
    }
  }
  std::vector<size_t> expected(eight().size());
  for (size_t i = 0; i < expected.size(); ++i)
  {
    expected[i] = i;
  }
  EXPECT_EQ(visited, expected);
}

TEST(WaypointFollower, HoldsAtAWaypoint)
{
  test::TestDrone drone;
  WaypointFollower follower(FollowerParams(), ControllerParams(),
                            {wp("P", 2.0, 0.0, 0.5, 4.0), wp("Q", 2.0, 2.0, 0.5)});
  const test::FlightLog log = test::fly(&follower, &drone, kDt, 100.0);
  ASSERT_TRUE(follower.succeeded()) << follower.failure();
  double hold_start = -1.0;
  double hold_end = -1.0;
  double worst = 0.0;
  for (size_t k = 0; k < log.t_s.size(); ++k)
  {
    if (log.target[k] == 0 && log.state[k] == FollowerState::kHolding)
    {
      hold_start = hold_start < 0.0 ? log.t_s[k] : hold_start;
      hold_end = log.t_s[k];
      worst = std::max(worst, std::hypot(log.p_m[k].x() - 2.0, log.p_m[k].y()));
    }
  }
  EXPECT_NEAR(hold_end - hold_start, 4.0, 2 * kDt);
  EXPECT_LT(worst, 0.2);
}

TEST(WaypointFollower, TurnsToTheWaypointHeadingWhileFlying)
{
  // The legs are flown in map whatever the heading: turn to +90 deg on the way to P, keep it to Q.
  test::TestDrone drone;
  std::vector<Waypoint> path{wp("P", 2.0, 0.0), wp("Q", 2.0, 2.0)};
  path[0].yaw_rad = M_PI / 2.0;
  path[1].yaw_rad = M_PI / 2.0;
  WaypointFollower follower(FollowerParams(), ControllerParams(), path);
  const test::FlightLog log = test::fly(&follower, &drone, kDt, 100.0);
  ASSERT_TRUE(follower.succeeded()) << follower.failure();
  EXPECT_NEAR(drone.yaw_rad, M_PI / 2.0, 0.02);
  EXPECT_LT(follower.closestApproachM()[0], 0.15);
  EXPECT_LT(follower.closestApproachM()[1], 0.15);
  double worst = 0.0;
  for (size_t k = 0; k < log.p_m.size(); ++k)
  {
    if (log.state[k] == FollowerState::kFlying && log.target[k] == 1)
    {
      worst = std::max(worst, std::abs(log.p_m[k].x() - 2.0));
    }
  }
  EXPECT_LT(worst, 0.15);  // the P -> Q leg stays on x = 2
}

TEST(WaypointFollower, SilentPoseSourceHoversThenLands)
{
  test::TestDrone drone;
  FollowerParams params;
  WaypointFollower follower(params, ControllerParams(), eight());
  const double silent_from = 20.0;
  const test::FlightLog log = test::fly(&follower, &drone, kDt, 100.0, [&](double t) { return t < silent_from; });
  ASSERT_TRUE(follower.done());
  EXPECT_FALSE(follower.succeeded());
  EXPECT_NE(follower.failure().find("pose source silent"), std::string::npos) << follower.failure();
  EXPECT_EQ(log.lands, 1);

  double lost_at = -1.0;
  double landing_at = -1.0;
  for (size_t k = 0; k < log.t_s.size(); ++k)
  {
    if (log.state[k] == FollowerState::kPoseLost)
    {
      lost_at = lost_at < 0.0 ? log.t_s[k] : lost_at;
      EXPECT_TRUE(log.command[k].hover) << "t = " << log.t_s[k];
    }
    if (log.state[k] == FollowerState::kLanding && landing_at < 0.0)
    {
      landing_at = log.t_s[k];
    }
  }
  // The last pose arrived at silent_from - dt; hover once it is pose_timeout_s old, land after
  // pose_loss_land_s.
  const double last_pose = silent_from - kDt;
  EXPECT_GT(lost_at, last_pose + params.pose_timeout_s - 1e-9);
  EXPECT_LT(lost_at, last_pose + params.pose_timeout_s + 2 * kDt);
  EXPECT_GT(landing_at, last_pose + params.pose_loss_land_s - 1e-9);
  EXPECT_LT(landing_at, last_pose + params.pose_loss_land_s + 2 * kDt);
}

TEST(WaypointFollower, ShortPoseGapResumesTheFlight)
{
  test::TestDrone drone;
  drone.p_m = Eigen::Vector3d(0.0, 1.0, 0.0);
  WaypointFollower follower(FollowerParams(), ControllerParams(), eight());
  bool saw_lost = false;
  const test::FlightLog log = test::fly(&follower, &drone, kDt, 200.0, [](double t) { return t < 20.0 || t > 22.0; });
  for (FollowerState s : log.state)
  {
    saw_lost = saw_lost || s == FollowerState::kPoseLost;
  }
  EXPECT_TRUE(saw_lost);
  EXPECT_TRUE(follower.succeeded()) << follower.failure();
  for (double d : follower.closestApproachM())
  {
    EXPECT_LT(d, 0.3);
  }
}

TEST(WaypointFollower, TakeoffTimeoutLandsAndFails)
{
  test::TestDrone drone;
  drone.responds_to_takeoff = false;
  FollowerParams params;
  params.takeoff_timeout_s = 5.0;
  WaypointFollower follower(params, ControllerParams(), eight());
  const test::FlightLog log = test::fly(&follower, &drone, kDt, 60.0);
  ASSERT_TRUE(follower.done());
  EXPECT_FALSE(follower.succeeded());
  EXPECT_NE(follower.failure().find("take-off timed out"), std::string::npos) << follower.failure();
  EXPECT_EQ(log.takeoffs, 1);
  EXPECT_EQ(log.lands, 1);
  EXPECT_LT(log.end_s, 5.0 + 1.0);
}

TEST(WaypointFollower, UnreachableWaypointTimesOutLandsAndFails)
{
  // A wall at x = 3 m stands between A (0, 1) and F (6, 1): the 6 m leg at 0.5 m/s should take 12 s.
  test::TestDrone drone;
  drone.p_m = Eigen::Vector3d(0.0, 1.0, 0.0);
  drone.wall_x_m = 3.0;
  FollowerParams params;
  WaypointFollower follower(params, ControllerParams(), {wp("A", 0, 1), wp("F", 6, 1), wp("A", 0, 1)});
  const test::FlightLog log = test::fly(&follower, &drone, kDt, 200.0);
  ASSERT_TRUE(follower.done()) << follower.statusText(log.end_s);
  EXPECT_FALSE(follower.succeeded());
  EXPECT_NE(follower.failure().find("waypoint 2/3 (F) at (6.00, 1.00, 0.80) not reached in time"), std::string::npos)
      << follower.failure();
  EXPECT_NE(follower.failure().find("3.00 m away"), std::string::npos) << follower.failure();
  EXPECT_EQ(log.lands, 1);
  EXPECT_LT(drone.p_m.z(), params.landed_altitude_m);
  // Landing starts when the leg A -> F (begun once A was reached) has run 2 x 12 s + the margin.
  double leg_from = -1.0;
  double landing_at = -1.0;
  for (size_t k = 0; k < log.t_s.size(); ++k)
  {
    if (leg_from < 0.0 && log.target[k] == 1 && log.state[k] == FollowerState::kFlying)
    {
      leg_from = log.t_s[k];
    }
    if (landing_at < 0.0 && log.state[k] == FollowerState::kLanding)
    {
      landing_at = log.t_s[k];
    }
  }
  ASSERT_GT(leg_from, 0.0);
  EXPECT_NEAR(landing_at - leg_from, 2.0 * 12.0 + params.leg_timeout_margin_s, 0.5);
  // It never went for the last waypoint.
  EXPECT_EQ(*std::max_element(log.target.begin(), log.target.end()), 1u);
}

TEST(WaypointFollower, RefusesNonFiniteAndOutOfOrderPoses)
{
  WaypointFollower follower(FollowerParams(), ControllerParams(), eight());
  DroneState s;
  s.stamp_s = 10.0;
  std::string why;
  EXPECT_TRUE(follower.addPose(s, 10.0, &why));
  DroneState nan = s;
  nan.stamp_s = 11.0;
  nan.p_map_m.x() = std::nan("");
  EXPECT_FALSE(follower.addPose(nan, 11.0, &why));
  EXPECT_NE(why.find("non-finite"), std::string::npos) << why;
  DroneState old = s;
  old.stamp_s = 9.0;
  EXPECT_FALSE(follower.addPose(old, 11.0, &why));
  EXPECT_NE(why.find("older than the previous"), std::string::npos) << why;
  EXPECT_DOUBLE_EQ(follower.lastPose().stamp_s, 10.0);
}

TEST(WaypointFollower, ReportedLandedStateEndsLanding)
{
  test::TestDrone drone;
  WaypointFollower follower(FollowerParams(), ControllerParams(), {wp("P", 1.0, 0.0)});
  follower.start(0.0);
  double t = 0.0;
  int lands = 0;
  for (; t < 60.0 && follower.state() != FollowerState::kLanding; t += kDt)
  {
    follower.addPose(drone.state(t), t);
    const FollowerOutput out = follower.update(t);
    if (out.action == DroneAction::kTakeoff)
    {
      drone.takeoff();
    }
    lands += out.action == DroneAction::kLand ? 1 : 0;
    drone.step(out.command, kDt);
  }
  ASSERT_EQ(follower.state(), FollowerState::kLanding);
  EXPECT_EQ(lands, 1);
  // The drone is not told to land (it stays 0.8 m up): only the reported state ends the landing.
  follower.addPose(drone.state(t), t);
  EXPECT_EQ(follower.update(t).action, DroneAction::kNone);
  EXPECT_EQ(follower.state(), FollowerState::kLanding);
  follower.setReportedState(ReportedFlightState::kLanded);
  follower.update(t + kDt);
  EXPECT_TRUE(follower.succeeded());
}

TEST(FollowerParams, ValidateNamesTheBadParameter)
{
  FollowerParams p;
  p.pose_loss_land_s = 0.2;  // below pose_timeout_s
  try
  {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("pose_loss_land_s"), std::string::npos) << e.what();
  }
  FollowerParams q;
  q.acceptance_radius_m = 0.0;
  EXPECT_THROW(q.validate(), std::invalid_argument);
  EXPECT_THROW(WaypointFollower(FollowerParams(), ControllerParams(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace ardrone_autopilot
