#include "ardrone_autopilot/flight_plan.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace ardrone_autopilot
{
namespace
{
std::string describeWaypoint(size_t index, const std::string& name)
{
  std::ostringstream s;
  s << "waypoint " << index;
  if (!name.empty())
  {
    s << " (" << name << ")";
  }
  return s.str();
}

[[noreturn]] void fail(const std::string& context, const std::string& what)
{
  throw FlightPlanError(context + ": " + what);
}

void checkKeys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& context)
{
  if (!node.IsMap())
  {
    fail(context, "expected a map of keys");
  }
  for (const auto& kv : node)
  {
    const std::string key = kv.first.as<std::string>();
    if (allowed.count(key) == 0)
    {
      std::string list;
      for (const auto& a : allowed)
      {
        list += (list.empty() ? "" : ", ") + a;
      }
      fail(context, "unknown key '" + key + "' (allowed: " + list + ")");
    }
  }
}

double readDouble(const YAML::Node& value, const std::string& key, const std::string& context)
{
  if (!value.IsScalar())
  {
    fail(context, "key '" + key + "' must be a number");
  }
  double v = 0.0;
  try
  {
    v = value.as<double>();
  }
  catch (const YAML::Exception&)
  {
    fail(context, "key '" + key + "' = '" + value.Scalar() + "' is not a number");
  }
  if (!std::isfinite(v))
  {
    fail(context, "key '" + key + "' = " + value.Scalar() + " is not a finite number");
  }
  return v;
}

// The key's value from `node`, else from `defaults`; throws when neither has it and required.
bool lookupDouble(const YAML::Node& node, const YAML::Node& defaults, const std::string& key,
                  const std::string& context, double* out)
{
  if (node[key])
  {
    *out = readDouble(node[key], key, context);
    return true;
  }
  if (defaults && defaults[key])
  {
    *out = readDouble(defaults[key], key, context + " (from defaults)");
    return true;
  }
  return false;
}

std::string readString(const YAML::Node& value, const std::string& key, const std::string& context)
{
  if (!value.IsScalar())
  {
    fail(context, "key '" + key + "' must be a string");
  }
  return value.Scalar();
}

Waypoint parseWaypoint(const YAML::Node& node, const YAML::Node& defaults, size_t index, const std::string& source)
{
  const std::string bare = source + ": " + describeWaypoint(index, "");
  if (!node.IsMap())
  {
    fail(bare, "expected a map of keys");
  }
  Waypoint w;
  if (node["name"])
  {
    w.name = readString(node["name"], "name", bare);
  }
  const std::string context = source + ": " + describeWaypoint(index, w.name);
  checkKeys(node, {"name", "x", "y", "z", "yaw", "speed", "hold"}, context);
  const struct
  {
    const char* key;
    double* out;
    bool required;
  } fields[] = {
      {"x", &w.x_m, true},        {"y", &w.y_m, true},           {"z", &w.z_m, true},
      {"yaw", &w.yaw_rad, false}, {"speed", &w.speed_mps, true}, {"hold", &w.hold_s, false},
  };
  for (const auto& f : fields)
  {
    if (!lookupDouble(node, defaults, f.key, context, f.out) && f.required)
    {
      fail(context, std::string("missing key '") + f.key + "' (give it here or under 'defaults')");
    }
  }
  return w;
}

ManeuverAction parseAction(const std::string& text, const std::string& context)
{
  if (text == "takeoff")
  {
    return ManeuverAction::kTakeoff;
  }
  if (text == "land")
  {
    return ManeuverAction::kLand;
  }
  if (text == "hover")
  {
    return ManeuverAction::kHover;
  }
  if (text == "move")
  {
    return ManeuverAction::kMove;
  }
  fail(context, "key 'action' = '" + text + "' is not one of takeoff, land, hover, move");
}

ManeuverStep parseStep(const YAML::Node& node, size_t index, const std::string& source)
{
  const std::string context = source + ": maneuver step " + std::to_string(index);
  checkKeys(node, {"t_ms", "action", "roll", "pitch", "gaz", "yaw"}, context);
  ManeuverStep step;
  if (!node["t_ms"])
  {
    fail(context, "missing key 't_ms'");
  }
  const double t = readDouble(node["t_ms"], "t_ms", context);
  if (t < 0.0 || t != std::floor(t))
  {
    fail(context, "key 't_ms' = " + node["t_ms"].Scalar() + " must be a whole number of ms >= 0");
  }
  step.t_ms = static_cast<int64_t>(t);
  if (!node["action"])
  {
    fail(context, "missing key 'action'");
  }
  step.action = parseAction(readString(node["action"], "action", context), context);
  const struct
  {
    const char* key;
    double* out;
  } signals[] = {{"roll", &step.roll}, {"pitch", &step.pitch}, {"gaz", &step.gaz}, {"yaw", &step.yaw}};
  for (const auto& s : signals)
  {
    if (!node[s.key])
    {
      continue;
    }
    if (step.action != ManeuverAction::kMove)
    {
      fail(context, std::string("key '") + s.key + "' only applies to action 'move'");
    }
    *s.out = readDouble(node[s.key], s.key, context);
    if (*s.out < -1.0 || *s.out > 1.0)
    {
      fail(context, std::string("key '") + s.key + "' = " + node[s.key].Scalar() + " is outside [-1, 1]");
    }
  }
  return step;
}
}  // namespace

