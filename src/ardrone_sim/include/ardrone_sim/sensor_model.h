#ifndef ARDRONE_SIM_SENSOR_MODEL_H
#define ARDRONE_SIM_SENSOR_MODEL_H

#include <array>
#include <cstdint>

#include <Eigen/Geometry>

#include "ardrone_sim/motion_model.h"
#include "ardrone_sim/noise.h"
#include "ardrone_sim/random.h"
#include "ardrone_sim/sonar.h"
#include "ardrone_sim/world.h"

namespace ardrone_sim
{
// Navdata state-word bits (docs/PROTOCOL.md §4.2).
namespace state_bits
{
constexpr uint32_t kFly = 1u << 0;
constexpr uint32_t kVideo = 1u << 1;
constexpr uint32_t kVision = 1u << 2;
constexpr uint32_t kAltitudeControl = 1u << 4;
constexpr uint32_t kUserFeedbackStart = 1u << 5;
constexpr uint32_t kCamera = 1u << 7;
constexpr uint32_t kBatteryLow = 1u << 15;
constexpr uint32_t kUltrasoundDeaf = 1u << 21;
constexpr uint32_t kPicVersion = 1u << 23;
constexpr uint32_t kThreadsOn = (1u << 24) | (1u << 25) | (1u << 26) | (1u << 27);
constexpr uint32_t kEmergency = 1u << 31;
}  // namespace state_bits

// Navdata option tags filled by the simulator (bit n of options_present = tag n).
namespace option_tags
{
constexpr int kDemo = 0;
constexpr int kTime = 1;
constexpr int kRawMeasures = 2;
constexpr int kPhysMeasures = 3;
constexpr int kPwm = 9;
constexpr int kAltitude = 10;
constexpr int kPressureRaw = 21;
constexpr int kMagneto = 22;
constexpr int kWindSpeed = 23;
}  // namespace option_tags

// Sensor-model parameters besides the noise (NoiseParams) and the sonar geometry (SonarParams).
struct SensorParams
{
  int drone_model = 2;  // 1 = AR.Drone 1.0 (no magnetometer, no pressure sensor), 2 = AR.Drone 2.0
  SonarParams sonar;
  // Earth's field in the world frame (T); default: Amsterdam, world x east, y north, z up.
  Eigen::Vector3d magnetic_field_world_t{0.0, 1.83e-5, -4.46e-5};
  double sea_level_pressure_pa = 101325.0;
  double temperature_c = 25.0;

  void validate() const;
};

// One navdata sample as the drone reports it, in SI units and REP-103 (the content of one
// 200 Hz navdata packet plus the sonar).
struct SensorSample
{
  double time_s = 0.0;
  uint32_t sequence = 0;
  uint32_t state_word = 0;
  uint32_t options_present = 0;
  FlightState flight_state = FlightState::kLanded;
  uint16_t ctrl_state_major = 2;
  uint16_t ctrl_state_minor = 0;
  double drone_time_s = 0.0;
  uint32_t drone_time_raw = 0;  // upper 11 bits seconds (wrapping), lower 21 bits microseconds
  double battery_percent = 100.0;
  double battery_voltage_v = 12.6;
  // Onboard attitude estimate (rad).
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  // Onboard velocity estimate: x forward, y left in the horizontal heading frame; z up (m/s).
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  // Accelerometer (eq. 1 plus gravity as an accelerometer reports it) and gyro, body frame.
  Eigen::Vector3d linear_acceleration_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
  double accelerometer_temperature_k = 300.0;
  // Fused altitude of base_link above the floor plane (does not see boxes; 0 when landed).
  double altitude_m = 0.0;
  double altitude_vz_mps = 0.0;
  // Latest sonar echo (sees boxes); `sonar_updated` marks the step that measured it.
  double sonar_range_m = 0.0;
  bool sonar_valid = false;
  bool sonar_updated = false;
  double sonar_time_s = 0.0;
  // AR.Drone 2 only (has_magnetometer / has_pressure).
  bool has_magnetometer = false;
  Eigen::Vector3d magnetic_field_t = Eigen::Vector3d::Zero();  // body frame
  double magneto_heading_rad = 0.0;
  bool has_pressure = false;
  double pressure_pa = 0.0;
  double temperature_c = 0.0;
  std::array<uint8_t, 4> motor_pwm{{0, 0, 0, 0}};
  std::array<double, 4> motor_current_a{{0.0, 0.0, 0.0, 0.0}};
  uint32_t video_frame_number = 0;
};

// The sensor model of section 3.1.2: samples every step (5 ms, 200 Hz navdata), the sonar at its
// rate, each reported quantity with the noise of NoiseParams (own random stream per source).
class SensorModel
{
public:
  SensorModel(const SensorParams& params, const NoiseParams& noise, uint64_t seed,
              const Eigen::Isometry3d& T_base_sonar);

  // The sample for `truth` after a step of dt_s (eq. 1 differences this and the previous true
  // velocity).
  const SensorSample& update(const DroneState& truth, const World& world, double dt_s);
  const SensorSample& sample() const
  {
    return sample_;
  }
  // /ardrone/flattrim: removes the roll/pitch trim error; only on the ground (returns false
  // otherwise, the firmware ignores it in flight).
  bool flatTrim(const DroneState& truth);
  // Frame number of the streaming camera, reported in navdata (video_frame_number).
  void setVideoFrameNumber(uint32_t frame_number)
  {
    sample_.video_frame_number = frame_number;
  }
  // The current velocity-estimate error (reported minus true, heading frame, m/s).
  const Eigen::Vector2d& velocityError() const
  {
    return velocity_error_;
  }
  const Sonar& sonar() const
  {
    return sonar_;
  }

private:
  SensorParams params_;
  NoiseParams noise_;
  Eigen::Isometry3d T_base_sonar_;
  Sonar sonar_;
  SensorSample sample_;
  Eigen::Vector3d prev_velocity_mps_ = Eigen::Vector3d::Zero();
  bool have_prev_ = false;
  double next_sonar_time_s_ = -1.0;  // < 0: measure with the first sample
  Eigen::Vector2d velocity_error_ = Eigen::Vector2d::Zero();
  double yaw_drift_rad_ = 0.0;
  Eigen::Vector2d trim_rad_ = Eigen::Vector2d::Zero();

  VelocityErrorProcess velocity_noise_;
  Rng velocity_z_rng_;
  GaussMarkov attitude_noise_[3];
  GaussMarkov yaw_drift_rate_;
  Rng imu_rng_;
  Rng sonar_rng_;
  Rng mag_rng_;
  Rng baro_rng_;
};

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_SENSOR_MODEL_H
