// Constant-acceleration heuristic (paper eq. 11 with the sign corrected, docs/models.md;
// Treiber & Kesting, "Traffic Flow Dynamics", eq. 11.26):
//   a_l~  = min(a_l, a_max)
//   a_CAH = v^2 a_l~ / (v_l^2 - 2 s a_l~)              if v_l (v - v_l) Theta(v - v_l) <= -2 s a_l~
//   a_CAH = a_l~ - (v - v_l)^2 Theta(v - v_l) / (2 s)  otherwise
// The Heaviside factor in the condition (as in MovSim's ACC implementation) changes nothing
// where v >= v_l or a_l~ <= 0; where the leader is faster and accelerating it keeps the two
// branches continuous (without it the first branch would cap a_CAH at v a_l~ / v_l there).
// Guards: s is floored at 1e-4 m; a zero denominator (v_l = 0 and a_l~ = 0) takes the second
// branch, which is the limit -v^2 / (2 s) of the first. No branches (math.hpp).
#pragma once
#include <algorithm>

namespace psim {

inline double cah_accel(double v, double v_l, double s, double a_l, double a_max) {
  const double a_lt = std::min(a_l, a_max);
  const double dv_pos = std::max(v - v_l, 0.0);
  const double s_eff = std::max(s, 1e-4);
  const double denom = v_l * v_l - 2.0 * s_eff * a_lt;
  const bool first = v_l * dv_pos <= -2.0 * s_eff * a_lt && denom > 0.0;
  const double a_first = v * v * a_lt / (first ? denom : 1.0);
  const double a_second = a_lt - dv_pos * dv_pos / (2.0 * s_eff);
  return first ? a_first : a_second;
}

}  // namespace psim
