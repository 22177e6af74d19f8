// The IIDM as printed in the paper (eqs. 3-5; docs/models.md).
//   a*  = a_max (1 - (v / v_max)^delta2)
//   g_d = g_min + max(0, v tau + v (v - v_l) / (2 sqrt(a_max b)))
//   z   = g_d / g
//   a   = a_max (1 - z^delta1)               if z > 1
//   a   = a* (1 - z^(delta1 a_max / a*))     otherwise
// Limits (docs/models.md): v > v_max uses the book's free branch
// a_free = -b (1 - (v_max / v)^(a_max delta2 / b)), and then, as in the book,
// a = a_free + a_max (1 - z^delta1) for z > 1 and a = a_free otherwise;
// a* -> 0 (v = v_max) gives 0 for z <= 1; g <= 0 gives -b_max.
// Every result is bounded below by -b_max (the emergency deceleration).
#pragma once
#include <algorithm>
#include <cmath>

#include "model/cf/math.hpp"
#include "model/cf/param.hpp"
#include "model/cf/situation.hpp"

namespace psim {

struct IidmPaper {
  static constexpr const char* kName = "iidm-paper";
  static constexpr const char* kDescription = "the paper's IIDM, eqs. 3-5 (docs/models.md)";
  static constexpr ModelKind kKind = ModelKind::kAcceleration;

  double v_max = 20.0;  // m/s, desired speed
  double a_max = 1.5;   // m/s^2, maximal acceleration
  double b = 2.0;       // m/s^2, desired deceleration
  double g_min = 4.0;   // m, minimal gap
  double tau = 2.05;    // s, reaction time (desired time gap)
  double delta1 = 4.0;  // exponent on z = g_d / g
  double delta2 = 8.0;  // exponent on v / v_max
  double b_max = 9.0;   // m/s^2, emergency deceleration (lower bound of a)

  static constexpr auto params() {
    return kinematic_params<IidmPaper>(std::array<Param<IidmPaper>, 2>{{
        {"delta1", "1", &IidmPaper::delta1, 0.0, 50.0, true, "exponent on g_d/g (paper: 4 printed)"},
        {"delta2", "1", &IidmPaper::delta2, 0.0, 50.0, true, "exponent on v/v_max (paper: 8 printed)"},
    }});
  }

  // Free-road acceleration a* (eq. 4), with the book's branch above v0: one power of
  // v / v0 (below) or v0 / v (above).
  double free_accel(double v, double v0) const {
    const bool above = v > v0;
    const double u = above ? v0 / v : v / v0;
    const double p = exp_log(u, above ? a_max * delta2 / b : delta2);
    return above ? -b * (1.0 - p) : a_max * (1.0 - pow_exact_or(u, delta2, p));
  }

  // Desired gap g_d (eq. 5).
  double desired_gap(double v, double v_l) const {
    return g_min + std::max(0.0, v * tau + v * (v - v_l) / (2.0 * std::sqrt(a_max * b)));
  }

  double accel(const Situation& s) const {
    const double v0 = std::min(v_max, s.v_limit);
    const double v = s.v;
    const bool above = v > v0;
    const double a_free = free_accel(v, v0);
    const double z = desired_gap(v, s.v_l) / std::max(s.g, 1e-300);
    // one power of z: z^delta1 for the first branch of eq. 3, z^(delta1 a_max / a*) for the second
    const double p = exp_log(z, z > 1.0 ? delta1 : delta1 * a_max / std::max(a_free, 1e-300));
    // eq. 3, first branch (z > 1); above v0 the free deceleration adds (book form)
    const double a_brake = a_max * (1.0 - pow_exact_or(z, delta1, p)) + (above ? a_free : 0.0);
    // eq. 3, second branch (z <= 1); it tends to 0 as a* -> 0 at v = v0
    const double a_follow = above ? a_free : a_free > 0.0 ? a_free * (1.0 - p) : 0.0;
    const double a = !s.has_leader ? a_free : s.g <= 0.0 ? -b_max : z > 1.0 ? a_brake : a_follow;
    return std::max(a, -b_max);
  }
};

}  // namespace psim
