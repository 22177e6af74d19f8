#include "model/equilibrium.hpp"

#include <algorithm>

#include "core/diag.hpp"

namespace psim {

double equilibrium_gap(const CarFollowingModel& m, double v) {
  Situation s;
  s.v = v;
  s.v_l = v;
  s.has_leader = true;
  s.dt = 0.05;
  auto a_at = [&](double g) {
    s.g = g;
    return accel(m, s);
  };
  // Bracket: a < 0 at a tiny gap, a >= 0 at a large one.
  double lo = 1e-6, hi = 10.0;
  while (a_at(hi) < 0.0 && hi < 1e6) hi *= 2.0;
  PSIM_ASSERT(a_at(hi) >= 0.0, "no equilibrium gap below 1e6 m");
  if (a_at(lo) >= 0.0) return lo;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (a_at(mid) >= 0.0 ? hi : lo) = mid;
  }
  return hi;
}

double equilibrium_headway(const CarFollowingModel& m, double length) {
  const double v_max = kinematics(m).v_max;
  return (equilibrium_gap(m, v_max) + length) / v_max;
}

double mixed_headway(const MixParams& p, double lambda) {
  return lambda * p.tau_e + (1.0 - lambda) * p.tau +
         (lambda * p.g_min_e + (1.0 - lambda) * p.g_min + p.length) / p.v_max;
}

double mixed_flow_free(const MixParams& p, double lambda) { return 60.0 / mixed_headway(p, lambda); }

double mixed_flow_red(const MixParams& p, double lambda, double delta, int k) {
  const double storage = k * delta / (lambda * p.g_min_e + (1.0 - lambda) * p.g_min + p.length);
  return std::min(mixed_flow_free(p, lambda), storage);
}

MixParams mix_params(const ClassTable& classes, ClassId ordinary, ClassId equipped) {
  const VehicleClass& o = classes[ordinary];
  const VehicleClass& e = classes[equipped];
  const Kinematics ko = kinematics(o.model);
  const Kinematics ke = kinematics(e.model);
  return {ko.tau, ko.g_min, ke.tau, ke.g_min, o.length, ko.v_max};
}

}  // namespace psim
