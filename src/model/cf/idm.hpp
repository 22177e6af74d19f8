// The Intelligent Driver Model (Treiber, Hennecke, Helbing 2000).
//   a = a_max [1 - (v/v0)^delta - (s*(v, dv) / g)^2]
//   s* = g_min + max(0, v tau + v dv / (2 sqrt(a_max b)))
// Written without branches (math.hpp); g <= 0 gives -b_max, the lower bound of every result.
#pragma once
#include <algorithm>
#include <cmath>

#include "model/cf/math.hpp"
#include "model/cf/param.hpp"
#include "model/cf/situation.hpp"

namespace psim {

struct Idm {
  static constexpr const char* kName = "idm";
  static constexpr const char* kDescription = "Intelligent Driver Model (Treiber, Hennecke, Helbing 2000)";
  static constexpr ModelKind kKind = ModelKind::kAcceleration;

  double v_max = 20.0;  // m/s, desired speed v0
  double a_max = 1.5;   // m/s^2, maximal acceleration
  double b = 2.0;       // m/s^2, desired deceleration
  double g_min = 4.0;   // m, minimal gap s0
  double tau = 2.05;    // s, desired time gap T
  double delta = 4.0;   // acceleration exponent
  double b_max = 9.0;   // m/s^2, emergency deceleration (lower bound of a)

  static constexpr auto params() {
    return kinematic_params<Idm>(std::array<Param<Idm>, 1>{{
        {"delta", "1", &Idm::delta, 0.0, 50.0, true, "acceleration exponent"},
    }});
  }

  double accel(const Situation& s) const {
    const double v0 = std::min(v_max, s.v_limit);
    const double v = s.v;
    const double free_term = pow_nonneg(v / v0, delta);
    const double s_star = g_min + std::max(0.0, v * tau + v * (v - s.v_l) / (2.0 * std::sqrt(a_max * b)));
    const double z = s_star / std::max(s.g, 1e-300);
    const double a = !s.has_leader ? a_max * (1.0 - free_term) : s.g <= 0.0 ? -b_max : a_max * (1.0 - free_term - z * z);
    return std::max(a, -b_max);
  }
};

}  // namespace psim
