// The closed set of car-following models (value semantics, no heap, no inheritance).
// Adding a model: one kernel file, one alternative here, one row in registry.cpp and one
// PSIM_BATCH_FOR line in sim/accel_batch.cpp (the build fails without it).
#pragma once
#include <variant>

#include "model/cf/cacc.hpp"
#include "model/cf/idm.hpp"
#include "model/cf/iidm_book.hpp"
#include "model/cf/iidm_paper.hpp"
#include "model/cf/krauss.hpp"

namespace psim {

using CarFollowingModel = std::variant<IidmPaper, IidmBook, Idm, Cacc, Krauss>;

inline double accel(const CarFollowingModel& m, const Situation& s) {
  return std::visit([&s](const auto& k) { return k.accel(s); }, m);
}

inline ModelKind kind(const CarFollowingModel& m) {
  return std::holds_alternative<Krauss>(m) ? ModelKind::kNextSpeed : ModelKind::kAcceleration;
}

// The kinematic parameters every model has (used by equilibrium and stop lines).
struct Kinematics {
  double v_max, a_max, b, g_min, tau;  // m/s, m/s^2, m/s^2, m, s
};

inline Kinematics kinematics(const CarFollowingModel& m) {
  return std::visit(
      [](const auto& k) -> Kinematics {
        if constexpr (std::is_same_v<std::decay_t<decltype(k)>, Cacc>) {
          return {k.iidm.v_max, k.iidm.a_max, k.iidm.b, k.iidm.g_min, k.iidm.tau};
        } else {
          return {k.v_max, k.a_max, k.b, k.g_min, k.tau};
        }
      },
      m);
}

}  // namespace psim
