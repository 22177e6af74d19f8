// The IIDM as printed in the paper (eqs. 3-5; SPEC section 2).
//   a*  = a_max (1 - (v / v_max)^delta2)
//   g_d = g_min + max(0, v tau + v (v - v_l) / (2 sqrt(a_max b)))
//   z   = g_d / g
//   a   = a_max (1 - z^delta1)               if z > 1
//   a   = a* (1 - z^(delta1 a_max / a*))     otherwise
// Limits (SPEC section 2): v > v_max uses the book's free branch
// a_free = -b (1 - (v_max / v)^(a_max delta2 / b)), and then, as in the book,
// a = a_free + a_max (1 - z^delta1) for z > 1 and a = a_free otherwise;
// a* -> 0 (v = v_max) gives 0 for z <= 1; g <= 0 gives -b_max.
// Every result is bounded below by -b_max (the emergency deceleration).
#pragma once
#include <algorithm>
#include <cmath>

#include "model/cf/math.hpp"
#include "model/cf/situation.hpp"

namespace psim {

struct IidmPaper {
  double v_max = 20.0;  // m/s, desired speed
  double a_max = 1.5;   // m/s^2, maximal acceleration
  double b = 2.0;       // m/s^2, desired deceleration
  double g_min = 4.0;   // m, minimal gap
  double tau = 2.05;    // s, reaction time (desired time gap)
  double delta1 = 4.0;  // exponent on z = g_d / g
  double delta2 = 8.0;  // exponent on v / v_max
  double b_max = 9.0;   // m/s^2, emergency deceleration (lower bound of a)

  // Free-road acceleration a* (eq. 4), with the book's branch above v0.
  double free_accel(double v, double v0) const {
    if (v <= v0) return a_max * (1.0 - pow_nonneg(v / v0, delta2));
    return -b * (1.0 - std::pow(v0 / v, a_max * delta2 / b));
  }

  // Desired gap g_d (eq. 5).
  double desired_gap(double v, double v_l) const {
    return g_min + std::max(0.0, v * tau + v * (v - v_l) / (2.0 * std::sqrt(a_max * b)));
  }

  double accel(const Situation& s) const {
    const double v0 = std::min(v_max, s.v_limit);
    const double v = s.v;
    const double a_free = free_accel(v, v0);
    if (!s.has_leader) return std::max(a_free, -b_max);
    if (s.g <= 0.0) return -b_max;
    const double z = desired_gap(v, s.v_l) / s.g;
    double a;
    if (z > 1.0) {
      // eq. 3 first branch; above v0 the free deceleration adds (book form)
      a = a_max * (1.0 - pow_nonneg(z, delta1)) + (v > v0 ? a_free : 0.0);
    } else if (v > v0) {
      a = a_free;
    } else if (a_free <= 0.0) {
      a = 0.0;  // a* -> 0 at v = v0: the second branch tends to 0
    } else {
      a = a_free * (1.0 - pow_unit(z, delta1 * a_max / a_free));  // eq. 3 second branch
    }
    return std::max(a, -b_max);
  }
};

}  // namespace psim
