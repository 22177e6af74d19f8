// Phase 5 of the step, vectorized: the situations of all vehicles that use one model are
// gathered into columns, and that model's kernel runs over them in one loop, which the
// compiler turns into SIMD code (the kernels have no branches; glibc's libmvec supplies vector
// exp2, log2 and tanh). The loop is built for AVX-512, AVX2 and baseline x86-64, and the best one
// the CPU has is chosen when the program starts.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "core/ids.hpp"
#include "model/cf/model.hpp"

namespace psim {

// An allocator whose vectors leave the rows they grow by as default-initialization leaves them
// (a double unset): a batch writes each row before it reads it, so growing need not zero them.
template <class T>
struct UnsetRows : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UnsetRows<U>;
  };
  UnsetRows() = default;
  template <class U>
  UnsetRows(const UnsetRows<U>&) noexcept {}
  template <class U>
  void construct(U* p) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};
template <class T>
using BatchColumn = std::vector<T, UnsetRows<T>>;

// The situations of the vehicles that use one model, as columns (model/cf/situation.hpp units).
// The columns only grow, at once to what is asked for: size() is the number in use this step.
// All are 8 bytes wide (no vehicle has a leader where g is infinite), so the loop vectorizes 8
// at a time, not 64.
struct SituationBatch {
  BatchColumn<VehicleId> vehicle;
  BatchColumn<double> v, v_l, g, a_l, v_limit, xi;

  std::size_t size() const { return n_; }
  void clear() { n_ = 0; }
  // n rows, those below the old size kept (the rest to be written by place()).
  void resize(std::size_t n);
  // o's situations at rows [at, at + o.size()) (the parts of a phase on threads, merged in lane
  // order); the rows must exist (resize).
  void place(const SituationBatch& o, std::size_t at);
  void push(VehicleId id, const Situation& s) {  // s.has_leader must be s.g < infinity
    if (n_ == vehicle.size()) grow(n_ + 1);
    columns().put(n_, id, s);
    ++n_;
  }

  // Appends to one batch through raw pointers, with room made first for as many as may come:
  // a run of situations is written without reading the batch's vectors or checking their size
  // again for each (leaders.cpp, follow_plain). The batch's size is set by close().
  class Tail;

 private:
  // The columns' storage, written at row k.
  struct Columns {
    VehicleId* vehicle;
    double *v, *v_l, *g, *a_l, *v_limit, *xi;
    void put(std::size_t k, VehicleId id, const Situation& s) const {
      vehicle[k] = id;
      v[k] = s.v;
      v_l[k] = s.v_l;
      g[k] = s.g;
      a_l[k] = s.a_l;
      v_limit[k] = s.v_limit;
      xi[k] = s.xi;
    }
  };
  Columns columns() {
    return {vehicle.data(), v.data(), v_l.data(), g.data(), a_l.data(), v_limit.data(), xi.data()};
  }
  void grow(std::size_t rows);  // room for at least that many rows
  std::size_t n_ = 0;
};

class SituationBatch::Tail {
 public:
  void open(SituationBatch& b, std::size_t room) {
    if (b.n_ + room > b.vehicle.size()) b.grow(b.n_ + room);
    b_ = &b;
    n_ = b.n_;
    c_ = b.columns();
  }
  void push(VehicleId id, const Situation& s) {  // at most `room` between open and close
    c_.put(n_, id, s);
    ++n_;
  }
  void close() const { b_->n_ = n_; }

 private:
  SituationBatch* b_ = nullptr;
  std::size_t n_ = 0;
  Columns c_{};
};

// Safe by construction (docs/engine.md): the largest acceleration over the next step after
// which a vehicle at speed v, g behind a leader at v_l, can still stop behind it braking at b
// should that leader brake at b_l from now (a standing obstacle: v_l = 0; g infinite: no
// bound). Without branches, so that it vectorizes with the kernels.
inline double safe_accel(double v, double g, double v_l, double b_l, double b, double dt) {
  const double half_inv_bl = 0.5 / b_l, inv_dt = 1.0 / dt;  // loop invariants: hoisted
  // where the leader stops, from i's front: over the step, then after it
  const double v_l1 = std::max(0.0, v_l - b_l * dt);
  const double dx_l = v_l1 > 0.0 ? 0.5 * (v_l + v_l1) * dt : v_l * v_l * half_inv_bl;
  const double room = g + dx_l + v_l1 * v_l1 * half_inv_bl;
  // the largest v' with (v + v') dt / 2 + v'^2 / (2 b) <= room, or a stop within the step
  const double c = 2.0 * room - v * dt;
  const double u = -0.5 * b * dt + std::sqrt(0.25 * b * b * dt * dt + b * std::max(c, 0.0));
  const double stop = room > 0.0 ? -v * v / (2.0 * room) : -v * inv_dt - b;
  return c > 0.0 ? (u - v) * inv_dt : stop;
}

// a_out[vehicle k] = accel(m, situation k) for every k of b in [first, end), with time step dt;
// with b_max > 0 bounded by safe_accel (leader and vehicle braking at b_max). A row goes through
// the vector loop or its scalar tail by its place in the rows given, so a batch cut into ranges
// at multiples of 64 rows gets the same results as in one call (the tail is the last range's).
void accel_batch(const CarFollowingModel& m, double dt, const SituationBatch& b, std::size_t first, std::size_t end,
                 double* a_out, double b_max = 0.0);

}  // namespace psim
