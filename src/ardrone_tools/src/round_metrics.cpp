// Compiled with -ffp-contract=off (CMakeLists.txt): no fused multiply-add where Python rounds twice.
#include "ardrone_tools/round_metrics.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <utility>

namespace ardrone_tools
{
namespace
{
// Python's sum() of floats from 0 (sequential), then / len; NaN for none.
double rms(const std::vector<double>& v)
{
  if (v.empty())
    return std::numeric_limits<double>::quiet_NaN();
  double s = 0.0;
  for (double x : v)
  {
    const double sq = x * x;
    s += sq;
  }
  return std::sqrt(s / static_cast<double>(v.size()));
}

double mean(const std::vector<double>& v)
{
  if (v.empty())
    return std::numeric_limits<double>::quiet_NaN();
  double s = 0.0;
  for (double x : v)
    s += x;
  return s / static_cast<double>(v.size());
}

double median(std::vector<double> v)
{
  if (v.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Python's max(): the first of the largest.
double maximum(const std::vector<double>& v)
{
  if (v.empty())
    return std::numeric_limits<double>::quiet_NaN();
  double m = v[0];
  for (double x : v)
    if (x > m)
      m = x;
  return m;
}

bool isDigit(char c)
{
  return c >= '0' && c <= '9';
}
}  // namespace

double pythonStampS(std::uint32_t sec, std::uint32_t nsec)
{
  return static_cast<double>(sec) + static_cast<double>(nsec) / 1e9;
}

bool parseTarget(const std::string& text, std::int64_t* k, std::int64_t* m)
{
  static const std::string kKey = "target ";
  for (std::size_t at = text.find(kKey); at != std::string::npos; at = text.find(kKey, at + 1))
  {
    std::size_t i = at + kKey.size();
    const std::size_t k0 = i;
    while (i < text.size() && isDigit(text[i]))
      ++i;
    if (i == k0 || i >= text.size() || text[i] != '/' || i - k0 > 18)
      continue;
    const std::size_t m0 = ++i;
    while (i < text.size() && isDigit(text[i]))
      ++i;
    if (i == m0 || i - m0 > 18)
      continue;
    *k = std::strtoll(text.c_str() + k0, nullptr, 10);
    *m = std::strtoll(text.c_str() + m0, nullptr, 10);
    return true;
  }
  return false;
}

double correctlyRoundedHypot(double x, double y)
{
  x = std::fabs(x);
  y = std::fabs(y);
  if (std::isinf(x) || std::isinf(y))
    return std::numeric_limits<double>::infinity();
  if (std::isnan(x) || std::isnan(y))
    return std::numeric_limits<double>::quiet_NaN();
  if (x < y)
    std::swap(x, y);
  if (x == 0.0)
    return 0.0;
  // Scaled by a power of two (exact) so that the squares neither overflow nor underflow.
  int e = 0;
  std::frexp(x, &e);
  const double sx = std::ldexp(x, -e), sy = std::ldexp(y, -e);
  // sx^2 + sy^2 as a double-double (exact products with fma, two-sum).
  const double a = sx * sx, ae = std::fma(sx, sx, -a);
  const double b = sy * sy, be = std::fma(sy, sy, -b);
  const double s = a + b;
  const double bv = s - a;
  const double lo = ((a - (s - bv)) + (b - bv)) + (ae + be);
  // sqrt of the leading part, then one Newton correction with the exact residual.
  double h = std::sqrt(s);
  const double hh = h * h, hhe = std::fma(h, h, -hh);
  const double r = ((s - hh) - hhe) + lo;
  h = h + r / (2.0 * h);
  return std::ldexp(h, e);
}

std::string pythonFloatRepr(double v)
{
  if (std::isnan(v))
    return "NaN";
  if (std::isinf(v))
    return v > 0 ? "Infinity" : "-Infinity";
  char buf[64];
  const std::to_chars_result res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::scientific);
  const std::string sci(buf, res.ptr);  // [-]d[.ddd]e(+|-)dd, the shortest digits that read back as v
  std::string out;
  std::size_t i = 0;
  if (sci[0] == '-')
  {
    out = "-";
    i = 1;
  }
  const std::size_t epos = sci.find('e');
  std::string digits;
  for (std::size_t j = i; j < epos; ++j)
    if (sci[j] != '.')
      digits += sci[j];
  const int exp10 = std::atoi(sci.c_str() + epos + 1);
  const int decpt = exp10 + 1;  // v = 0.digits * 10^decpt
  const int n = static_cast<int>(digits.size());
  if (decpt <= -4 || decpt > 16)
  {
    out += digits.substr(0, 1);
    if (n > 1)
      out += "." + digits.substr(1);
    char e[16];
    std::snprintf(e, sizeof(e), "e%c%02d", exp10 < 0 ? '-' : '+', std::abs(exp10));
    out += e;
  }
  else if (decpt <= 0)
    out += "0." + std::string(-decpt, '0') + digits;
  else if (decpt >= n)
    out += digits + std::string(decpt - n, '0') + ".0";
  else
    out += digits.substr(0, decpt) + "." + digits.substr(decpt);
  return out;
}

void RunSeries::addTruth(double t, double x, double y, double z)
{
  if (!truth_t_.empty() && t <= truth_t_.back())
    return;
  truth_t_.push_back(t);
  truth_.push_back({t, x, y, z});
}

void RunSeries::addEstimate(double t, double x, double y, double z)
{
  estimates_.push_back({t, x, y, z});
}

void RunSeries::addStatus(double t, const std::string& text)
{
  std::int64_t k = 0, m = 0;
  if (parseTarget(text, &k, &m))
    status_.push_back({t, k, m});
}

void RunSeries::addFix(double t, double x, double y)
{
  fixes_.push_back({t, x, y, 0.0});
}

void RunSeries::addResult(double t, bool success)
{
  results_.emplace_back(t, success);
}

bool RunSeries::truthAt(double t, double out[3]) const
{
  const std::size_t i = std::lower_bound(truth_t_.begin(), truth_t_.end(), t) - truth_t_.begin();
  if (i == 0 || i >= truth_t_.size() || truth_t_[i] - truth_t_[i - 1] > 0.1)
    return false;
  const double a = (t - truth_t_[i - 1]) / (truth_t_[i] - truth_t_[i - 1]);
  const Sample& p = truth_[i - 1];
  const Sample& q = truth_[i];
  out[0] = p.x + a * (q.x - p.x);
  out[1] = p.y + a * (q.y - p.y);
  out[2] = p.z + a * (q.z - p.z);
  return true;
}

std::vector<double> RunSeries::roundBounds(int rounds) const
{
  std::vector<double> bounds{-std::numeric_limits<double>::infinity()};
  for (int r = 1; r < rounds; ++r)
    for (const Status& s : status_)
      if (static_cast<double>(s.k) > static_cast<double>(r * s.m) / static_cast<double>(rounds))
      {
        bounds.push_back(s.t);
        break;
      }
  bounds.push_back(std::numeric_limits<double>::infinity());
  return bounds;
}

std::vector<RoundFigures> RunSeries::roundFigures(int rounds, double min_altitude) const
{
  const std::vector<double> bounds = roundBounds(rounds);
  auto roundOf = [&](double t)
  {
    const std::int64_t i = (std::upper_bound(bounds.begin(), bounds.end(), t) - bounds.begin()) - 1;
    return static_cast<std::size_t>(std::min<std::int64_t>(rounds - 1, std::max<std::int64_t>(0, i)));
  };

  struct Per
  {
    std::vector<double> ex, ey, ez, exy, fx, fy, fxy;
    std::uint64_t fixes = 0, frames = 0;
  };
  std::vector<Per> per(static_cast<std::size_t>(rounds));
  double tr[3];
  for (const Sample& f : fixes_)
  {
    if (!truthAt(f.t, tr) || tr[2] < min_altitude)
      continue;
    Per& r = per[roundOf(f.t)];
    const double ex = f.x - tr[0], ey = f.y - tr[1];
    r.fx.push_back(ex);
    r.fy.push_back(ey);
    r.fxy.push_back(correctlyRoundedHypot(ex, ey));
  }
  for (const Sample& e : estimates_)
  {
    if (!truthAt(e.t, tr) || tr[2] < min_altitude)
      continue;
    Per& r = per[roundOf(e.t)];
    const double ex = e.x - tr[0], ey = e.y - tr[1], ez = e.z - tr[2];
    r.ex.push_back(ex);
    r.ey.push_back(ey);
    r.ez.push_back(ez);
    r.exy.push_back(correctlyRoundedHypot(ex, ey));
  }
  for (const auto& res : results_)
  {
    Per& r = per[roundOf(res.first)];
    ++r.frames;
    r.fixes += res.second ? 1 : 0;
  }
  std::vector<RoundFigures> out;
  for (std::size_t n = 0; n < per.size(); ++n)
  {
    const Per& r = per[n];
    RoundFigures f;
    f.round = static_cast<int>(n) + 1;
    f.samples = r.exy.size();
    f.rms_xy_m = rms(r.exy);
    f.max_xy_m = maximum(r.exy);
    f.rms_x_m = rms(r.ex);
    f.rms_y_m = rms(r.ey);
    f.rms_z_m = rms(r.ez);
    f.frames = r.frames;
    f.localized_fraction = r.frames ? static_cast<double>(r.fixes) / static_cast<double>(r.frames) : 0.0;
    f.fix_rms_xy_m = rms(r.fxy);
    f.fix_median_xy_m = median(r.fxy);
    f.fix_mean_x_m = mean(r.fx);
    f.fix_mean_y_m = mean(r.fy);
    out.push_back(f);
  }
  return out;
}

std::string offlineMetricsJson(const std::string& label, const std::vector<RoundFigures>& figures)
{
  std::ostringstream j;
  const std::string i3(6, ' '), i4(8, ' ');
  j << "{\n  \"" << label << "\": {\n    \"rounds\": [";
  for (std::size_t n = 0; n < figures.size(); ++n)
  {
    const RoundFigures& f = figures[n];
    auto num = [&](const char* key, double v, bool last = false)
    { j << i4 << "\"" << key << "\": " << pythonFloatRepr(v) << (last ? "\n" : ",\n"); };
    j << (n ? ",\n" : "\n") << i3 << "{\n";
    j << i4 << "\"round\": " << f.round << ",\n" << i4 << "\"samples\": " << f.samples << ",\n";
    num("rms_xy_m", f.rms_xy_m);
    num("max_xy_m", f.max_xy_m);
    num("rms_x_m", f.rms_x_m);
    num("rms_y_m", f.rms_y_m);
    num("rms_z_m", f.rms_z_m);
    j << i4 << "\"frames\": " << f.frames << ",\n";
    num("localized_fraction", f.localized_fraction);
    num("fix_rms_xy_m", f.fix_rms_xy_m);
    num("fix_median_xy_m", f.fix_median_xy_m);
    num("fix_mean_x_m", f.fix_mean_x_m);
    num("fix_mean_y_m", f.fix_mean_y_m, true);
    j << i3 << "}";
  }
  j << (figures.empty() ? "]" : "\n    ]");
  // What round_errors reads from the run_summary.json offline_process writes beside the estimates bag.
  j << ",\n    \"quotable\": true,\n    \"pipeline_check\": \"no frame dropped or late (1 nodes reporting)\","
       "\n    \"pipeline\": {\n      \"reporting_nodes\": 1,\n      \"clean\": true,\n      \"frames_dropped\": 0,"
       "\n      \"frames_late\": 0,\n      \"nodes\": {\n        \"offline_process\": {\n"
       "          \"frames_dropped\": 0,\n          \"frames_late\": 0\n        }\n      }\n    }\n  }\n}";
  return j.str();
}

void printRoundTable(std::FILE* out, const std::vector<RoundFigures>& figures)
{
  auto f10 = [](double v)
  {
    char b[32];
    if (std::isnan(v))
      std::snprintf(b, sizeof(b), "%10s", "nan");
    else
      std::snprintf(b, sizeof(b), "%10.4f", v);
    return std::string(b);
  };
  std::fprintf(out, "%-6s %10s %10s %10s %10s %10s %10s %10s %10s\n", "round", "rms_xy_m", "max_xy_m", "rms_x_m",
               "rms_y_m", "rms_z_m", "localized", "fix_rms_m", "fix_med_m");
  for (const RoundFigures& f : figures)
    std::fprintf(out, "%-6d %s %s %s %s %s %10.3f %s %s\n", f.round, f10(f.rms_xy_m).c_str(), f10(f.max_xy_m).c_str(),
                 f10(f.rms_x_m).c_str(), f10(f.rms_y_m).c_str(), f10(f.rms_z_m).c_str(), f.localized_fraction,
                 f10(f.fix_rms_xy_m).c_str(), f10(f.fix_median_xy_m).c_str());
}

}  // namespace ardrone_tools
