// The paper's CACC law (eq. 12; SPEC section 2): Treiber & Kesting's ACC model with coolness c,
// built from the paper's IIDM (with the CACC vehicle's own tau, g_min) and the CAH:
//   a = a_IIDM                                                  if a_CAH <= a_IIDM
//   a = (1 - c) a_IIDM + c (a_CAH + b tanh((a_IIDM - a_CAH) / b))   otherwise
// c = 1 gives the paper's eq. 12. No branches (math.hpp).
#pragma once
#include <algorithm>
#include <cmath>

#include "model/cf/cah.hpp"
#include "model/cf/iidm_paper.hpp"

namespace psim {

struct Cacc {
  IidmPaper iidm;  // the underlying IIDM (its tau, g_min are the CACC values)
  double c = 1.0;  // coolness factor, 0 = pure IIDM, 1 = paper eq. 12

  double accel(const Situation& s) const {
    const double a_iidm = iidm.accel(s);
    const double a_cah = cah_accel(s.v, s.v_l, s.g, s.a_l, iidm.a_max);
    const double blended = a_cah + iidm.b * std::tanh((a_iidm - a_cah) / iidm.b);
    const double a = std::max((1.0 - c) * a_iidm + c * blended, -iidm.b_max);
    return !s.has_leader || a_cah <= a_iidm ? a_iidm : a;
  }
};

}  // namespace psim
