// The IIDM of Treiber & Kesting, "Traffic Flow Dynamics" (2013), section 11.3.5.
//   s*(v, dv) = g_min + max(0, v tau + v dv / (2 sqrt(a_max b))),  z = s* / g
//   a_free = a_max (1 - (v/v0)^delta)                      if v <= v0
//          = -b (1 - (v0/v)^(a_max delta / b))              if v > v0
//   v <= v0:  a = a_max (1 - z^2)                            if z >= 1
//             a = a_free (1 - z^(2 a_max / a_free))          otherwise
//   v > v0:   a = a_free + a_max (1 - z^2)                   if z >= 1
//             a = a_free                                     otherwise
#pragma once
#include <algorithm>
#include <cmath>

#include "model/cf/math.hpp"
#include "model/cf/situation.hpp"

namespace psim {

struct IidmBook {
  double v_max = 20.0;  // m/s, desired speed v0
  double a_max = 1.5;   // m/s^2, maximal acceleration
  double b = 2.0;       // m/s^2, desired deceleration
  double g_min = 4.0;   // m, minimal gap s0
  double tau = 2.05;    // s, desired time gap T
  double delta = 4.0;   // acceleration exponent
  double b_max = 9.0;   // m/s^2, emergency deceleration (lower bound of a)

  double accel(const Situation& s) const {
    const double v0 = std::min(v_max, s.v_limit);
    const double v = s.v;
    const double a_free = v <= v0 ? a_max * (1.0 - pow_nonneg(v / v0, delta))
                                  : -b * (1.0 - std::pow(v0 / v, a_max * delta / b));
    if (!s.has_leader) return std::max(a_free, -b_max);
    if (s.g <= 0.0) return -b_max;
    const double s_star = g_min + std::max(0.0, v * tau + v * (v - s.v_l) / (2.0 * std::sqrt(a_max * b)));
    const double z = s_star / s.g;
    double a;
    if (v <= v0) {
      if (z >= 1.0) a = a_max * (1.0 - z * z);
      else if (a_free <= 0.0) a = 0.0;  // v = v0: limit of the second branch
      else a = a_free * (1.0 - pow_unit(z, 2.0 * a_max / a_free));
    } else {
      a = z >= 1.0 ? a_free + a_max * (1.0 - z * z) : a_free;
    }
    return std::max(a, -b_max);
  }
};

}  // namespace psim
