// calibrate_ekf: fits the EKF's noise parameters (velocity error size and correlation, onboard yaw
// drift, sonar noise) from a bag with ground truth, prints them beside the current ones and writes a
// YAML to load on top of config/ekf.yaml.
//   calibrate_ekf BAG [--still] [--config FILE] [--out FILE]
//   calibrate_ekf --simulate-hover SECONDS [--config-dir DIR] [--out FILE]
// BAG holds /ground_truth/odometry, /ardrone/velocity, /ardrone/imu and /ardrone/sonar (what sim.launch
// records in run.bag). --still: no ground truth, the drone was held still on a textured floor (the
// hover procedure of the paper's 4.1.1): true velocity zero, true yaw constant. --simulate-hover
// generates the data with the simulator core instead (config/sim.yaml).
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <geometry_msgs/TwistWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <Eigen/Geometry>

#include "ardrone_ekf/config_yaml.h"
#include "ardrone_sim/mounts.h"
#include "ardrone_tools/dead_reckoning.h"
#include "ardrone_tools/ekf_calibration.h"

namespace
{
struct Truth
{
  double t = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();
};

double yawOf(const Eigen::Quaterniond& q)
{
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

// The bag's topics as calibration samples: each navdata sample beside the truth message nearest in
// time (within 10 ms), airborne (truth above 0.3 m) only.
ardrone_tools::CalibrationData readBag(const std::string& path, bool still, const Eigen::Isometry3d& T_base_sonar)
{
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::vector<Truth> truth;
  std::vector<std::pair<double, Eigen::Vector2d>> velocity;
  std::vector<std::pair<double, double>> yaw;
  std::vector<std::pair<double, double>> sonar;
  for (const rosbag::MessageInstance& m : rosbag::View(bag))
  {
    if (auto o = m.instantiate<nav_msgs::Odometry>(); o && m.getTopic() == "/ground_truth/odometry")
    {
      Truth t;
      t.t = o->header.stamp.toSec();
      t.p << o->pose.pose.position.x, o->pose.pose.position.y, o->pose.pose.position.z;
      const auto& q = o->pose.pose.orientation;
      t.q = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
      const Eigen::Vector3d v(o->twist.twist.linear.x, o->twist.twist.linear.y, o->twist.twist.linear.z);
      // nav_msgs/Odometry: the twist is in child_frame_id (base_link) unless that is the header's frame.
      const bool in_world = o->child_frame_id.empty() || o->child_frame_id == o->header.frame_id;
      t.v_world = in_world ? v : Eigen::Vector3d(t.q * v);
      truth.push_back(t);
    }
    else if (auto v = m.instantiate<geometry_msgs::TwistWithCovarianceStamped>();
             v && m.getTopic() == "/ardrone/velocity")
    {
      velocity.emplace_back(v->header.stamp.toSec(), Eigen::Vector2d(v->twist.twist.linear.x, v->twist.twist.linear.y));
    }
    else if (auto i = m.instantiate<sensor_msgs::Imu>(); i && m.getTopic() == "/ardrone/imu")
    {
      const auto& q = i->orientation;
      yaw.emplace_back(i->header.stamp.toSec(), yawOf(Eigen::Quaterniond(q.w, q.x, q.y, q.z)));
    }
    else if (auto r = m.instantiate<sensor_msgs::Range>(); r && m.getTopic() == "/ardrone/sonar")
    {
      if (std::isfinite(r->range) && r->range >= r->min_range && r->range < r->max_range)
      {
        sonar.emplace_back(r->header.stamp.toSec(), r->range);
      }
    }
  }
  ardrone_tools::CalibrationData data;
  data.source = path;
  if (truth.empty() && !still)
  {
    throw std::runtime_error(path + " has no /ground_truth/odometry (use --still for a drone held at rest)");
  }
  std::sort(truth.begin(), truth.end(), [](const Truth& a, const Truth& b) { return a.t < b.t; });
  const auto nearest = [&](double t) -> const Truth*
  {
    auto it = std::lower_bound(truth.begin(), truth.end(), t, [](const Truth& a, double s) { return a.t < s; });
    const Truth* best = nullptr;
    if (it != truth.end())
      best = &*it;
    if (it != truth.begin() && (best == nullptr || t - (it - 1)->t < best->t - t))
      best = &*(it - 1);
    return best != nullptr && std::abs(best->t - t) <= 0.01 ? best : nullptr;
  };
  size_t k = 0;
  for (const auto& [t, v] : velocity)
  {
    while (k + 1 < yaw.size() && yaw[k + 1].first <= t + 1e-6)
      ++k;
    if (yaw.empty() || std::abs(yaw[k].first - t) > 0.01)
      continue;
    ardrone_tools::NavSample s;
    s.t_s = t;
    s.v_reported_mps = v;
    s.yaw_reported_rad = yaw[k].second;
    if (!still)
    {
      const Truth* tr = nearest(t);
      if (tr == nullptr || tr->p.z() < 0.3)
        continue;
      const double psi = yawOf(tr->q);
      s.yaw_true_rad = psi;
      s.v_true_mps = Eigen::Rotation2Dd(-psi) * tr->v_world.head<2>();
    }
    data.nav.push_back(s);
  }
  for (const auto& [t, r] : sonar)
  {
    ardrone_tools::SonarSample s{t, r, std::numeric_limits<double>::quiet_NaN()};
    if (const Truth* tr = still ? nullptr : nearest(t))
    {
      const Eigen::Matrix3d R = tr->q.toRotationMatrix();
      const double c = -R.row(2).dot(T_base_sonar.linear() * Eigen::Vector3d::UnitX());
      const double z = tr->p.z() + R.row(2).dot(T_base_sonar.translation());
      s.expected_m = c > 0.1 ? z / c : std::numeric_limits<double>::quiet_NaN();
      if (tr->p.z() < 0.3)
        continue;
    }
    data.sonar.push_back(s);
  }
  return data;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string config_dir = ARDRONE_TOOLS_CONFIG_DIR;
  std::string config;
  std::string out = "ekf_calibration.yaml";
  std::string bag;
  double simulate_s = 0.0;
  bool still = false;
  try
  {
    for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      const auto next = [&]() -> std::string
      {
        if (i + 1 >= argc)
          throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--still")
        still = true;
      else if (a == "--config")
        config = next();
      else if (a == "--config-dir")
        config_dir = next();
      else if (a == "--out")
        out = next();
      else if (a == "--simulate-hover")
        simulate_s = std::stod(next());
      else if (!a.empty() && a[0] != '-' && bag.empty())
        bag = a;
      else
        throw std::invalid_argument("unknown argument " + a);
    }
    if (bag.empty() == !(simulate_s > 0.0))
    {
      throw std::invalid_argument("give a BAG or --simulate-hover SECONDS (see the comment at the top)");
    }
    if (config.empty())
      config = config_dir + "/ekf.yaml";
    const ardrone_ekf::EkfParams current = ardrone_ekf::loadConfigYaml(config, nullptr).ekf;
    ardrone_tools::CalibrationData data;
    std::string source;
    if (simulate_s > 0.0)
    {
      ardrone_tools::DeadReckoningSetup setup = ardrone_tools::loadSuiteSetup(config_dir, "gym", "eight", 1);
      setup.hover_s = simulate_s;
      setup.run_ekf = false;
      const ardrone_tools::FlightResult r = ardrone_tools::flyDeadReckoning(setup);
      data = r.calibration;
      source = "a " + std::to_string(static_cast<int>(simulate_s)) + " s simulated hover (config/sim.yaml)";
    }
    else
    {
      const ardrone_sim::SensorMounts mounts = ardrone_sim::loadSensorMounts(config_dir + "/frames.yaml");
      data = readBag(bag, still, mounts.T_base_sonar);
      source = bag + (still ? " (held still, no ground truth)" : "");
    }
    const ardrone_tools::NoiseFit fit = ardrone_tools::fitNoise(data);
    std::cout << ardrone_tools::formatFit(fit, current);
    std::ofstream f(out);
    f << ardrone_tools::fitYaml(fit, source);
    if (!f)
      throw std::runtime_error("cannot write " + out);
    std::cout << "wrote " << out << " (load it after config/ekf.yaml)\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "calibrate_ekf: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
