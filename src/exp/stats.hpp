// Summary statistics of a sample: quantiles by linear interpolation between order statistics
// (Hyndman & Fan type 7, the default of R and numpy).
#pragma once
#include <vector>

namespace psim {

struct Summary {
  std::size_t n = 0;
  double median, q1, q3, min, max, mean;
};

double quantile_sorted(const std::vector<double>& sorted, double p);
Summary summarize(std::vector<double> sample);  // NaNs everywhere for an empty sample

}  // namespace psim
