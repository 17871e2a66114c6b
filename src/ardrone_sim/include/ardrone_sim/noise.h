#ifndef ARDRONE_SIM_NOISE_H
#define ARDRONE_SIM_NOISE_H

#include <cstdint>

#include <Eigen/Core>

#include "ardrone_sim/random.h"

namespace ardrone_sim
{
// Random stream of each noise source: Rng(seed, stream).
enum class NoiseStream : uint64_t
{
  kVelocity = 1,
  kVelocityVertical,
  kWander,
  kAttitude,
  kTrim,
  kYawDrift,
  kImu,
  kSonar,
  kMagnetometer,
  kBarometer,
  kImageBottom,
  kImageFront,
  kVideoBottom,
  kVideoFront
};

inline Rng makeRng(uint64_t seed, NoiseStream stream)
{
  return Rng(seed, static_cast<uint64_t>(stream));
}

// Every noise source of the simulator, each with its own switch; `enabled` is the master switch
// (off = the paper's noise-free simulator: perfect hover, exact sensors, no latency). Which noise
// acts on the truth and which only on the reports:
//  - on the TRUE motion: only `wander` (the hover drift of a real drone: air, imperfect hold);
//  - on the REPORTED values only: velocity, attitude, yaw drift, imu, sonar, magnetometer,
//    barometer (navdata), and image noise, white balance, motion blur, latency, drops (video).
struct NoiseParams
{
  bool enabled = true;

  // Onboard velocity estimate error e = v_reported - v_true (horizontal), calibrated to the hover
  // statistics of section 4.1.1 (the 2-D error norm |e| has mean 0.0422 m/s and variance
  // 0.0012 m^2/s^2). A Gaussian e cannot give both (its norm is Rayleigh: variance = 0.273 mean^2,
  // here it is 0.674 mean^2), so e is a Gaussian process whose intensity drifts slowly:
  // e = sigma0 exp(s g - s^2/2) n, with n a 2-D unit Gauss-Markov process (correlation_s) and g a
  // scalar one (intensity_correlation_s). Then E|e| = sqrt(pi/2) sigma0 and
  // E|e|^2 = 2 sigma0^2 exp(s^2), which fixes sigma0 and s from the two figures.
  struct Velocity
  {
    bool enabled = true;
    double mean_abs_mps = 0.0422;
    double norm_variance_m2ps2 = 0.0012;
    // 50 ms: integrating the reported velocity over a 35 s hover then drifts ~0.07 m, the
    // paper's position figure, which it also obtained by integrating the velocity logs.
    double correlation_s = 0.05;
    double intensity_correlation_s = 2.0;
    double vertical_sigma_mps = 0.01;  // white noise on the reported vertical speed
  } velocity;

  // Hover wander of the TRUE motion while airborne: the drone's position deviates from where the
  // model puts it by a stationary, smooth random offset (a critically damped second-order
  // Gauss-Markov process per axis: standard deviation position_sigma_m, natural angular frequency
  // angular_frequency_radps, so its velocity has standard deviation sigma * omega). It wanders
  // but stays put, as the real drone's onboard position hold does.
  struct Wander
  {
    bool enabled = true;
    double position_sigma_m = 0.03;
    double vertical_position_sigma_m = 0.01;
    double angular_frequency_radps = 0.5;
  } wander;

  // Reported roll/pitch/yaw: Gauss-Markov noise plus a constant trim error on roll and pitch
  // (drawn at start, removed by /ardrone/flattrim on the ground).
  struct Attitude
  {
    bool enabled = true;
    double sigma_rad = 0.003;
    double correlation_s = 0.1;
    double trim_sigma_rad = 0.005;
  } attitude;

  // Reported yaw drifts: its rate error is a Gauss-Markov process (gyro bias).
  struct YawDrift
  {
    bool enabled = true;
    double rate_sigma_radps = 0.0005;
    double correlation_s = 60.0;
  } yaw_drift;

  // White noise on the gyro and accelerometer (phys_measures).
  struct Imu
  {
    bool enabled = true;
    double gyro_sigma_radps = 0.002;
    double accel_sigma_mps2 = 0.1;
  } imu;

  // White noise on the sonar echo range and on the fused altitude estimate.
  struct Sonar
  {
    bool enabled = true;
    double sigma_m = 0.01;
    double altitude_sigma_m = 0.005;
  } sonar;

  struct Magnetometer
  {
    bool enabled = true;
    double sigma_t = 3e-7;
  } magnetometer;

  struct Barometer
  {
    bool enabled = true;
    double sigma_pa = 10.0;
  } barometer;

  // Additive Gaussian pixel noise (8-bit levels, per channel).
  struct Image
  {
    bool enabled = true;
    double sigma = 2.0;
  } image;

  // Gray-world automatic white balance: per-channel gains (mean luminance / channel mean)^strength
  // follow the frame's channel means with a first-order lag; strength 1 makes every frame
  // neutral grey on average, the camera's partial correction is nearer 0.5.
  struct WhiteBalance
  {
    bool enabled = true;
    double time_constant_s = 0.5;
    double strength = 0.5;
  } white_balance;

  // Blur along the image motion during the exposure.
  struct MotionBlur
  {
    bool enabled = true;
    double exposure_s = 0.008;
  } motion_blur;

  // Video latency: a frame captured at t is delivered at t + latency_s + U(-jitter_s, jitter_s)
  // (never before the previous frame); its stamp stays t.
  struct VideoLatency
  {
    bool enabled = true;
    double latency_s = 0.1;
    double jitter_s = 0.01;
  } video_latency;

  struct FrameDrops
  {
    bool enabled = true;
    double probability = 0.02;
  } frame_drops;

  void validate() const;
  // Component switches combined with the master switch.
  bool on(bool component) const
  {
    return enabled && component;
  }
};

// The velocity-estimate error of NoiseParams::Velocity (2-D, m/s, heading frame).
class VelocityErrorProcess
{
public:
  VelocityErrorProcess() = default;
  VelocityErrorProcess(const NoiseParams::Velocity& params, const Rng& rng);

  Eigen::Vector2d step(double dt_s);
  // sigma0 (m/s per axis) and the log-intensity spread s for the configured statistics.
  static double sigma0(const NoiseParams::Velocity& params);
  static double intensitySpread(const NoiseParams::Velocity& params);

private:
  double sigma0_ = 0.0;
  double spread_ = 0.0;
  GaussMarkov nx_;
  GaussMarkov ny_;
  GaussMarkov g_;
};

// The true-motion wander of NoiseParams::Wander: step() returns the offset's velocity (world
// frame, m/s), which the motion model adds to the true motion.
class WanderProcess
{
public:
  WanderProcess() = default;
  WanderProcess(const NoiseParams::Wander& params, const Rng& rng);

  Eigen::Vector3d step(double dt_s);
  // The position offset (m) accumulated by the process.
  const Eigen::Vector3d& offset() const
  {
    return offset_;
  }

private:
  double omega_ = 0.0;
  Eigen::Vector3d sigma_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Rng rng_;
};

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_NOISE_H
