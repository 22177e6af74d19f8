// The IIDM of Treiber & Kesting, "Traffic Flow Dynamics" (2013), section 11.3.5.
//   s*(v, dv) = g_min + max(0, v tau + v dv / (2 sqrt(a_max b))),  z = s* / g
//   a_free = a_max (1 - (v/v0)^delta)                      if v <= v0
//          = -b (1 - (v0/v)^(a_max delta / b))              if v > v0
//   v <= v0:  a = a_max (1 - z^2)                            if z >= 1
//             a = a_free (1 - z^(2 a_max / a_free))          otherwise
//   v > v0:   a = a_free + a_max (1 - z^2)                   if z >= 1
//             a = a_free                                     otherwise
// Written without branches (math.hpp); g <= 0 gives -b_max, the lower bound of every result.
#pragma once
#include <algorithm>
#include <cmath>

#include "model/cf/math.hpp"
#include "model/cf/param.hpp"
#include "model/cf/situation.hpp"

namespace psim {

struct IidmBook {
  static constexpr const char* kName = "iidm-book";
  static constexpr const char* kDescription = "IIDM of Treiber & Kesting's book, section 11.3.5";
  static constexpr ModelKind kKind = ModelKind::kAcceleration;

  double v_max = 20.0;  // m/s, desired speed v0
  double a_max = 1.5;   // m/s^2, maximal acceleration
  double b = 2.0;       // m/s^2, desired deceleration
  double g_min = 4.0;   // m, minimal gap s0
  double tau = 2.05;    // s, desired time gap T
  double delta = 4.0;   // acceleration exponent
  double b_max = 9.0;   // m/s^2, emergency deceleration (lower bound of a)

  static constexpr auto params() {
    return kinematic_params<IidmBook>(std::array<Param<IidmBook>, 1>{{
        {"delta", "1", &IidmBook::delta, 0.0, 50.0, true, "acceleration exponent"},
    }});
  }

  double accel(const Situation& s) const {
    const double v0 = std::min(v_max, s.v_limit);
    const double v = s.v;
    const bool above = v > v0;
    const double a_free = above ? -b * (1.0 - pow_unit(v0 / std::max(v, v0), a_max * delta / b))
                                : a_max * (1.0 - pow_nonneg(v / v0, delta));
    const double s_star = g_min + std::max(0.0, v * tau + v * (v - s.v_l) / (2.0 * std::sqrt(a_max * b)));
    const double z = s_star / std::max(s.g, 1e-300);
    const double a_int = a_max * (1.0 - z * z);  // interaction term for z >= 1
    const double p = pow_unit(std::min(z, 1.0), 2.0 * a_max / std::max(a_free, 1e-300));
    const double a_below = z >= 1.0 ? a_int : a_free > 0.0 ? a_free * (1.0 - p) : 0.0;
    const double a_above = z >= 1.0 ? a_free + a_int : a_free;
    const double a = !s.has_leader ? a_free : s.g <= 0.0 ? -b_max : above ? a_above : a_below;
    return std::max(a, -b_max);
  }
};

}  // namespace psim
