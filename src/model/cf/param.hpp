// The parameter rows of a car-following model (docs/models.md): each names a member of the
// model's parameter struct, its unit, its valid range and a help text. The default value is
// the member's initializer in the struct, so it is written once. The registry
// (model/cf/registry.cpp) turns these rows into validation, defaults and `platoonsim models`.
#pragma once
#include <array>
#include <cstddef>

namespace psim {

template <class M>
struct Param {
  const char* name;
  const char* unit;
  double M::*field;  // the member that holds the value
  double lo, hi;     // valid range
  bool lo_open;      // true: lo itself is not allowed
  const char* help;
};

// The rows of a base model's parameters for a model built on it (the CACC law on the IIDM).
template <class Derived, class Base, std::size_t N>
constexpr std::array<Param<Derived>, N> rebase(const std::array<Param<Base>, N>& rows) {
  std::array<Param<Derived>, N> out{};
  for (std::size_t k = 0; k < N; ++k) {
    const Param<Base>& r = rows[k];
    out[k] = {r.name, r.unit, static_cast<double Derived::*>(r.field), r.lo, r.hi, r.lo_open, r.help};
  }
  return out;
}

template <class M, std::size_t N, std::size_t K>
constexpr std::array<Param<M>, N + K> concat(const std::array<Param<M>, N>& a, const std::array<Param<M>, K>& b) {
  std::array<Param<M>, N + K> out{};
  for (std::size_t k = 0; k < N; ++k) out[k] = a[k];
  for (std::size_t k = 0; k < K; ++k) out[N + k] = b[k];
  return out;
}

// The rows every model has (paper Table 1): v_max, a_max, b, g_min, tau, then the model's own
// rows, then b_max, the emergency deceleration that bounds every result from below.
template <class M, std::size_t K>
constexpr std::array<Param<M>, K + 6> kinematic_params(const std::array<Param<M>, K>& own) {
  const std::array<Param<M>, 5> head{{
      {"v_max", "m/s", &M::v_max, 0.0, 100.0, true, "desired speed"},
      {"a_max", "m/s^2", &M::a_max, 0.0, 10.0, true, "maximal acceleration"},
      {"b", "m/s^2", &M::b, 0.0, 10.0, true, "desired deceleration"},
      {"g_min", "m", &M::g_min, 0.0, 50.0, false, "minimal gap"},
      {"tau", "s", &M::tau, 0.0, 10.0, false, "reaction time / desired time gap"},
  }};
  const std::array<Param<M>, 1> tail{{
      {"b_max", "m/s^2", &M::b_max, 0.0, 20.0, true, "emergency deceleration (lower bound of a)"},
  }};
  return concat(concat(head, own), tail);
}

}  // namespace psim
