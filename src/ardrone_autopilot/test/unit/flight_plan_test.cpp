#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ardrone_autopilot/flight_plan.h"

namespace ardrone_autopilot
{
namespace
{
const char* kEight = R"(
name: eight
closed: true
defaults: {z: 0.8, yaw: 0.0, speed: 0.5}
waypoints:
  - {name: A, x: 0.0, y: 1.0}
  - {name: B, x: -6.0, y: 1.0}
  - {name: C, x: -6.0, y: -1.0}
  - {name: D, x: 0.0, y: -1.0}
  - {name: E, x: 0.0, y: 1.0}
  - {name: F, x: 6.0, y: 1.0}
  - {name: G, x: 6.0, y: -1.0}
  - {name: D2, x: 0.0, y: -1.0}
)";

FlightPlan parse(const std::string& text)
{
  return parseFlightPlan(YAML::Load(text), "test.yaml");
}

// The error message of parsing (and, when check is set, checking) text; empty if accepted.
std::string errorOf(const std::string& text, bool check = true, const FlightLimits& limits = FlightLimits())
{
  try
  {
    const FlightPlan plan = parse(text);
    if (check)
    {
      checkFlightPlan(plan, limits);
    }
  }
  catch (const FlightPlanError& e)
  {
    return e.what();
  }
  return "";
}

TEST(FlightPlan, ParsesWaypointsWithDefaults)
{
  const FlightPlan plan = parse(kEight);
  ASSERT_EQ(plan.waypoints.size(), 8u);
  EXPECT_FALSE(plan.isManeuver());
  EXPECT_TRUE(plan.closed);
  EXPECT_EQ(plan.name, "eight");
  EXPECT_EQ(plan.waypoints[1].name, "B");
  EXPECT_DOUBLE_EQ(plan.waypoints[1].x_m, -6.0);
  EXPECT_DOUBLE_EQ(plan.waypoints[1].y_m, 1.0);
  EXPECT_DOUBLE_EQ(plan.waypoints[1].z_m, 0.8);
  EXPECT_DOUBLE_EQ(plan.waypoints[1].speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(plan.waypoints[1].hold_s, 0.0);
  EXPECT_NO_THROW(checkFlightPlan(plan, FlightLimits()));
}

TEST(FlightPlan, EightRoundIs32MetresAndClosesOnA)
{
  const FlightPlan plan = parse(kEight);
  EXPECT_NEAR(plan.roundLength2dM(), 32.0, 1e-12);
  const auto two = plan.expandRounds(2);
  ASSERT_EQ(two.size(), 17u);
  EXPECT_EQ(two[8].name, "A");
  EXPECT_EQ(two[16].name, "A");
  EXPECT_EQ(plan.expandRounds(1).size(), 9u);
}

TEST(FlightPlan, WaypointOverridesDefault)
{
  const FlightPlan plan = parse(R"(
defaults: {z: 0.8, speed: 0.5}
waypoints:
  - {x: 1, y: 2, z: 1.2, speed: 0.3, hold: 2.5, yaw: 1.5}
)");
  EXPECT_DOUBLE_EQ(plan.waypoints[0].z_m, 1.2);
  EXPECT_DOUBLE_EQ(plan.waypoints[0].speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(plan.waypoints[0].hold_s, 2.5);
  EXPECT_DOUBLE_EQ(plan.waypoints[0].yaw_rad, 1.5);
  EXPECT_EQ(plan.name, "test.yaml");
}

TEST(FlightPlan, UnknownKeysAreRefusedNamingWaypointAndKey)
{
  const std::string e = errorOf(R"(
waypoints:
  - {name: A, x: 0, y: 1, z: 0.8, speed: 0.5}
  - {name: B, x: -6, y: 1, z: 0.8, speed: 0.5, sped: 3}
)",
                                false);
  EXPECT_NE(e.find("waypoint 1 (B)"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'sped'"), std::string::npos) << e;

  const std::string top = errorOf("waypoints: [{x: 0, y: 0, z: 1, speed: 1}]\nroundz: 3\n", false);
  EXPECT_NE(top.find("unknown key 'roundz'"), std::string::npos) << top;
}

TEST(FlightPlan, MissingAndMistypedValuesAreRefused)
{
  std::string e = errorOf("waypoints: [{name: A, x: 0, y: 1, speed: 0.5}]\n", false);
  EXPECT_NE(e.find("waypoint 0 (A)"), std::string::npos) << e;
  EXPECT_NE(e.find("missing key 'z'"), std::string::npos) << e;

  e = errorOf("waypoints: [{name: A, x: zero, y: 1, z: 0.8, speed: 0.5}]\n", false);
  EXPECT_NE(e.find("key 'x' = 'zero' is not a number"), std::string::npos) << e;

  e = errorOf("waypoints: [{name: A, x: [1, 2], y: 1, z: 0.8, speed: 0.5}]\n", false);
  EXPECT_NE(e.find("key 'x' must be a number"), std::string::npos) << e;
}

TEST(FlightPlan, NanIsRefused)
{
  const std::string e = errorOf("waypoints: [{name: Q, x: .nan, y: 1, z: 0.8, speed: 0.5}]\n", false);
  EXPECT_NE(e.find("waypoint 0 (Q)"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'x'"), std::string::npos) << e;
  EXPECT_NE(e.find("not a finite number"), std::string::npos) << e;
}

TEST(FlightPlan, GeofenceAltitudeSpeedAndHoldLimitsAreEnforced)
{
  FlightLimits limits;
  limits.x_min_m = -7.0;
  limits.x_max_m = 7.0;
  limits.y_min_m = -2.0;
  limits.y_max_m = 2.0;
  limits.z_min_m = 0.4;
  limits.z_max_m = 2.0;
  limits.max_speed_mps = 1.0;
  limits.max_hold_s = 30.0;
  EXPECT_EQ(errorOf(kEight, true, limits), "");

  std::string e = errorOf("waypoints: [{name: far, x: 7.5, y: 0, z: 0.8, speed: 0.5}]", true, limits);
  EXPECT_NE(e.find("waypoint 0 (far)"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'x' = 7.5 m is outside the geofence x in [-7, 7] m"), std::string::npos) << e;

  e = errorOf("waypoints: [{x: 0, y: 0, z: 0.8, speed: 0.5}, {x: 0, y: -2.5, z: 0.8, speed: 0.5}]", true, limits);
  EXPECT_NE(e.find("waypoint 1:"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'y' = -2.5 m is outside the geofence"), std::string::npos) << e;

  e = errorOf("waypoints: [{name: low, x: 0, y: 0, z: 0.2, speed: 0.5}]", true, limits);
  EXPECT_NE(e.find("key 'z' = 0.2 m is outside the altitude limits [0.4, 2] m"), std::string::npos) << e;

  e = errorOf("waypoints: [{name: high, x: 0, y: 0, z: 2.5, speed: 0.5}]", true, limits);
  EXPECT_NE(e.find("key 'z' = 2.5 m is outside the altitude limits"), std::string::npos) << e;

  e = errorOf("waypoints: [{name: stop, x: 0, y: 0, z: 0.8, speed: 0}]", true, limits);
  EXPECT_NE(e.find("waypoint 0 (stop): key 'speed' = 0 m/s must be > 0"), std::string::npos) << e;

  e = errorOf("waypoints: [{name: back, x: 0, y: 0, z: 0.8, speed: -0.5}]", true, limits);
  EXPECT_NE(e.find("key 'speed' = -0.5 m/s must be > 0"), std::string::npos) << e;

  e = errorOf("waypoints: [{name: fast, x: 0, y: 0, z: 0.8, speed: 1.5}]", true, limits);
  EXPECT_NE(e.find("key 'speed' = 1.5 m/s is above the limit of 1 m/s"), std::string::npos) << e;

  e = errorOf("waypoints: [{name: wait, x: 0, y: 0, z: 0.8, speed: 0.5, hold: 31}]", true, limits);
  EXPECT_NE(e.find("key 'hold' = 31 s is outside [0, 30] s"), std::string::npos) << e;
}

TEST(FlightPlan, NeedsExactlyOneOfWaypointsAndManeuver)
{
  EXPECT_NE(errorOf("name: x\n", false).find("exactly one of"), std::string::npos);
  EXPECT_NE(errorOf("waypoints: [{x: 0, y: 0, z: 1, speed: 1}]\nmaneuver: [{t_ms: 0, action: takeoff}]\n", false)
                .find("exactly one of"),
            std::string::npos);
  EXPECT_NE(errorOf("waypoints: []\n", false).find("non-empty list"), std::string::npos);
  EXPECT_NE(errorOf("", false).find("empty"), std::string::npos);
}

const char* kPulse = R"(
name: pulse
maneuver:
  - {t_ms: 0, action: takeoff}
  - {t_ms: 6000, action: move, pitch: -0.15}
  - {t_ms: 11000, action: move}
  - {t_ms: 16000, action: hover}
  - {t_ms: 20000, action: land}
)";

TEST(FlightPlan, ParsesManeuver)
{
  const FlightPlan plan = parse(kPulse);
  ASSERT_TRUE(plan.isManeuver());
  ASSERT_EQ(plan.maneuver.size(), 5u);
  EXPECT_EQ(plan.maneuver[1].t_ms, 6000);
  EXPECT_EQ(plan.maneuver[1].action, ManeuverAction::kMove);
  EXPECT_DOUBLE_EQ(plan.maneuver[1].pitch, -0.15);
  EXPECT_DOUBLE_EQ(plan.maneuver[1].roll, 0.0);
  EXPECT_EQ(plan.maneuver[3].action, ManeuverAction::kHover);
  EXPECT_NO_THROW(checkFlightPlan(plan, FlightLimits()));
}

TEST(FlightPlan, ManeuverErrorsNameTheStep)
{
  std::string e = errorOf("maneuver: [{t_ms: 0, action: takeoff}, {t_ms: 0, action: land}]", false);
  EXPECT_NE(e.find("maneuver step 1"), std::string::npos) << e;
  EXPECT_NE(e.find("is not after the previous step"), std::string::npos) << e;

  e = errorOf("maneuver: [{t_ms: 0, action: takeoff}, {t_ms: 10, action: move, pitch: 1.5}]", false);
  EXPECT_NE(e.find("key 'pitch' = 1.5 is outside [-1, 1]"), std::string::npos) << e;

  e = errorOf("maneuver: [{t_ms: 0, action: jump}]", false);
  EXPECT_NE(e.find("key 'action' = 'jump'"), std::string::npos) << e;

  e = errorOf("maneuver: [{t_ms: 0, action: takeoff}, {t_ms: 10, action: hover, pitch: 0.1}]", false);
  EXPECT_NE(e.find("key 'pitch' only applies to action 'move'"), std::string::npos) << e;

  e = errorOf("maneuver: [{t_ms: -5, action: takeoff}]", false);
  EXPECT_NE(e.find("whole number of ms >= 0"), std::string::npos) << e;

  e = errorOf("maneuver: [{t_ms: 0, action: takeoff, gaz: .nan}]", false);
  EXPECT_NE(e.find("only applies"), std::string::npos) << e;

  e = errorOf("maneuver: [{t_ms: 0, action: takeoff}, {t_ms: 5, action: move, yaw: .nan}]", false);
  EXPECT_NE(e.find("key 'yaw' = .nan is not a finite number"), std::string::npos) << e;

  e = errorOf("maneuver: [{t_ms: 0, action: takeoff}, {t_ms: 5, action: move, pich: 0.1}]", false);
  EXPECT_NE(e.find("unknown key 'pich'"), std::string::npos) << e;
}

TEST(FlightPlan, ManeuverMustTakeOffFirstAndEndLanded)
{
  std::string e = errorOf("maneuver: [{t_ms: 0, action: move, pitch: -0.1}, {t_ms: 5, action: land}]");
  EXPECT_NE(e.find("maneuver step 0 (t_ms 0): action 'move' before 'takeoff'"), std::string::npos) << e;

  e = errorOf("maneuver: [{t_ms: 0, action: takeoff}, {t_ms: 5, action: hover}]");
  EXPECT_NE(e.find("must end with 'land'"), std::string::npos) << e;

  e = errorOf("maneuver: [{t_ms: 0, action: takeoff}, {t_ms: 5, action: takeoff}, {t_ms: 9, action: land}]");
  EXPECT_NE(e.find("already flying"), std::string::npos) << e;

  FlightLimits short_limit;
  short_limit.max_maneuver_ms = 10000;
  e = errorOf(kPulse, true, short_limit);
  EXPECT_NE(e.find("lasts 20000 ms, more than the limit of 10000 ms"), std::string::npos) << e;
}

TEST(FlightPlan, MissingFileIsAClearError)
{
  try
  {
    loadFlightPlan("/nonexistent/flight.yaml");
    FAIL() << "expected FlightPlanError";
  }
  catch (const FlightPlanError& e)
  {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/flight.yaml: cannot open"), std::string::npos) << e.what();
  }
}

TEST(FlightLimits, ValidateNamesTheBadLimit)
{
  FlightLimits l;
  l.x_min_m = 3.0;
  l.x_max_m = 2.0;
  EXPECT_THROW(l.validate(), std::invalid_argument);
  FlightLimits n;
  n.max_speed_mps = std::nan("");
  EXPECT_THROW(n.validate(), std::invalid_argument);
  EXPECT_NO_THROW(FlightLimits().validate());
}

}  // namespace
}  // namespace ardrone_autopilot
