#include "ardrone_sim/noise.h"

#include <cmath>

#include "validation.h"

namespace ardrone_sim
{
void NoiseParams::validate() const
{
  using detail::requireNonNegative;
  using detail::requirePositive;
  const std::string w = "NoiseParams";
  requirePositive(w, "velocity.mean_abs_mps", velocity.mean_abs_mps);
  requirePositive(w, "velocity.norm_variance_m2ps2", velocity.norm_variance_m2ps2);
  // The norm of a 2-D Gaussian (Rayleigh) has the smallest variance for a given mean among the
  // intensity mixtures used here: variance >= (4 / pi - 1) mean^2.
  const double min_var = (4.0 / M_PI - 1.0) * velocity.mean_abs_mps * velocity.mean_abs_mps;
  if (velocity.norm_variance_m2ps2 < min_var)
  {
    detail::fail(w, "velocity.norm_variance_m2ps2", velocity.norm_variance_m2ps2,
                 "must be >= (4/pi - 1) * mean_abs_mps^2, the variance of a Rayleigh norm");
  }
  requireNonNegative(w, "velocity.correlation_s", velocity.correlation_s);
  requireNonNegative(w, "velocity.intensity_correlation_s", velocity.intensity_correlation_s);
  requireNonNegative(w, "velocity.vertical_sigma_mps", velocity.vertical_sigma_mps);
  requireNonNegative(w, "wander.position_sigma_m", wander.position_sigma_m);
  requireNonNegative(w, "wander.vertical_position_sigma_m", wander.vertical_position_sigma_m);
  detail::requireRange(w, "wander.angular_frequency_radps", wander.angular_frequency_radps, 0.01, 10.0,
                       "must be in [0.01, 10] rad/s");
  requireNonNegative(w, "attitude.sigma_rad", attitude.sigma_rad);
  requireNonNegative(w, "attitude.correlation_s", attitude.correlation_s);
  requireNonNegative(w, "attitude.trim_sigma_rad", attitude.trim_sigma_rad);
  requireNonNegative(w, "yaw_drift.rate_sigma_radps", yaw_drift.rate_sigma_radps);
  requireNonNegative(w, "yaw_drift.correlation_s", yaw_drift.correlation_s);
  requireNonNegative(w, "imu.gyro_sigma_radps", imu.gyro_sigma_radps);
  requireNonNegative(w, "imu.accel_sigma_mps2", imu.accel_sigma_mps2);
  requireNonNegative(w, "sonar.sigma_m", sonar.sigma_m);
  requireNonNegative(w, "sonar.altitude_sigma_m", sonar.altitude_sigma_m);
  requireNonNegative(w, "magnetometer.sigma_t", magnetometer.sigma_t);
  requireNonNegative(w, "barometer.sigma_pa", barometer.sigma_pa);
  detail::requireRange(w, "image.sigma", image.sigma, 0.0, 60.0, "must be in [0, 60] levels");
  requirePositive(w, "white_balance.time_constant_s", white_balance.time_constant_s);
  detail::requireRange(w, "white_balance.strength", white_balance.strength, 0.0, 1.0, "must be in [0, 1]");
  detail::requireRange(w, "motion_blur.exposure_s", motion_blur.exposure_s, 0.0, 0.1, "must be in [0, 0.1] s");
  detail::requireRange(w, "video_latency.latency_s", video_latency.latency_s, 0.0, 5.0, "must be in [0, 5] s");
  detail::requireRange(w, "video_latency.jitter_s", video_latency.jitter_s, 0.0, video_latency.latency_s,
                       "must be in [0, latency_s]");
  detail::requireRange(w, "frame_drops.probability", frame_drops.probability, 0.0, 0.9, "must be in [0, 0.9]");
}

double VelocityErrorProcess::sigma0(const NoiseParams::Velocity& p)
{
  return p.mean_abs_mps / std::sqrt(M_PI / 2.0);
}

double VelocityErrorProcess::intensitySpread(const NoiseParams::Velocity& p)
{
  const double m2 = p.mean_abs_mps * p.mean_abs_mps;
  const double exp_s2 = (p.norm_variance_m2ps2 + m2) * M_PI / (4.0 * m2);
  return std::sqrt(std::max(0.0, std::log(exp_s2)));
}

VelocityErrorProcess::VelocityErrorProcess(const NoiseParams::Velocity& params, const Rng& rng)
    : sigma0_(sigma0(params)), spread_(intensitySpread(params))
{
  Rng r = rng;
  nx_ = GaussMarkov(1.0, params.correlation_s, r.split());
  ny_ = GaussMarkov(1.0, params.correlation_s, r.split());
  g_ = GaussMarkov(1.0, params.intensity_correlation_s, r.split());
}

Eigen::Vector2d VelocityErrorProcess::step(double dt_s)
{
  const double n_x = nx_.step(dt_s);
  const double n_y = ny_.step(dt_s);
  const double g = g_.step(dt_s);
  const double intensity = sigma0_ * std::exp(spread_ * g - 0.5 * spread_ * spread_);
  return intensity * Eigen::Vector2d(n_x, n_y);
}

WanderProcess::WanderProcess(const NoiseParams::Wander& params, const Rng& rng)
    : omega_(params.angular_frequency_radps),
      sigma_(params.position_sigma_m, params.position_sigma_m, params.vertical_position_sigma_m),
      rng_(rng)
{
  // Start from the stationary distribution: offset ~ N(0, sigma^2), velocity ~ N(0, (omega sigma)^2).
  for (int i = 0; i < 3; ++i)
  {
    offset_[i] = sigma_[i] * rng_.gaussian();
    velocity_[i] = omega_ * sigma_[i] * rng_.gaussian();
  }
}

Eigen::Vector3d WanderProcess::step(double dt_s)
{
  // Critically damped oscillator driven by white noise of intensity q = 4 omega^3 sigma^2, whose
  // stationary variances are sigma^2 (offset) and (omega sigma)^2 (velocity).
  for (int i = 0; i < 3; ++i)
  {
    const double q = 4.0 * omega_ * omega_ * omega_ * sigma_[i] * sigma_[i];
    velocity_[i] +=
        (-2.0 * omega_ * velocity_[i] - omega_ * omega_ * offset_[i]) * dt_s + std::sqrt(q * dt_s) * rng_.gaussian();
    offset_[i] += velocity_[i] * dt_s;
  }
  return velocity_;
}

}  // namespace ardrone_sim
