#include "ardrone_sim/sensor_model.h"

#include <algorithm>
#include <cmath>

#include "ardrone_common/angles.h"
#include "validation.h"
#include "visual_map/camera_model.h"

namespace ardrone_sim
{
namespace
{
// PWM of a motor in hover (0-255).
constexpr double kHoverPwm = 165.0;

}  // namespace

void SensorParams::validate() const
{
  if (drone_model != 1 && drone_model != 2)
  {
    detail::fail("SensorParams", "drone_model", drone_model, "must be 1 (AR.Drone 1.0) or 2 (AR.Drone 2.0)");
  }
  sonar.validate();
  for (int i = 0; i < 3; ++i)
  {
    detail::requireFinite("SensorParams", "magnetic_field_world_t[" + std::to_string(i) + "]",
                          magnetic_field_world_t[i]);
  }
  detail::requirePositive("SensorParams", "sea_level_pressure_pa", sea_level_pressure_pa);
  detail::requireRange("SensorParams", "temperature_c", temperature_c, -50.0, 80.0, "must be in [-50, 80] deg C");
}

SensorModel::SensorModel(const SensorParams& params, const NoiseParams& noise, uint64_t seed,
                         const Eigen::Isometry3d& T_base_sonar)
    : params_(params), noise_(noise), T_base_sonar_(T_base_sonar), sonar_(params.sonar)
{
  params_.validate();
  noise_.validate();
  velocity_noise_ = VelocityErrorProcess(noise_.velocity, makeRng(seed, NoiseStream::kVelocity));
  velocity_z_rng_ = makeRng(seed, NoiseStream::kVelocityVertical);
  Rng attitude = makeRng(seed, NoiseStream::kAttitude);
  for (GaussMarkov& gm : attitude_noise_)
  {
    gm = GaussMarkov(noise_.attitude.sigma_rad, noise_.attitude.correlation_s, attitude.split());
  }
  Rng trim = makeRng(seed, NoiseStream::kTrim);
  trim_rad_ = noise_.attitude.trim_sigma_rad * Eigen::Vector2d(trim.gaussian(), trim.gaussian());
  yaw_drift_rate_ = GaussMarkov(noise_.yaw_drift.rate_sigma_radps, noise_.yaw_drift.correlation_s,
                                makeRng(seed, NoiseStream::kYawDrift));
  imu_rng_ = makeRng(seed, NoiseStream::kImu);
  sonar_rng_ = makeRng(seed, NoiseStream::kSonar);
  mag_rng_ = makeRng(seed, NoiseStream::kMagnetometer);
  baro_rng_ = makeRng(seed, NoiseStream::kBarometer);
  sample_.has_magnetometer = params_.drone_model == 2;
  sample_.has_pressure = params_.drone_model == 2;
}

bool SensorModel::flatTrim(const DroneState& truth)
{
  if (truth.flight_state != FlightState::kLanded)
  {
    return false;
  }
  trim_rad_.setZero();
  return true;
}

const SensorSample& SensorModel::update(const DroneState& truth, const World& world, double dt_s)
{
  const NoiseParams& nz = noise_;
  SensorSample& s = sample_;
  const bool airborne = truth.airborne();
  s.time_s = truth.time_s;
  ++s.sequence;
  s.flight_state = truth.flight_state;
  s.ctrl_state_major = ctrlStateMajor(truth.flight_state);
  s.ctrl_state_minor = 0;
  s.battery_percent = truth.battery_percent;
  s.battery_voltage_v = truth.battery_voltage_v;
  s.drone_time_s = truth.time_s;
  const uint64_t us_total = static_cast<uint64_t>(std::llround(truth.time_s * 1e6));
  const uint32_t secs = static_cast<uint32_t>((us_total / 1000000u) & 0x7FFu);
  const uint32_t usecs = static_cast<uint32_t>(us_total % 1000000u);
  s.drone_time_raw = (secs << 21) | usecs;

  // Attitude as the onboard filter reports it: truth + trim error + noise, yaw + drift.
  const bool att_on = nz.on(nz.attitude.enabled);
  const Eigen::Vector3d att_noise =
      att_on
          ? Eigen::Vector3d(attitude_noise_[0].step(dt_s), attitude_noise_[1].step(dt_s), attitude_noise_[2].step(dt_s))
          : Eigen::Vector3d::Zero();
  const Eigen::Vector2d trim = att_on ? trim_rad_ : Eigen::Vector2d::Zero();
  double yaw_rate_error_radps = 0.0;
  if (nz.on(nz.yaw_drift.enabled))
  {
    yaw_rate_error_radps = yaw_drift_rate_.step(dt_s);
    yaw_drift_rad_ += yaw_rate_error_radps * dt_s;
  }
  s.roll_rad = truth.roll_rad + trim.x() + att_noise.x();
  s.pitch_rad = truth.pitch_rad + trim.y() + att_noise.y();
  s.yaw_rad = ardrone_common::wrapAngle(truth.yaw_rad + yaw_drift_rad_ + att_noise.z());

  // Onboard velocity estimate (heading frame), noisy only while airborne.
  const Eigen::Vector3d v_h = truth.headingVelocity();
  velocity_error_.setZero();
  double vz_noise = 0.0;
  if (nz.on(nz.velocity.enabled))
  {
    const Eigen::Vector2d e = velocity_noise_.step(dt_s);
    const double n_z = velocity_z_rng_.gaussian();
    if (airborne)
    {
      velocity_error_ = e;
      vz_noise = nz.velocity.vertical_sigma_mps * n_z;
    }
  }
  s.velocity_mps = Eigen::Vector3d(v_h.x() + velocity_error_.x(), v_h.y() + velocity_error_.y(), v_h.z() + vz_noise);

  // Accelerometer, eq. 1: a_t = (v_t - v_{t-dt}) / dt in the world, plus gravity as specific
  // force, rotated into the body frame.
  const Eigen::Vector3d v_prev = have_prev_ ? prev_velocity_mps_ : truth.velocity_mps;
  const Eigen::Vector3d a_world = (truth.velocity_mps - v_prev) / dt_s;
  prev_velocity_mps_ = truth.velocity_mps;
  have_prev_ = true;
  const Eigen::Matrix3d R = truth.rotation();
  Eigen::Vector3d accel = R.transpose() * (a_world + Eigen::Vector3d(0.0, 0.0, kGravityMps2));
  // The onboard yaw is the integrated gyro: the rate error that drifts it is the z gyro's bias.
  Eigen::Vector3d gyro = truth.angular_velocity_radps + Eigen::Vector3d(0.0, 0.0, yaw_rate_error_radps);
  if (nz.on(nz.imu.enabled))
  {
    for (int i = 0; i < 3; ++i)
    {
      accel[i] += nz.imu.accel_sigma_mps2 * imu_rng_.gaussian();
      gyro[i] += nz.imu.gyro_sigma_radps * imu_rng_.gaussian();
    }
  }
  s.linear_acceleration_mps2 = accel;
  s.angular_velocity_radps = gyro;

  // Fused altitude: base_link above the floor plane, 0 on the ground (the firmware's altd).
  const bool sonar_noise = nz.on(nz.sonar.enabled);
  const double alt_noise = sonar_noise ? nz.sonar.altitude_sigma_m * sonar_rng_.gaussian() : 0.0;
  s.altitude_m = airborne ? std::max(0.0, truth.position_m.z() + alt_noise) : 0.0;
  s.altitude_vz_mps = s.velocity_mps.z();

  // Sonar at its own rate.
  s.sonar_updated = false;
  if (next_sonar_time_s_ < 0.0)
  {
    next_sonar_time_s_ = truth.time_s;
  }
  if (truth.time_s + 1e-9 >= next_sonar_time_s_)
  {
    next_sonar_time_s_ += 1.0 / params_.sonar.rate_hz;
    if (next_sonar_time_s_ < truth.time_s)
    {
      next_sonar_time_s_ = truth.time_s + 1.0 / params_.sonar.rate_hz;
    }
    const SonarEcho echo = sonar_.measure(world, truth.pose() * T_base_sonar_);
    double range = echo.range_m;
    if (echo.valid && sonar_noise)
    {
      range = std::clamp(range + nz.sonar.sigma_m * sonar_rng_.gaussian(), params_.sonar.min_range_m,
                         params_.sonar.max_range_m);
    }
    s.sonar_range_m = range;
    s.sonar_valid = echo.valid;
    s.sonar_updated = true;
    s.sonar_time_s = truth.time_s;
  }

  // Magnetometer and barometer (AR.Drone 2).
  if (s.has_magnetometer)
  {
    Eigen::Vector3d b = R.transpose() * params_.magnetic_field_world_t;
    if (nz.on(nz.magnetometer.enabled))
    {
      for (int i = 0; i < 3; ++i)
      {
        b[i] += nz.magnetometer.sigma_t * mag_rng_.gaussian();
      }
    }
    s.magnetic_field_t = b;
    // Tilt-compensated heading with the reported roll and pitch, relative to the world field.
    const Eigen::Matrix3d R_tilt = visual_map::rotationFromRpy(s.roll_rad, s.pitch_rad, 0.0);
    const Eigen::Vector3d b_h = R_tilt * b;
    const Eigen::Vector3d& bw = params_.magnetic_field_world_t;
    s.magneto_heading_rad = ardrone_common::wrapAngle(std::atan2(bw.y(), bw.x()) - std::atan2(b_h.y(), b_h.x()));
  }
  if (s.has_pressure)
  {
    const double p = params_.sea_level_pressure_pa * std::pow(1.0 - 2.25577e-5 * truth.position_m.z(), 5.25588);
    s.pressure_pa = p + (nz.on(nz.barometer.enabled) ? nz.barometer.sigma_pa * baro_rng_.gaussian() : 0.0);
    s.temperature_c = params_.temperature_c;
  }

  // Motors: thrust balancing gravity and the vertical acceleration, shared by four motors.
  if (motorsOn(truth.flight_state))
  {
    const double tilt = std::max(0.2, std::cos(truth.roll_rad) * std::cos(truth.pitch_rad));
    const double ratio = std::max(0.0, (kGravityMps2 + truth.acceleration_mps2.z()) / kGravityMps2 / tilt);
    const double pwm = std::clamp(kHoverPwm * std::sqrt(ratio), 0.0, 255.0);
    for (int i = 0; i < 4; ++i)
    {
      s.motor_pwm[i] = static_cast<uint8_t>(std::lround(pwm));
      s.motor_current_a[i] = 0.3 + 3.0 * (pwm / 255.0) * (pwm / 255.0);
    }
  }
  else
  {
    s.motor_pwm = {{0, 0, 0, 0}};
    s.motor_current_a = {{0.0, 0.0, 0.0, 0.0}};
  }

  // State word and option blocks.
  uint32_t w =
      state_bits::kVideo | state_bits::kVision | state_bits::kCamera | state_bits::kPicVersion | state_bits::kThreadsOn;
  if (airborne && truth.flight_state != FlightState::kEmergency)
  {
    w |= state_bits::kFly | state_bits::kAltitudeControl;
  }
  if (truth.flight_state == FlightState::kTakingOff || truth.flight_state == FlightState::kHovering ||
      truth.flight_state == FlightState::kFlying)
  {
    w |= state_bits::kUserFeedbackStart;
  }
  if (truth.battery_low)
  {
    w |= state_bits::kBatteryLow;
  }
  if (!s.sonar_valid && airborne)
  {
    w |= state_bits::kUltrasoundDeaf;
  }
  if (truth.flight_state == FlightState::kEmergency)
  {
    w |= state_bits::kEmergency;
  }
  s.state_word = w;
  uint32_t options = (1u << option_tags::kDemo) | (1u << option_tags::kTime) | (1u << option_tags::kRawMeasures) |
                     (1u << option_tags::kPhysMeasures) | (1u << option_tags::kPwm) | (1u << option_tags::kAltitude);
  if (params_.drone_model == 2)
  {
    options |= (1u << option_tags::kPressureRaw) | (1u << option_tags::kMagneto) | (1u << option_tags::kWindSpeed);
  }
  s.options_present = options;
  return s;
}

}  // namespace ardrone_sim
