#include "exp/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace psim {

double quantile_sorted(const std::vector<double>& s, double p) {
  if (s.empty()) return std::nan("");
  const double h = (static_cast<double>(s.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, s.size() - 1);
  return s[lo] + (h - static_cast<double>(lo)) * (s[hi] - s[lo]);
}

Summary summarize(std::vector<double> x) {
  Summary r;
  r.n = x.size();
  if (x.empty()) {
    r.median = r.q1 = r.q3 = r.min = r.max = r.mean = std::nan("");
    return r;
  }
  std::sort(x.begin(), x.end());
  r.median = quantile_sorted(x, 0.5);
  r.q1 = quantile_sorted(x, 0.25);
  r.q3 = quantile_sorted(x, 0.75);
  r.min = x.front();
  r.max = x.back();
  r.mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  return r;
}

std::vector<double> finite_values(const std::vector<double>& sample) {
  std::vector<double> out;
  for (double x : sample)
    if (std::isfinite(x)) out.push_back(x);
  return out;
}

double t_975(std::size_t df) {
  // exact to 3 decimals for df <= 30 (statistical tables), then the Cornish-Fisher expansion
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df >= 1 && df <= 30) return table[df - 1];
  const double z = 1.959963984540054, n = static_cast<double>(df);
  return z + (z * z * z + z) / (4.0 * n) + (5.0 * std::pow(z, 5) + 16.0 * z * z * z + 3.0 * z) / (96.0 * n * n);
}

MeanInterval mean_interval(const std::vector<double>& sample) {
  const std::vector<double> x = finite_values(sample);
  MeanInterval m;
  m.n = x.size();
  m.mean = m.sd = m.low = m.high = std::nan("");
  if (x.empty()) return m;
  m.mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  if (x.size() < 2) return m;
  double ss = 0.0;
  for (double v : x) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
  const double half = t_975(x.size() - 1) * m.sd / std::sqrt(static_cast<double>(x.size()));
  m.low = m.mean - half;
  m.high = m.mean + half;
  return m;
}

}  // namespace psim
