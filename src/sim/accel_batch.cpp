#include "sim/accel_batch.hpp"

#include <algorithm>
#include <limits>

namespace psim {

void SituationBatch::grow(std::size_t rows) {
  const std::size_t cap = std::max({std::size_t{64}, 2 * vehicle.size(), rows});
  vehicle.resize(cap);
  for (auto* col : {&v, &v_l, &g, &a_l, &v_limit, &xi}) col->resize(cap);
}

void SituationBatch::resize(std::size_t n) {
  if (n > vehicle.size()) grow(n);
  n_ = n;
}

void SituationBatch::place(const SituationBatch& o, std::size_t at) {
  const auto to_row = static_cast<std::ptrdiff_t>(at);
  std::copy_n(o.vehicle.begin(), o.n_, vehicle.begin() + to_row);
  const BatchColumn<double>* from[] = {&o.v, &o.v_l, &o.g, &o.a_l, &o.v_limit, &o.xi};
  BatchColumn<double>* to[] = {&v, &v_l, &g, &a_l, &v_limit, &xi};
  for (std::size_t c = 0; c < 6; ++c) std::copy_n(from[c]->begin(), o.n_, to[c]->begin() + to_row);
}

namespace {

// (GCC only: clang does not clone function templates, and its builds, such as the fuzz
// targets', run the baseline)
#if defined(__x86_64__) && defined(__GLIBC__) && !defined(__clang__)
#define PSIM_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define PSIM_CLONES
#endif

// One kernel over the columns, cloned for AVX-512, AVX2 and baseline x86-64; std::visit below
// instantiates it for every model of the closed set (model/cf/model.hpp).
template <class Model>
PSIM_CLONES void batch(const Model& m, double dt, std::size_t n, const double* v, const double* v_l, const double* g,
                       const double* a_l, const double* v_limit, const double* xi, const VehicleId* vehicle,
                       double* a_out, double b_max) {
  const bool bounded = b_max > 0.0;
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    Situation s;
    s.v = v[k];
    s.v_l = v_l[k];
    s.g = g[k];
    s.a_l = a_l[k];
    s.v_limit = v_limit[k];
    s.dt = dt;
    s.xi = xi[k];
    s.has_leader = g[k] != std::numeric_limits<double>::infinity();
    const double a = m.accel(s);
    const double lim = safe_accel(s.v, s.g, s.v_l, b_max, b_max, dt);
    // (a non-finite a stays as it is, for the invariant check)
    a_out[vehicle[k].index()] = bounded && a > lim && a < std::numeric_limits<double>::infinity() ? lim : a;
  }
}

}  // namespace

void accel_batch(const CarFollowingModel& m, double dt, const SituationBatch& b, std::size_t first, std::size_t end,
                 double* a_out, double b_max) {
  if (end <= first) return;
  const std::size_t k = first;
  std::visit(
      [&](const auto& model) {
        batch(model, dt, end - first, b.v.data() + k, b.v_l.data() + k, b.g.data() + k, b.a_l.data() + k,
              b.v_limit.data() + k, b.xi.data() + k, b.vehicle.data() + k, a_out, b_max);
      },
      m);
}

}  // namespace psim
