// Small numeric helpers shared by the kernels.
#pragma once
#include <cmath>

namespace psim {

// x^e for x >= 0; exact repeated multiplication for small integer exponents
// (the paper's delta1, delta2 are 4 and 8), std::pow otherwise.
inline double pow_nonneg(double x, double e) {
  if (e == 2.0) return x * x;
  if (e == 4.0) {
    const double x2 = x * x;
    return x2 * x2;
  }
  if (e == 8.0) {
    const double x2 = x * x;
    const double x4 = x2 * x2;
    return x4 * x4;
  }
  return std::pow(x, e);
}

// x^e for 0 < x <= 1 and a real exponent, as exp(e ln x): about a quarter faster than
// std::pow in the kernels' hot path, with a relative error of order e |ln x| 1e-16.
inline double pow_unit(double x, double e) { return std::exp(e * std::log(x)); }

}  // namespace psim
