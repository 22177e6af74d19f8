// The paper's CACC law (eq. 12; docs/models.md): Treiber & Kesting's ACC model with coolness
// c, built on the paper's IIDM (with the CACC vehicle's own tau, g_min) and the CAH (eq. 11):
//   a = a_IIDM                                                      if a_CAH <= a_IIDM
//   a = (1 - c) a_IIDM + c (a_CAH + b tanh((a_IIDM - a_CAH) / b))   otherwise
// c = 1 gives the paper's eq. 12. The IIDM's parameters are this model's (as SUMO's CACC model
// carries its ACC fallback). No branches (math.hpp).
#pragma once
#include <algorithm>
#include <cmath>

#include "model/cf/cah.hpp"
#include "model/cf/iidm_paper.hpp"

namespace psim {

struct Cacc : IidmPaper {
  static constexpr const char* kName = "cacc";
  static constexpr const char* kDescription = "CACC law: paper IIDM blended with the CAH, eq. 12 (coolness c)";
  static constexpr ModelKind kKind = ModelKind::kAcceleration;

  double c = 1.0;  // coolness factor, 0 = pure IIDM, 1 = paper eq. 12

  static constexpr auto params() {
    return concat(rebase<Cacc>(IidmPaper::params()), std::array<Param<Cacc>, 1>{{
                                                         {"c", "1", &Cacc::c, 0.0, 1.0, false,
                                                          "coolness factor of the CAH blend"},
                                                     }});
  }

  double accel(const Situation& s) const {
    const double a_iidm = IidmPaper::accel(s);
    const double a_cah = cah_accel(s.v, s.v_l, s.g, s.a_l, a_max);
    const double blended = a_cah + b * std::tanh((a_iidm - a_cah) / b);
    const double a = std::max((1.0 - c) * a_iidm + c * blended, -b_max);
    return !s.has_leader || a_cah <= a_iidm ? a_iidm : a;
  }
};

}  // namespace psim
