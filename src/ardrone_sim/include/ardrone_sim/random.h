#ifndef ARDRONE_SIM_RANDOM_H
#define ARDRONE_SIM_RANDOM_H

#include <cstdint>

namespace ardrone_sim
{
// Deterministic random source: xoshiro256** seeded through splitmix64 from (seed, stream).
// Every noise source owns its own stream, so switching one source off leaves the numbers of the
// others unchanged. Gaussians come from our own Box-Muller transform, so a seed gives the same
// sequence with any standard library.
class Rng
{
public:
  explicit Rng(uint64_t seed = 0, uint64_t stream = 0);

  uint64_t next();
  // Uniform in [0, 1), 53 random bits.
  double uniform();
  double uniform(double lo, double hi);
  // Standard normal N(0, 1).
  double gaussian();
  // An independent generator seeded from this one (advances this one by one draw).
  Rng split();

private:
  uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// First-order Gauss-Markov process dx = -x / tau dt + noise, stationary standard deviation
// sigma, correlation time tau (s). Discretised exactly for a step dt:
// x_k+1 = a x_k + sigma sqrt(1 - a^2) n_k with a = exp(-dt / tau). tau <= 0 gives white noise.
// Starts from a draw of the stationary distribution.
class GaussMarkov
{
public:
  GaussMarkov() = default;
  GaussMarkov(double sigma, double correlation_s, const Rng& rng);

  double step(double dt_s);
  double value() const
  {
    return x_;
  }

private:
  double sigma_ = 0.0;
  double correlation_s_ = 0.0;
  double cached_dt_s_ = -1.0;
  double a_ = 0.0;
  double b_ = 0.0;
  double x_ = 0.0;
  Rng rng_;
};

}  // namespace ardrone_sim

#endif  // ARDRONE_SIM_RANDOM_H
