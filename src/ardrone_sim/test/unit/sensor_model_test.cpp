// Sensor model (paper 3.1.2): accelerometer eq. 1, the sonar cone over a box and its incidence
// rejection, reported attitude and flat trim, magnetometer, pressure, navdata state and time.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "ardrone_sim/mounts.h"
#include "ardrone_sim/sensor_model.h"
#include "ardrone_sim/sonar.h"

namespace ardrone_sim
{
namespace
{
constexpr double kDt = 0.005;

World flatWorld(std::vector<Obstacle> obstacles = {})
{
  return makeWorld(cv::Mat(100, 100, CV_8UC3, cv::Scalar::all(128)), 0.1, Eigen::Vector2d(-5.0, -5.0),
                   std::move(obstacles));
}

NoiseParams noNoise()
{
  NoiseParams n;
  n.enabled = false;
  return n;
}

DroneState flying(const Eigen::Vector3d& position, double roll, double pitch, double yaw)
{
  DroneState s;
  s.flight_state = FlightState::kFlying;
  s.position_m = position;
  s.roll_rad = roll;
  s.pitch_rad = pitch;
  s.yaw_rad = yaw;
  return s;
}

// Hand-built R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpy(double roll, double pitch, double yaw)
{
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Eq. 1: a_t = (v_t - v_{t-dt}) / dt, in the body frame, plus gravity as the specific force an
// accelerometer measures (+g up when level).
TEST(SensorModel, AccelerometerIsEquation1PlusGravity)
{
  const World world = flatWorld();
  SensorModel sensors(SensorParams(), noNoise(), 1, SensorMounts::defaults().T_base_sonar);
  DroneState s = flying(Eigen::Vector3d(0, 0, 1), 0.1, -0.05, 0.3);
  s.velocity_mps = Eigen::Vector3d(1.0, 0.0, 0.0);
  sensors.update(s, world, kDt);
  s.time_s += kDt;
  s.velocity_mps = Eigen::Vector3d(1.01, 0.02, -0.005);
  const SensorSample& out = sensors.update(s, world, kDt);
  const Eigen::Vector3d a_world(0.01 / kDt, 0.02 / kDt, -0.005 / kDt);  // (2, 4, -1) m/s^2
  const Eigen::Vector3d expected = rpy(0.1, -0.05, 0.3).transpose() * (a_world + Eigen::Vector3d(0, 0, 9.80665));
  EXPECT_NEAR((out.linear_acceleration_mps2 - expected).norm(), 0.0, 1e-9);

  // Level and at rest: exactly (0, 0, g).
  SensorModel level(SensorParams(), noNoise(), 1, SensorMounts::defaults().T_base_sonar);
  DroneState rest;
  level.update(rest, world, kDt);
  const SensorSample& r = level.update(rest, world, kDt);
  EXPECT_NEAR(r.linear_acceleration_mps2.x(), 0.0, 1e-12);
  EXPECT_NEAR(r.linear_acceleration_mps2.y(), 0.0, 1e-12);
  EXPECT_NEAR(r.linear_acceleration_mps2.z(), 9.80665, 1e-12);
}

// The sonar above a box reads the distance to its top: altitude - 0.03 m mount - box height.
TEST(Sonar, ReadsAltitudeMinusBoxHeight)
{
  const World world = flatWorld({Obstacle{0.8, 0.0, 0.4, 0.6, 0.3}});
  const Sonar sonar{SonarParams()};
  const Eigen::Isometry3d T_base_sonar = SensorMounts::defaults().T_base_sonar;
  DroneState s = flying(Eigen::Vector3d(0.8, 0.0, 1.0), 0.0, 0.0, 0.4);
  const SonarEcho over_box = sonar.measure(world, s.pose() * T_base_sonar);
  ASSERT_TRUE(over_box.valid);
  EXPECT_NEAR(over_box.range_m, 1.0 - 0.03 - 0.3, 1e-9);
  EXPECT_EQ(over_box.traces_hit, 17) << "1 + 2 rings x 8 traces, all on the box top";
  s.position_m.x() = -1.0;
  const SonarEcho over_floor = sonar.measure(world, s.pose() * T_base_sonar);
  EXPECT_NEAR(over_floor.range_m, 1.0 - 0.03, 1e-9);
  // Rolled by 0.2 rad the beam is longer, but the outer ring (0.26 rad) holds a trace tilted back
  // to 0.06 rad from the vertical: the minimum is that trace's range.
  DroneState tilted = flying(Eigen::Vector3d(-1.0, 0.0, 1.0), 0.2, 0.0, 0.0);
  const SonarEcho t = sonar.measure(world, tilted.pose() * T_base_sonar);
  const Eigen::Vector3d sonar_origin = (tilted.pose() * T_base_sonar).translation();
  EXPECT_NEAR(t.range_m, sonar_origin.z() / std::cos(0.26 - 0.2), 1e-9);
}

// alpha_maxIncidence: a trace that grazes the side of a box (incidence ~75 deg) is ignored, so the
// reading stays the floor below; with the limit at 90 deg that trace gives the (shorter) side.
TEST(Sonar, IgnoresGrazingTraces)
{
  const World world = flatWorld({Obstacle{0.7, 0.0, 1.0, 1.0, 0.3}});  // side face at x = 0.2
  DroneState s = flying(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0, 0.0, 0.0);
  const Eigen::Isometry3d T_world_sonar = s.pose() * SensorMounts::defaults().T_base_sonar;
  SonarParams p;
  p.max_incidence_rad = 1.0;
  const SonarEcho strict = Sonar(p).measure(world, T_world_sonar);
  EXPECT_NEAR(strict.range_m, 0.97, 1e-9);
  EXPECT_EQ(strict.traces_grazing, 1);
  p.max_incidence_rad = M_PI / 2.0;
  const SonarEcho loose = Sonar(p).measure(world, T_world_sonar);
  // The outer-ring trace towards +x leaves at 0.26 rad and meets x = 0.2 at 0.2 / sin(0.26).
  EXPECT_NEAR(loose.range_m, 0.2 / std::sin(0.26), 1e-9);
  EXPECT_EQ(loose.traces_grazing, 0);
}

TEST(Sonar, RangeLimitsAndBoxIntersection)
{
  SonarParams p;
  p.max_range_m = 2.0;
  const World world = flatWorld();
  DroneState high = flying(Eigen::Vector3d(0, 0, 3.0), 0, 0, 0);
  const SonarEcho e = Sonar(p).measure(world, high.pose() * SensorMounts::defaults().T_base_sonar);
  EXPECT_FALSE(e.valid);
  EXPECT_DOUBLE_EQ(e.range_m, 2.0);
  double t = 0.0;
  Eigen::Vector3d n;
  const Obstacle box{0.0, 0.0, 1.0, 1.0, 1.0};
  ASSERT_TRUE(intersectBox(box, Eigen::Vector3d(-2, 0, 0.5), Eigen::Vector3d(1, 0, 0), &t, &n));
  EXPECT_DOUBLE_EQ(t, 1.5);
  EXPECT_EQ(n, -Eigen::Vector3d::UnitX());
  EXPECT_FALSE(intersectBox(box, Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(1, 0, 0), &t, &n)) << "inside";
  EXPECT_FALSE(intersectBox(box, Eigen::Vector3d(-2, 0, 1.5), Eigen::Vector3d(1, 0, 0), &t, &n)) << "above";
  p.rings = -1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(SensorModel, SonarAtItsRateSeesTheBox)
{
  const World world = flatWorld({Obstacle{0.0, 0.0, 1.0, 1.0, 0.35}});
  SensorModel sensors(SensorParams(), noNoise(), 1, SensorMounts::defaults().T_base_sonar);
  DroneState s = flying(Eigen::Vector3d(0, 0, 0.8), 0, 0, 0);
  std::vector<double> times;
  for (int i = 0; i < 200; ++i)
  {
    s.time_s = (i + 1) * kDt;
    const SensorSample& out = sensors.update(s, world, kDt);
    if (out.sonar_updated)
    {
      times.push_back(out.sonar_time_s);
    }
    EXPECT_NEAR(out.sonar_range_m, 0.8 - 0.03 - 0.35, 1e-9);
    EXPECT_NEAR(out.altitude_m, 0.8, 1e-12) << "the fused altitude does not see the box";
  }
  // 25 Hz: the first echo with the first sample, then every 40 ms: 25 in 1 s.
  ASSERT_EQ(times.size(), 25u);
  for (std::size_t i = 1; i < times.size(); ++i)
  {
    EXPECT_NEAR(times[i] - times[i - 1], 0.04, 1e-9);
  }
}

TEST(SensorModel, AttitudeTrimAndFlatTrim)
{
  const World world = flatWorld();
  NoiseParams n = noNoise();
  SensorModel exact(SensorParams(), n, 1, SensorMounts::defaults().T_base_sonar);
  DroneState s = flying(Eigen::Vector3d(0, 0, 1), 0.02, -0.03, 1.0);
  const SensorSample& e = exact.update(s, world, kDt);
  EXPECT_DOUBLE_EQ(e.roll_rad, 0.02);
  EXPECT_DOUBLE_EQ(e.pitch_rad, -0.03);
  EXPECT_DOUBLE_EQ(e.yaw_rad, 1.0);

  n.enabled = true;
  n.attitude.sigma_rad = 0.0;
  n.yaw_drift.enabled = false;
  n.attitude.trim_sigma_rad = 0.01;
  SensorModel trimmed(SensorParams(), n, 3, SensorMounts::defaults().T_base_sonar);
  const SensorSample& t1 = trimmed.update(s, world, kDt);
  const double trim_roll = t1.roll_rad - 0.02;
  EXPECT_GT(std::abs(trim_roll), 1e-5) << "a trim error is drawn";
  EXPECT_FALSE(trimmed.flatTrim(s)) << "refused in flight";
  DroneState landed;
  landed.yaw_rad = 1.0;
  EXPECT_TRUE(trimmed.flatTrim(landed));
  const SensorSample& t2 = trimmed.update(landed, world, kDt);
  EXPECT_DOUBLE_EQ(t2.roll_rad, 0.0);
  EXPECT_DOUBLE_EQ(t2.pitch_rad, 0.0);
}

TEST(SensorModel, YawDriftAccumulates)
{
  const World world = flatWorld();
  NoiseParams n = noNoise();
  n.enabled = true;
  n.attitude.enabled = false;
  n.yaw_drift.rate_sigma_radps = 0.01;
  n.yaw_drift.correlation_s = 1e6;
  SensorModel sensors(SensorParams(), n, 5, SensorMounts::defaults().T_base_sonar);
  DroneState s = flying(Eigen::Vector3d(0, 0, 1), 0, 0, 0);
  const double y1 = sensors.update(s, world, kDt).yaw_rad;
  for (int i = 0; i < 2000; ++i)
  {
    sensors.update(s, world, kDt);
  }
  const double y2 = sensors.sample().yaw_rad;
  // A nearly constant rate: the drift after 10 s is 2000 times the first step's.
  EXPECT_GT(std::abs(y2), 100.0 * std::abs(y1));
  EXPECT_LT(std::abs(y2), 1.0);
}

TEST(SensorModel, MagnetometerAndPressure)
{
  const World world = flatWorld();
  SensorParams p;
  SensorModel sensors(p, noNoise(), 1, SensorMounts::defaults().T_base_sonar);
  DroneState s = flying(Eigen::Vector3d(0, 0, 1.0), 0.05, -0.02, 0.7);
  const SensorSample& out = sensors.update(s, world, kDt);
  ASSERT_TRUE(out.has_magnetometer);
  EXPECT_NEAR(out.magnetic_field_t.norm(), p.magnetic_field_world_t.norm(), 1e-15);
  EXPECT_NEAR((out.magnetic_field_t - rpy(0.05, -0.02, 0.7).transpose() * p.magnetic_field_world_t).norm(), 0.0, 1e-15);
  EXPECT_NEAR(out.magneto_heading_rad, 0.7, 1e-9);
  ASSERT_TRUE(out.has_pressure);
  // Standard atmosphere: about -12 Pa per metre near sea level.
  EXPECT_NEAR(out.pressure_pa - p.sea_level_pressure_pa, -11.95, 0.1);
  EXPECT_DOUBLE_EQ(out.temperature_c, 25.0);

  SensorParams one;
  one.drone_model = 1;
  SensorModel ar1(one, noNoise(), 1, SensorMounts::defaults().T_base_sonar);
  const SensorSample& o1 = ar1.update(s, world, kDt);
  EXPECT_FALSE(o1.has_magnetometer);
  EXPECT_FALSE(o1.has_pressure);
  EXPECT_EQ(o1.options_present & (1u << option_tags::kMagneto), 0u);
  EXPECT_NE(out.options_present & (1u << option_tags::kMagneto), 0u);
  EXPECT_NE(out.options_present & (1u << option_tags::kDemo), 0u);
}

TEST(SensorModel, StateWordTimeAndVelocityFrame)
{
  const World world = flatWorld();
  SensorModel sensors(SensorParams(), noNoise(), 1, SensorMounts::defaults().T_base_sonar);
  DroneState s = flying(Eigen::Vector3d(0, 0, 1.0), 0, 0, M_PI / 2.0);
  s.time_s = 3.25;
  s.velocity_mps = Eigen::Vector3d(0.0, 0.5, 0.1);  // world +y = forward at yaw 90 deg
  s.battery_low = true;
  const SensorSample& out = sensors.update(s, world, kDt);
  EXPECT_EQ(out.drone_time_raw, (3u << 21) | 250000u);
  EXPECT_DOUBLE_EQ(out.drone_time_s, 3.25);
  EXPECT_NE(out.state_word & state_bits::kFly, 0u);
  EXPECT_NE(out.state_word & state_bits::kBatteryLow, 0u);
  EXPECT_EQ(out.state_word & state_bits::kEmergency, 0u);
  EXPECT_EQ(out.ctrl_state_major, 3);
  EXPECT_NEAR(out.velocity_mps.x(), 0.5, 1e-12);
  EXPECT_NEAR(out.velocity_mps.y(), 0.0, 1e-12);
  EXPECT_NEAR(out.velocity_mps.z(), 0.1, 1e-12);
  EXPECT_EQ(out.sequence, 1u);
  EXPECT_EQ(out.motor_pwm[0], 165) << "hover PWM at zero vertical acceleration";

  s.flight_state = FlightState::kEmergency;
  s.velocity_mps.setZero();
  const SensorSample& em = sensors.update(s, world, kDt);
  EXPECT_NE(em.state_word & state_bits::kEmergency, 0u);
  EXPECT_EQ(em.state_word & state_bits::kFly, 0u);
  EXPECT_EQ(em.ctrl_state_major, 0);
  EXPECT_EQ(em.motor_pwm[0], 0);
  EXPECT_EQ(em.sequence, 2u);
}

TEST(SensorModel, VelocityNoiseCalibration)
{
  // sigma0 and the intensity spread reproduce the two hover figures in expectation.
  NoiseParams::Velocity v;
  const double s0 = VelocityErrorProcess::sigma0(v);
  const double s = VelocityErrorProcess::intensitySpread(v);
  EXPECT_NEAR(std::sqrt(M_PI / 2.0) * s0, 0.0422, 1e-12);
  EXPECT_NEAR(2.0 * s0 * s0 * std::exp(s * s) - 0.0422 * 0.0422, 0.0012, 1e-12);
  NoiseParams bad;
  bad.velocity.norm_variance_m2ps2 = 0.0001;  // below the Rayleigh variance 0.273 * mean^2
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace ardrone_sim
