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
// The sample without its NaN and infinite values (a run with no trips in a group has no mean).
std::vector<double> finite_values(const std::vector<double>& sample);

// The mean of the finite values of a sample, its sample standard deviation, and the 95 %
// confidence interval of the mean, mean -+ t(0.975, n - 1) sd / sqrt(n) (Student's t; NaN for n < 2).
struct MeanInterval {
  std::size_t n = 0;
  double mean, sd, low, high;
};
MeanInterval mean_interval(const std::vector<double>& sample);
// Student's t quantile t(0.975, df), df >= 1.
double t_975(std::size_t df);

}  // namespace psim
