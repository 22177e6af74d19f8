#include "sim/integrate.hpp"

#include <algorithm>
#include <cmath>

namespace psim {

double time_to_cover(double v, double a, double d, double dt, bool speed_model) {
  if (d <= 0.0) return 0.0;
  double tau;
  if (speed_model) {
    const double v1 = std::max(0.0, v + a * dt);
    tau = v1 > 0.0 ? d / v1 : dt;
  } else if (std::abs(a) < 1e-12) {
    tau = v > 0.0 ? d / v : dt;
  } else {
    // v tau + a tau^2 / 2 = d, the root on the forward branch
    const double disc = std::max(0.0, v * v + 2.0 * a * d);
    tau = (std::sqrt(disc) - v) / a;
  }
  return std::clamp(tau, 0.0, dt);
}

}  // namespace psim
