#include "ardrone_sim/random.h"

#include <cmath>

namespace ardrone_sim
{
namespace
{
uint64_t splitmix64(uint64_t* state)
{
  uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

uint64_t rotl(uint64_t x, int k)
{
  return (x << k) | (x >> (64 - k));
}
}  // namespace

Rng::Rng(uint64_t seed, uint64_t stream)
{
  uint64_t state = seed ^ (0xd1b54a32d192ed03ULL * (stream + 1));
  for (uint64_t& s : s_)
  {
    s = splitmix64(&state);
  }
}

uint64_t Rng::next()
{
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform()
{
  return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
}

double Rng::uniform(double lo, double hi)
{
  return lo + (hi - lo) * uniform();
}

double Rng::gaussian()
{
  if (has_spare_)
  {
    has_spare_ = false;
    return spare_;
  }
  // Box-Muller on (0, 1] x [0, 1): u1 > 0 keeps the logarithm finite.
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double phi = 2.0 * M_PI * u2;
  spare_ = r * std::sin(phi);
  has_spare_ = true;
  return r * std::cos(phi);
}

Rng Rng::split()
{
  return Rng(next(), next());
}

GaussMarkov::GaussMarkov(double sigma, double correlation_s, const Rng& rng)
    : sigma_(sigma), correlation_s_(correlation_s), rng_(rng)
{
  x_ = sigma_ * rng_.gaussian();
}

double GaussMarkov::step(double dt_s)
{
  if (dt_s != cached_dt_s_)
  {
    cached_dt_s_ = dt_s;
    a_ = correlation_s_ > 0.0 ? std::exp(-dt_s / correlation_s_) : 0.0;
    b_ = sigma_ * std::sqrt(1.0 - a_ * a_);
  }
  x_ = a_ * x_ + b_ * rng_.gaussian();
  return x_;
}

}  // namespace ardrone_sim
