#include "ardrone_tools/ekf_calibration.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace ardrone_tools
{
namespace
{
constexpr double kSegmentGapS = 0.1;

double sq(double v)
{
  return v * v;
}

double wrap(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

double median(std::vector<double> v)
{
  if (v.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  return v[mid];
}

// Robust standard deviation (1.4826 MAD) about the median.
double robustSigma(const std::vector<double>& v)
{
  const double m = median(v);
  std::vector<double> d(v.size());
  for (size_t i = 0; i < v.size(); ++i)
  {
    d[i] = std::abs(v[i] - m);
  }
  return 1.4826 * median(d);
}

// Value with an approximate 95 % interval from per-block values (mean +- 2 standard errors).
Estimate fromBlocks(double value, const std::vector<double>& blocks)
{
  Estimate e;
  e.value = value;
  e.valid = std::isfinite(value);
  if (blocks.size() < 2)
  {
    e.low = e.high = value;
    return e;
  }
  const double mean = std::accumulate(blocks.begin(), blocks.end(), 0.0) / blocks.size();
  double ss = 0.0;
  for (double b : blocks)
  {
    ss += sq(b - mean);
  }
  const double se = std::sqrt(ss / (blocks.size() - 1) / blocks.size());
  e.low = std::max(0.0, value - 2.0 * se);
  e.high = value + 2.0 * se;
  return e;
}

// [begin, end) index ranges of the contiguous segments of the navdata.
std::vector<std::pair<size_t, size_t>> segments(const std::vector<NavSample>& nav)
{
  std::vector<std::pair<size_t, size_t>> out;
  size_t start = 0;
  for (size_t i = 1; i <= nav.size(); ++i)
  {
    if (i == nav.size() || nav[i].t_s - nav[i - 1].t_s > kSegmentGapS || nav[i].t_s <= nav[i - 1].t_s)
    {
      if (i > start)
      {
        out.emplace_back(start, i);
      }
      start = i;
    }
  }
  return out;
}

// Variance of the sum of n samples of a unit-variance first-order Gauss-Markov sequence with lag-1
// correlation phi: n (1 + phi) / (1 - phi) - 2 phi (1 - phi^n) / (1 - phi)^2.
double gmSumVariance(double phi, double n)
{
  if (phi <= 0.0)
  {
    return n;
  }
  return n * (1.0 + phi) / (1.0 - phi) - 2.0 * phi * (1.0 - std::pow(phi, n)) / sq(1.0 - phi);
}

// The lag-1 correlation phi whose sums over n samples have the given variance ratio (sum variance over
// per-sample variance), by bisection; 0 for a ratio at or below n (white or anti-correlated).
double solvePhi(double ratio, double n)
{
  if (!(ratio > n))
  {
    return 0.0;
  }
  double lo = 0.0, hi = 1.0 - 1e-12;
  for (int it = 0; it < 200; ++it)
  {
    const double mid = 0.5 * (lo + hi);
    (gmSumVariance(mid, n) < ratio ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct VelocityFitResult
{
  double sigma = 0.0;
  double tau = 0.0;
};

// Velocity error: per-axis variance of e = reported - true, and the correlation time that gives the
// sums of e over windows of the data's variance (the EKF's white-equivalent model, exact for a
// first-order Gauss-Markov error at the sampling interval dt).
VelocityFitResult fitVelocity(const std::vector<NavSample>& nav, size_t begin, size_t end, double window_s, double dt)
{
  VelocityFitResult r;
  double s2 = 0.0;
  size_t n = 0;
  const size_t per_window = std::max<size_t>(2, static_cast<size_t>(std::lround(window_s / dt)));
  double w2 = 0.0;
  size_t windows = 0;
  for (const auto& [b, e] : segments(std::vector<NavSample>(nav.begin() + begin, nav.begin() + end)))
  {
    for (size_t w = b; w + per_window <= e; w += per_window)
    {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (size_t i = w; i < w + per_window; ++i)
      {
        const Eigen::Vector2d err = nav[begin + i].v_reported_mps - nav[begin + i].v_true_mps;
        sum += err;
        s2 += err.squaredNorm();
        n += 2;
      }
      w2 += sum.squaredNorm();
      windows += 2;
    }
  }
  if (n == 0 || windows == 0)
  {
    r.sigma = r.tau = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const double var = s2 / n;
  r.sigma = std::sqrt(var);
  const double phi = solvePhi(w2 / windows / var, static_cast<double>(per_window));
  r.tau = phi > 0.0 ? -dt / std::log(phi) : 0.0;
  return r;
}

// Structure function of the yaw drift d = unwrap(onboard - true): D(T) = mean (d(t + T) - d(t))^2.
struct YawFitResult
{
  double rate_sigma = std::numeric_limits<double>::quiet_NaN();
  double tau = std::numeric_limits<double>::quiet_NaN();
  double noise_sigma = std::numeric_limits<double>::quiet_NaN();
  double longest_s = 0.0;
};

// Model: D(T) = 2 s_n^2 + 2 s_b^2 tau^2 (T / tau - 1 + exp(-T / tau)): a short-term noise of standard
// deviation s_n (decorrelated at the lags used, >= 1 s) plus the integral of a Gauss-Markov rate (s_b,
// tau). Fitted in relative least squares: tau on a log grid, (s_n^2, s_b^2) linear for each tau.
YawFitResult fitYaw(const std::vector<NavSample>& nav, double max_lag_fraction)
{
  YawFitResult r;
  constexpr double kStep = 0.1;  // resample the drift every 0.1 s
  std::vector<std::vector<double>> drifts;
  for (const auto& [b, e] : segments(nav))
  {
    std::vector<double> d;
    double next = nav[b].t_s;
    double prev = 0.0, unwrapped = 0.0;
    bool first = true;
    for (size_t i = b; i < e; ++i)
    {
      const double raw = wrap(nav[i].yaw_reported_rad - nav[i].yaw_true_rad);
      unwrapped = first ? raw : unwrapped + wrap(raw - prev);
      prev = raw;
      first = false;
      if (nav[i].t_s + 1e-9 >= next)
      {
        d.push_back(unwrapped);
        next += kStep;
      }
    }
    r.longest_s = std::max(r.longest_s, d.size() * kStep);
    drifts.push_back(std::move(d));
  }
  std::vector<double> lags, values;
  for (double lag = 1.0; lag <= max_lag_fraction * r.longest_s + 1e-9; lag *= std::sqrt(2.0))
  {
    const size_t k = static_cast<size_t>(std::lround(lag / kStep));
    double sum = 0.0;
    size_t n = 0;
    for (const auto& d : drifts)
    {
      for (size_t i = 0; i + k < d.size(); ++i)
      {
        sum += sq(d[i + k] - d[i]);
        ++n;
      }
    }
    if (n > 0 && sum > 0.0)
    {
      lags.push_back(k * kStep);
      values.push_back(sum / n);
    }
  }
  if (lags.size() < 4)
  {
    return r;
  }
  double best = std::numeric_limits<double>::infinity();
  for (double tau = 0.5; tau <= 1e4; tau *= 1.02)
  {
    // Weighted (1 / D_obs) linear least squares for a = 2 s_n^2 and b = s_b^2, both >= 0.
    double A00 = 0.0, A01 = 0.0, A11 = 0.0, y0 = 0.0, y1 = 0.0;
    std::vector<double> g(lags.size());
    for (size_t i = 0; i < lags.size(); ++i)
    {
      const double T = lags[i];
      g[i] = 2.0 * tau * tau * (T / tau - 1.0 + std::exp(-T / tau));
      const double w = 1.0 / sq(values[i]);
      A00 += w;
      A01 += w * g[i];
      A11 += w * g[i] * g[i];
      y0 += w * values[i];
      y1 += w * g[i] * values[i];
    }
    const double det = A00 * A11 - A01 * A01;
    double a = det != 0.0 ? (A11 * y0 - A01 * y1) / det : 0.0;
    double b = det != 0.0 ? (A00 * y1 - A01 * y0) / det : 0.0;
    if (a < 0.0)
    {
      a = 0.0;
      b = y1 / A11;
    }
    if (b <= 0.0)
    {
      continue;
    }
    double cost = 0.0;
    for (size_t i = 0; i < lags.size(); ++i)
    {
      cost += sq((a + b * g[i]) / values[i] - 1.0);
    }
    if (cost < best)
    {
      best = cost;
      r.rate_sigma = std::sqrt(b);
      r.tau = tau;
      r.noise_sigma = std::sqrt(0.5 * a);
    }
  }
  return r;
}

std::string fmt(double v, int precision = 5)
{
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

std::string interval(const Estimate& e)
{
  if (!e.valid)
  {
    return "n/a";
  }
  return "[" + fmt(e.low, 3) + ", " + fmt(e.high, 3) + "]";
}
}  // namespace

NoiseFit fitNoise(const CalibrationData& data, const FitOptions& options)
{
  NoiseFit fit;
  const std::vector<NavSample>& nav = data.nav;
  const auto segs = segments(nav);
  for (const auto& [b, e] : segs)
  {
    fit.nav_duration_s += nav[e - 1].t_s - nav[b].t_s;
  }
  fit.nav_samples = nav.size();
  if (fit.nav_duration_s < 20.0)
  {
    std::ostringstream s;
    s << "calibration needs at least 20 s of airborne navdata, " << data.source << " has " << fit.nav_duration_s
      << " s";
    throw std::invalid_argument(s.str());
  }
  std::vector<double> dts;
  for (size_t i = 1; i < nav.size(); ++i)
  {
    const double d = nav[i].t_s - nav[i - 1].t_s;
    if (d > 0.0 && d <= kSegmentGapS)
    {
      dts.push_back(d);
    }
  }
  const double dt = median(dts);

  // Velocity: whole data, then blocks for the interval.
  const VelocityFitResult v = fitVelocity(nav, 0, nav.size(), options.velocity_window_s, dt);
  std::vector<double> sig_blocks, tau_blocks;
  const int blocks = std::max(2, options.blocks);
  for (int k = 0; k < blocks; ++k)
  {
    const size_t b = nav.size() * k / blocks, e = nav.size() * (k + 1) / blocks;
    const VelocityFitResult vb = fitVelocity(nav, b, e, options.velocity_window_s, dt);
    if (std::isfinite(vb.sigma))
    {
      sig_blocks.push_back(vb.sigma);
      tau_blocks.push_back(vb.tau);
    }
  }
  fit.velocity_sigma_mps = fromBlocks(v.sigma, sig_blocks);
  fit.velocity_correlation_s = fromBlocks(v.tau, tau_blocks);

  // Yaw drift. Interval: the data hold about duration / (2 tau) independent stretches of the rate, so
  // the relative standard error of s_b is about 1 / sqrt(2 N) and of tau about sqrt(2 / N).
  const YawFitResult y = fitYaw(nav, options.max_lag_fraction);
  if (std::isfinite(y.rate_sigma))
  {
    const double n_eff = std::max(1.0, fit.nav_duration_s / (2.0 * y.tau));
    const double rs = 1.0 / std::sqrt(2.0 * n_eff), rt = std::sqrt(2.0 / n_eff);
    fit.yaw_rate_sigma_radps = {y.rate_sigma, y.rate_sigma * std::max(0.0, 1.0 - 2.0 * rs),
                                y.rate_sigma * (1.0 + 2.0 * rs), true};
    fit.yaw_rate_correlation_s = {y.tau, y.tau * std::max(0.0, 1.0 - 2.0 * rt), y.tau * (1.0 + 2.0 * rt), true};
    fit.yaw_noise_sigma_rad = {y.noise_sigma, y.noise_sigma, y.noise_sigma, true};
  }

  // Sonar: residual against the model at the true pose when known, else second differences of the
  // echo (white noise of sigma gives r_k - (r_k-1 + r_k+1) / 2 a variance of 1.5 sigma^2).
  std::vector<double> res;
  fit.sonar_from_truth =
      !data.sonar.empty() && std::all_of(data.sonar.begin(), data.sonar.end(),
                                         [](const SonarSample& s) { return std::isfinite(s.expected_m); });
  if (fit.sonar_from_truth)
  {
    for (const SonarSample& s : data.sonar)
    {
      res.push_back(s.range_m - s.expected_m);
    }
  }
  else
  {
    for (size_t i = 1; i + 1 < data.sonar.size(); ++i)
    {
      if (data.sonar[i + 1].t_s - data.sonar[i - 1].t_s < 0.2)
      {
        res.push_back((data.sonar[i].range_m - 0.5 * (data.sonar[i - 1].range_m + data.sonar[i + 1].range_m)) /
                      std::sqrt(1.5));
      }
    }
  }
  fit.sonar_samples = res.size();
  if (res.size() >= 50)
  {
    std::vector<double> sb;
    for (int k = 0; k < blocks; ++k)
    {
      sb.push_back(robustSigma(
          std::vector<double>(res.begin() + res.size() * k / blocks, res.begin() + res.size() * (k + 1) / blocks)));
    }
    fit.sonar_sigma_m = fromBlocks(robustSigma(res), sb);
  }
  return fit;
}

ardrone_ekf::EkfParams applyFit(const NoiseFit& fit, const ardrone_ekf::EkfParams& current)
{
  ardrone_ekf::EkfParams p = current;
  if (fit.velocity_sigma_mps.valid)
  {
    p.velocity_sigma_mps = fit.velocity_sigma_mps.value;
  }
  if (fit.velocity_correlation_s.valid)
  {
    p.velocity_xy_correlation_s = fit.velocity_correlation_s.value;
  }
  if (fit.yaw_rate_sigma_radps.valid)
  {
    p.yaw_drift_rate_sigma_radps = fit.yaw_rate_sigma_radps.value;
    p.yaw_drift_correlation_s = fit.yaw_rate_correlation_s.value;
    p.yaw_offset_drift_radps = 0.0;
  }
  if (fit.sonar_sigma_m.valid)
  {
    p.sonar_sigma_m = fit.sonar_sigma_m.value;
  }
  return p;
}

std::string formatFit(const NoiseFit& fit, const ardrone_ekf::EkfParams& current)
{
  std::ostringstream s;
  s << "data: " << fit.nav_samples << " navdata samples, " << fmt(fit.nav_duration_s, 5) << " s airborne; "
    << fit.sonar_samples << " sonar residuals ("
    << (fit.sonar_from_truth ? "against the true pose" : "second differences") << ")\n";
  s << std::left << std::setw(30) << "key" << std::setw(14) << "current" << std::setw(14) << "fitted"
    << "95 % interval\n";
  const auto row = [&](const std::string& key, double cur, const Estimate& e)
  {
    s << std::left << std::setw(30) << key << std::setw(14) << fmt(cur) << std::setw(14)
      << (e.valid ? fmt(e.value) : std::string("n/a")) << interval(e) << "\n";
  };
  row("velocity_sigma_mps", current.velocity_sigma_mps, fit.velocity_sigma_mps);
  row("velocity_xy_correlation_s", current.velocity_xy_correlation_s, fit.velocity_correlation_s);
  row("yaw_drift_rate_sigma_radps", current.yaw_drift_rate_sigma_radps, fit.yaw_rate_sigma_radps);
  row("yaw_drift_correlation_s", current.yaw_drift_correlation_s, fit.yaw_rate_correlation_s);
  row("sonar_sigma_m", current.sonar_sigma_m, fit.sonar_sigma_m);
  if (fit.yaw_noise_sigma_rad.valid)
  {
    s << "(onboard yaw short-term noise: " << fmt(fit.yaw_noise_sigma_rad.value, 3) << " rad; not a key)\n";
  }
  return s.str();
}

std::string fitYaml(const NoiseFit& fit, const std::string& source)
{
  std::ostringstream s;
  s << "# ardrone_ekf noise parameters fitted by calibrate_ekf from " << source << "\n"
    << "# (" << fmt(fit.nav_duration_s, 5) << " s airborne). Load on top of config/ekf.yaml.\n";
  const auto key = [&](const std::string& name, const Estimate& e)
  {
    if (e.valid)
    {
      s << name << ": " << fmt(e.value, 4) << "  # 95 % interval " << interval(e) << "\n";
    }
  };
  key("velocity_sigma_mps", fit.velocity_sigma_mps);
  key("velocity_xy_correlation_s", fit.velocity_correlation_s);
  if (fit.yaw_rate_sigma_radps.valid)
  {
    key("yaw_drift_rate_sigma_radps", fit.yaw_rate_sigma_radps);
    key("yaw_drift_correlation_s", fit.yaw_rate_correlation_s);
    s << "yaw_offset_drift_radps: 0.0  # the drift is all in the fitted rate\n";
  }
  key("sonar_sigma_m", fit.sonar_sigma_m);
  return s.str();
}

}  // namespace ardrone_tools
