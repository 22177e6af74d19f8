// One simulation step: the only place the update order lives (CONVENTIONS "step").
//   1. insert       vehicles whose departure step has come, if their entry point is free
//   2. signals      every signal program's state at t
//   3. leaders      nearest vehicle, obstacle or holding stop line ahead, from the state at t
//   4. accelerate   every kernel from the state at t into `a` (synchronous update: nothing moves
//                   before every vehicle has its acceleration); phase 3 sorts the situations by
//                   model, and each model's kernel then runs over its vehicles in one vectorized
//                   loop (accel_batch.cpp)
//   5. integrate    all vehicles move at once; lane changes at lane ends; exits; detectors
//   6. ++step       t = step * dt is computed, never accumulated
// Invariants are checked on the way: a NaN or infinite acceleration (phase 4), a negative
// speed or non-finite position (phase 5), a negative gap (phase 3, and after the last step).
#include <cmath>
#include <fmt/format.h>

#include "core/diag.hpp"
#include "core/rng.hpp"
#include "sim/integrate.hpp"
#include "sim/world.hpp"

namespace psim {

void World::step() {
  insert_departures();
  update_signals();
  leaders_and_accelerations();
  integrate_and_move();
  ++ctx_.step;
}

void World::insert_departures() {
  if (pending_.empty() || pending_.front().step > ctx_.step) return;
  std::vector<Departure> still_waiting;
  std::vector<char> lane_blocked(net_.lanes.size(), 0);
  for (const Departure& d : pending_) {
    if (d.step > ctx_.step) {
      still_waiting.push_back(d);
      continue;
    }
    // Policy: first come, first served per lane; a vehicle enters only if the vehicle
    // behind which it would stand is at least its equilibrium gap g_min + v tau ahead.
    bool fits = !lane_blocked[d.lane.index()];
    if (fits) {
      const Kinematics k = kinematics(classes_[d.cls].model);
      for (VehicleId j : lane_order_[d.lane.index()]) {
        const double tail = veh_.x[j.index()] - veh_.length[j.index()];
        const double front = veh_.x[j.index()];
        if (front >= d.x && tail - d.x < k.g_min + d.v * k.tau) fits = false;
        if (front < d.x && d.x - classes_[d.cls].length - front < k.g_min) fits = false;
      }
    }
    if (fits) {
      add_vehicle(d.cls, d.lane, d.x, d.v);
    } else {
      if (d.step == ctx_.step) ++delayed_insertions_;
      lane_blocked[d.lane.index()] = 1;
      still_waiting.push_back(d);
    }
  }
  pending_.swap(still_waiting);
}

void World::update_signals() {
  const double t = ctx_.t();
  for (std::size_t s = 0; s < net_.signals.size(); ++s) {
    const SignalProgram& p = net_.signals[s];
    std::string& state = signal_state_[s];
    state.resize(p.phases.front().state.size());
    for (std::size_t k = 0; k < state.size(); ++k) state[k] = p.state_at(t, static_cast<int>(k));
  }
}

void World::leaders_and_accelerations() {
  const double dt = ctx_.dt;
  const double inv_dt = 1.0 / dt;
  for (auto& b : batches_) b.clear();
  // Leaders, and each vehicle's situation into the batch of the model it uses now.
  for (std::size_t l = 0; l < lane_order_.size(); ++l) {
    const auto& order = lane_order_[l];
    const double v_limit = net_.lanes[l].speed_limit;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const VehicleId i = order[k];
      const std::size_t n = i.index();
      const Ahead ahead = nearest_ahead(l, k);
      store_leader(i, ahead);
      const VehicleId lead = ahead.leader;
      const ClassId owner = classes_.model_class(veh_.cls[n], lead.valid() ? veh_.cls[lead.index()] : ClassId());
      Situation s;
      s.v = veh_.v[n];
      if (lead.valid()) {
        s.v_l = veh_.v[lead.index()];
        s.a_l = (s.v_l - veh_.v_prev[lead.index()]) * inv_dt;  // effective, over the last step
      }
      s.g = ahead.gap;
      s.v_limit = v_limit;
      s.dt = dt;
      s.has_leader = ahead.gap != kNoGap;
      if (speed_model_[owner.index()]) {
        // one independent draw per (seed, vehicle, step): same on any thread count
        s.xi = RandomStream(cfg_.seed ^ mix64(static_cast<std::uint64_t>(n) * 0x100000001b3ULL +
                                              static_cast<std::uint64_t>(ctx_.step)))
                   .uniform();
      }
      batches_[owner.index()].push(i, s);
      veh_.speed_model[n] = speed_model_[owner.index()];
    }
  }
  // Every model over its vehicles at once (vectorized), straight into `a`.
  for (std::size_t c = 0; c < batches_.size(); ++c) {
    const SituationBatch& b = batches_[c];
    if (b.size() > 0) accel_batch(classes_.all()[c].model, dt, b, veh_.a.data());
  }
  // A NaN or infinite acceleration stops the run with the vehicle and its inputs.
  for (std::size_t c = 0; c < batches_.size(); ++c) {
    const SituationBatch& b = batches_[c];
    for (std::size_t k = 0; k < b.size(); ++k) {
      const std::size_t n = b.vehicle[k].index();
      if (std::isfinite(veh_.a[n])) continue;
      throw InvariantViolation(fmt::format(
          "non-finite acceleration at step {} (t = {:.2f} s): vehicle {} (class {}, model of class {}) got a = {} "
          "from Situation{{v = {}, v_l = {}, g = {}, a_l = {}, v_limit = {}, has_leader = {}}}",
          ctx_.step, ctx_.t(), n, classes_[veh_.cls[n]].name, classes_.all()[c].name, veh_.a[n], b.v[k], b.v_l[k],
          b.g[k], b.a_l[k], b.v_limit[k], b.g[k] != kNoGap));
    }
  }
}

