// Phase 5 of the step, vectorized: the situations of all vehicles that use one model are
// gathered into columns, and that model's kernel runs over them in one loop, which the
// compiler turns into SIMD code (the kernels have no branches; glibc's libmvec supplies vector
// exp2, log2 and tanh). The loop is built for AVX-512, AVX2 and baseline x86-64, and the best one
// the CPU has is chosen when the program starts.
#pragma once
#include <cstdint>
#include <vector>

#include "core/ids.hpp"
#include "model/cf/model.hpp"

namespace psim {

// The situations of the vehicles that use one model, as columns (model/cf/situation.hpp units).
// The columns only grow: size() is the number in use this step. All are 8 bytes wide (no
// vehicle has a leader where g is infinite), so the loop vectorizes 8 at a time, not 64.
struct SituationBatch {
  std::vector<VehicleId> vehicle;
  std::vector<double> v, v_l, g, a_l, v_limit, xi;

  std::size_t size() const { return n_; }
  void clear() { n_ = 0; }
  void push(VehicleId id, const Situation& s) {  // s.has_leader must be s.g < infinity
    if (n_ == vehicle.size()) grow();
    vehicle[n_] = id;
    v[n_] = s.v;
    v_l[n_] = s.v_l;
    g[n_] = s.g;
    a_l[n_] = s.a_l;
    v_limit[n_] = s.v_limit;
    xi[n_] = s.xi;
    ++n_;
  }

 private:
  void grow();
  std::size_t n_ = 0;
};

// a_out[vehicle k] = accel(m, situation k) for every k of b, with time step dt.
void accel_batch(const CarFollowingModel& m, double dt, const SituationBatch& b, double* a_out);

}  // namespace psim
