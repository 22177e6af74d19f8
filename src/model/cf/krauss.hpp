// The Krauss model as SUMO 1.15 applies it (MSCFModel_Krauss with the Euler update),
// SUMO's default car-following model, as a native speed update (ModelKind::kNextSpeed):
//   g'     = g - g_min + brake_gap(v_l)            the leader's stopping distance added
//   v_safe = the largest speed from which braking by b dt every step, after a reaction of
//            tau, stops within g' (SUMO's maximumSafeStopSpeedEuler):
//              n = floor(1/2 - (tau - sqrt(dt^2 + 4 (dt (2 g' / (b dt) - tau) + tau^2)) / 2) / dt)
//              h = n (n - 1) b dt^2 / 2 + n b dt tau,   v_safe = n b dt + (g' - h) / (n dt + tau)
//   v_des  = max(0, min(v + a_max dt, v0, v_safe))
//   v'     = max(min(v_des, v - b dt), v_des - sigma min(v_des, a_max) dt xi)   (dawdle2)
// where brake_gap(u) = dt (k u - b dt k (k + 1) / 2), k = floor(u / (b dt)), and xi ~ U[0, 1).
// The kernel returns (v' - v) / dt, bounded below by -b_max. No branches (math.hpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/cf/param.hpp"
#include "model/cf/situation.hpp"

namespace psim {

struct Krauss {
  static constexpr const char* kName = "krauss";
  static constexpr const char* kDescription = "Krauss (SUMO's default), native speed update with dawdling sigma";
  static constexpr ModelKind kKind = ModelKind::kNextSpeed;

  double v_max = 20.0;  // m/s, desired speed (SUMO maxSpeed)
  double a_max = 2.6;   // m/s^2, SUMO accel
  double b = 4.5;       // m/s^2, SUMO decel
  double g_min = 2.5;   // m, SUMO minGap
  double tau = 1.0;     // s, SUMO tau
  double sigma = 0.5;   // dawdling, 0 = deterministic
  double b_max = 9.0;   // m/s^2, SUMO emergencyDecel

  static constexpr auto params() {
    return kinematic_params<Krauss>(std::array<Param<Krauss>, 1>{{
        {"sigma", "1", &Krauss::sigma, 0.0, 1.0, false, "dawdling (driver imperfection)"},
    }});
  }

  double accel(const Situation& s) const {
    const double dt = s.dt;
    const double v0 = std::min(v_max, s.v_limit);
    const double v_free = std::min(s.v + a_max * dt, v0);
    const double bb = b * dt;  // speed lost per step braking at b
    const double k = std::floor(std::max(s.v_l, 0.0) / bb);
    const double brake_gap = dt * (k * s.v_l - bb * k * (k + 1.0) / 2.0);
    constexpr double kEps = 1e-6;  // m, SUMO's NUMERICAL_EPS
    const double g = std::max(s.g - g_min + brake_gap - kEps, 0.0);
    const double n = std::floor(0.5 - (tau - std::sqrt(dt * dt + 4.0 * (dt * (2.0 * g / bb - tau) + tau * tau)) * 0.5) / dt);
    const double h = 0.5 * n * (n - 1.0) * bb * dt + n * bb * tau;
    const double v_safe = n * bb + (g - h) / (n * dt + tau);
    const double v_des = std::max(s.has_leader ? std::min(v_free, v_safe) : v_free, 0.0);
    const double v_min = std::max(s.v - bb, 0.0);
    const double dawdled = v_des - sigma * std::min(v_des, a_max) * dt * s.xi;
    const double v_next = std::max(std::min(v_des, v_min), dawdled);
    return std::max((v_next - s.v) / dt, -b_max);
  }
};

}  // namespace psim
