// The Krauss model (Krauss 1998), SUMO's default car-following model, as a native speed
// update (ModelKind::kNextSpeed; SUMO applies it with an Euler position update):
//   v_safe = v_l + (g' - v_l tau) / ((v + v_l) / (2 b) + tau),   g' = g - g_min
//   v_des  = max(0, min(v + a_max dt, v0, v_safe))
//   v'     = max(0, v_des - sigma a_max dt xi),   xi ~ U[0, 1)   (dawdling)
// The kernel returns (v' - v) / dt, bounded below by -b_max. No branches (math.hpp).
#pragma once
#include <algorithm>
#include <limits>

#include "model/cf/situation.hpp"

namespace psim {

struct Krauss {
  double v_max = 20.0;  // m/s, desired speed (SUMO maxSpeed)
  double a_max = 2.6;   // m/s^2, SUMO accel
  double b = 4.5;       // m/s^2, SUMO decel
  double g_min = 2.5;   // m, SUMO minGap
  double tau = 1.0;     // s, SUMO tau
  double sigma = 0.5;   // dawdling, 0 = deterministic
  double b_max = 9.0;   // m/s^2, SUMO emergencyDecel

  double accel(const Situation& s) const {
    const double v0 = std::min(v_max, s.v_limit);
    const double v_free = std::min(s.v + a_max * s.dt, v0);
    const double g = s.g - g_min;
    const double v_safe = s.v_l + (g - s.v_l * tau) / ((s.v + s.v_l) / (2.0 * b) + tau);
    const double v_des = std::max(s.has_leader ? std::min(v_free, v_safe) : v_free, 0.0);
    const double v_next = std::max(0.0, v_des - sigma * a_max * s.dt * s.xi);
    return std::max((v_next - s.v) / s.dt, -b_max);
  }
};

}  // namespace psim