void World::integrate_and_move() {
  const double dt = ctx_.dt;
  for (std::size_t l = 0; l < lane_order_.size(); ++l) {
    auto& order = lane_order_[l];
    const bool has_detectors = !lane_detectors_[l].empty();
    for (const VehicleId i : order) {
      const std::size_t n = i.index();
      const double v0 = veh_.v[n];
      const double a = veh_.a[n];
      const Motion m = veh_.speed_model[n] ? euler_speed_step(v0, a, dt) : ballistic_step(v0, a, dt);
      if (!(m.v1 >= 0.0) || !std::isfinite(m.dx))
        throw InvariantViolation(fmt::format(
            "invalid motion at step {} (t = {:.2f} s): vehicle {} with v = {}, a = {} gives v' = {}, dx = {}",
            ctx_.step, ctx_.t(), i.value, v0, a, m.v1, m.dx));
      const double x0 = veh_.x[n];
      veh_.x_prev[n] = x0;
      veh_.v_prev[n] = v0;
      veh_.v[n] = m.v1;
      veh_.x[n] = x0 + m.dx;
      if (has_detectors) detect(i, LaneId(static_cast<int>(l)), x0, x0 + m.dx, v0, a);
    }
    vehicle_updates_ += static_cast<std::int64_t>(order.size());
  }
  // Lane ends: the front vehicles of each lane that passed its end move on or leave.
  // Lanes are handled one by one; a vehicle moved onto a later lane is not moved twice
  // because it enters behind that lane's vehicles and its position is lane-local.
  for (std::size_t l = 0; l < lane_order_.size(); ++l) {
    auto& order = lane_order_[l];
    std::size_t passed = 0;
    while (passed < order.size() && veh_.x[order[passed].index()] > net_.lanes[l].length) ++passed;
    if (passed == 0) continue;
    std::vector<VehicleId> moving(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(passed));
    order.erase(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(passed));
    for (const VehicleId i : moving) {
      const std::size_t n = i.index();
      LaneId lane(static_cast<int>(l));
      double x = veh_.x[n];
      double from = veh_.x_prev[n];  // start of this step's move, in the current lane's coordinates
      bool left = false;
      while (x > net_.lane(lane).length) {
        const double len = net_.lane(lane).length;
        const LaneId next = net_.lane(lane).next;
        if (!next.valid()) {
          left = true;
          break;
        }
        x -= len;
        from -= len;
        lane = next;
        // detectors on the lanes entered this step
        if (!lane_detectors_[lane.index()].empty()) detect(i, lane, from, x, veh_.v_prev[n], veh_.a[n]);
      }
      if (left) {
        veh_.active[n] = 0;
        veh_.arrive_step[n] = ctx_.step + 1;
        continue;
      }
      veh_.x[n] = x;
      veh_.lane[n] = lane;
      insert_sorted(lane, i);
    }
  }
}

}  // namespace psim