const char* toString(ManeuverAction action)
{
  switch (action)
  {
    case ManeuverAction::kTakeoff:
      return "takeoff";
    case ManeuverAction::kLand:
      return "land";
    case ManeuverAction::kHover:
      return "hover";
    case ManeuverAction::kMove:
      return "move";
  }
  return "?";
}

std::vector<Waypoint> FlightPlan::expandRounds(int rounds) const
{
  std::vector<Waypoint> out;
  for (int r = 0; r < rounds; ++r)
  {
    out.insert(out.end(), waypoints.begin(), waypoints.end());
  }
  if (closed && rounds > 0 && !waypoints.empty())
  {
    out.push_back(waypoints.front());
  }
  return out;
}

double FlightPlan::roundLength2dM() const
{
  double length = 0.0;
  for (size_t i = 1; i < waypoints.size(); ++i)
  {
    length += std::hypot(waypoints[i].x_m - waypoints[i - 1].x_m, waypoints[i].y_m - waypoints[i - 1].y_m);
  }
  if (closed && waypoints.size() > 1)
  {
    length += std::hypot(waypoints.front().x_m - waypoints.back().x_m, waypoints.front().y_m - waypoints.back().y_m);
  }
  return length;
}

void FlightLimits::validate() const
{
  const double values[] = {x_min_m, x_max_m, y_min_m, y_max_m, z_min_m, z_max_m, max_speed_mps, max_hold_s};
  for (double v : values)
  {
    if (!std::isfinite(v))
    {
      throw std::invalid_argument("flight limits: every limit must be a finite number");
    }
  }
  if (!(x_min_m < x_max_m))
  {
    throw std::invalid_argument("flight limits: geofence x_min_m must be < x_max_m");
  }
  if (!(y_min_m < y_max_m))
  {
    throw std::invalid_argument("flight limits: geofence y_min_m must be < y_max_m");
  }
  if (!(z_min_m >= 0.0 && z_min_m < z_max_m))
  {
    throw std::invalid_argument("flight limits: need 0 <= z_min_m < z_max_m");
  }
  if (!(max_speed_mps > 0.0))
  {
    throw std::invalid_argument("flight limits: max_speed_mps must be > 0");
  }
  if (!(max_hold_s >= 0.0))
  {
    throw std::invalid_argument("flight limits: max_hold_s must be >= 0");
  }
  if (max_maneuver_ms <= 0)
  {
    throw std::invalid_argument("flight limits: max_maneuver_ms must be > 0");
  }
}

FlightPlan parseFlightPlan(const YAML::Node& root, const std::string& source)
{
  if (!root || root.IsNull())
  {
    fail(source, "the file is empty");
  }
  checkKeys(root, {"name", "description", "closed", "defaults", "waypoints", "maneuver"}, source);
  FlightPlan plan;
  if (root["name"])
  {
    plan.name = readString(root["name"], "name", source);
  }
  if (root["description"])
  {
    plan.description = readString(root["description"], "description", source);
  }
  if (root["closed"])
  {
    try
    {
      plan.closed = root["closed"].as<bool>();
    }
    catch (const YAML::Exception&)
    {
      fail(source, "key 'closed' must be true or false");
    }
  }
  const bool has_waypoints = static_cast<bool>(root["waypoints"]);
  const bool has_maneuver = static_cast<bool>(root["maneuver"]);
  if (has_waypoints == has_maneuver)
  {
    fail(source, "give exactly one of 'waypoints' and 'maneuver'");
  }
  if (has_waypoints)
  {
    const YAML::Node defaults = root["defaults"];
    if (defaults)
    {
      checkKeys(defaults, {"z", "yaw", "speed", "hold"}, source + ": defaults");
    }
    const YAML::Node list = root["waypoints"];
    if (!list.IsSequence() || list.size() == 0)
    {
      fail(source, "'waypoints' must be a non-empty list");
    }
    for (size_t i = 0; i < list.size(); ++i)
    {
      plan.waypoints.push_back(parseWaypoint(list[i], defaults, i, source));
    }
  }
  else
  {
    if (root["defaults"] || root["closed"])
    {
      fail(source, "'defaults' and 'closed' apply to waypoint flights only");
    }
    const YAML::Node list = root["maneuver"];
    if (!list.IsSequence() || list.size() == 0)
    {
      fail(source, "'maneuver' must be a non-empty list");
    }
    for (size_t i = 0; i < list.size(); ++i)
    {
      ManeuverStep step = parseStep(list[i], i, source);
      if (!plan.maneuver.empty() && step.t_ms <= plan.maneuver.back().t_ms)
      {
        fail(source + ": maneuver step " + std::to_string(i), "key 't_ms' = " + std::to_string(step.t_ms) +
                                                                  " is not after the previous step's " +
                                                                  std::to_string(plan.maneuver.back().t_ms));
      }
      plan.maneuver.push_back(step);
    }
  }
  if (plan.name.empty())
  {
    plan.name = source;
  }
  return plan;
}

