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

}  // namespace psim
