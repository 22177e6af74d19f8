// The closed set of car-following models (value semantics, no heap, no inheritance at run
// time). Adding a model is one kernel file and one entry in ModelTypes below: the variant,
// the registry rows (registry.cpp), the batch loops (sim/accel_batch.cpp) and `platoonsim
// models` follow from the list, and the concept says what a kernel must provide.
#pragma once
#include <concepts>
#include <string_view>
#include <type_traits>
#include <variant>

#include "model/cf/cacc.hpp"
#include "model/cf/idm.hpp"
#include "model/cf/iidm_book.hpp"
#include "model/cf/iidm_paper.hpp"
#include "model/cf/krauss.hpp"

namespace psim {

// What a car-following kernel is (docs/models.md, "Adding a model"):
//   - a parameter struct, default-constructible: the member initializers are the defaults;
//   - its registry name, a one-line description and its kind (acceleration or next speed);
//   - params(): a row per parameter (model/cf/param.hpp);
//   - the kinematic parameters every model has, in SI units: v_max (m/s), a_max, b, b_max
//     (m/s^2), g_min (m), tau (s), which the engine uses outside the kernel;
//   - accel(Situation) const: a pure function of the situation (no step, no world, no RNG).
template <class M>
concept CarFollowingKernel = std::default_initializable<M> && requires(const M m, const Situation& s) {
  { m.accel(s) } -> std::same_as<double>;
  { M::kName } -> std::convertible_to<std::string_view>;
  { M::kDescription } -> std::convertible_to<std::string_view>;
  { M::kKind } -> std::convertible_to<ModelKind>;
  M::params();
  { m.v_max } -> std::convertible_to<double>;
  { m.a_max } -> std::convertible_to<double>;
  { m.b } -> std::convertible_to<double>;
  { m.b_max } -> std::convertible_to<double>;
  { m.g_min } -> std::convertible_to<double>;
  { m.tau } -> std::convertible_to<double>;
};

template <CarFollowingKernel... Models>
struct ModelList {
  using Variant = std::variant<Models...>;
};

// The models, in the order `platoonsim models` lists them.
using ModelTypes = ModelList<IidmPaper, IidmBook, Idm, Cacc, Krauss>;
using CarFollowingModel = ModelTypes::Variant;

inline double accel(const CarFollowingModel& m, const Situation& s) {
  return std::visit([&s](const auto& k) { return k.accel(s); }, m);
}

inline ModelKind kind(const CarFollowingModel& m) {
  return std::visit([](const auto& k) { return std::decay_t<decltype(k)>::kKind; }, m);
}

// The kinematic parameters every model has (used by equilibrium, stop lines and insertion).
struct Kinematics {
  double v_max, a_max, b, g_min, tau;  // m/s, m/s^2, m/s^2, m, s
};

inline Kinematics kinematics(const CarFollowingModel& m) {
  return std::visit([](const auto& k) -> Kinematics { return {k.v_max, k.a_max, k.b, k.g_min, k.tau}; }, m);
}

}  // namespace psim