FlightPlan loadFlightPlan(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw FlightPlanError(path + ": cannot open the flight file");
  }
  YAML::Node root;
  try
  {
    root = YAML::Load(in);
  }
  catch (const YAML::Exception& e)
  {
    throw FlightPlanError(path + ": not valid YAML: " + e.what());
  }
  return parseFlightPlan(root, path);
}

void checkFlightPlan(const FlightPlan& plan, const FlightLimits& limits)
{
  limits.validate();
  const std::string source = "flight '" + plan.name + "'";
  auto range = [](double lo, double hi, const char* unit)
  {
    std::ostringstream s;
    s << "[" << lo << ", " << hi << "] " << unit;
    return s.str();
  };
  for (size_t i = 0; i < plan.waypoints.size(); ++i)
  {
    const Waypoint& w = plan.waypoints[i];
    const std::string context = source + ": " + describeWaypoint(i, w.name);
    auto value = [](double v)
    {
      std::ostringstream s;
      s << v;
      return s.str();
    };
    if (w.x_m < limits.x_min_m || w.x_m > limits.x_max_m)
    {
      fail(context, "key 'x' = " + value(w.x_m) + " m is outside the geofence x in " +
                        range(limits.x_min_m, limits.x_max_m, "m"));
    }
    if (w.y_m < limits.y_min_m || w.y_m > limits.y_max_m)
    {
      fail(context, "key 'y' = " + value(w.y_m) + " m is outside the geofence y in " +
                        range(limits.y_min_m, limits.y_max_m, "m"));
    }
    if (w.z_m < limits.z_min_m || w.z_m > limits.z_max_m)
    {
      fail(context, "key 'z' = " + value(w.z_m) + " m is outside the altitude limits " +
                        range(limits.z_min_m, limits.z_max_m, "m"));
    }
    if (!(w.speed_mps > 0.0))
    {
      fail(context, "key 'speed' = " + value(w.speed_mps) + " m/s must be > 0");
    }
    if (w.speed_mps > limits.max_speed_mps)
    {
      fail(context, "key 'speed' = " + value(w.speed_mps) + " m/s is above the limit of " +
                        value(limits.max_speed_mps) + " m/s");
    }
    if (w.hold_s < 0.0 || w.hold_s > limits.max_hold_s)
    {
      fail(context, "key 'hold' = " + value(w.hold_s) + " s is outside " + range(0.0, limits.max_hold_s, "s"));
    }
  }
  if (!plan.maneuver.empty())
  {
    bool airborne = false;
    bool took_off = false;
    for (size_t i = 0; i < plan.maneuver.size(); ++i)
    {
      const ManeuverStep& s = plan.maneuver[i];
      const std::string context =
          source + ": maneuver step " + std::to_string(i) + " (t_ms " + std::to_string(s.t_ms) + ")";
      switch (s.action)
      {
        case ManeuverAction::kTakeoff:
          if (airborne)
          {
            fail(context, "action 'takeoff' while already flying");
          }
          airborne = true;
          took_off = true;
          break;
        case ManeuverAction::kLand:
          if (!airborne)
          {
            fail(context, "action 'land' while on the ground");
          }
          airborne = false;
          break;
        case ManeuverAction::kHover:
        case ManeuverAction::kMove:
          if (!airborne)
          {
            fail(context, std::string("action '") + toString(s.action) + "' before 'takeoff'");
          }
          break;
      }
    }
    if (!took_off)
    {
      fail(source, "the maneuver never takes off");
    }
    if (airborne)
    {
      fail(source, "the maneuver must end with 'land'");
    }
    if (plan.maneuver.back().t_ms > limits.max_maneuver_ms)
    {
      fail(source, "the maneuver lasts " + std::to_string(plan.maneuver.back().t_ms) + " ms, more than the limit of " +
                       std::to_string(limits.max_maneuver_ms) + " ms");
    }
  }
  if (plan.waypoints.empty() && plan.maneuver.empty())
  {
    fail(source, "neither waypoints nor a maneuver");
  }
}

}  // namespace ardrone_autopilot
