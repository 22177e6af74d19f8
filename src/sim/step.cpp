// One simulation step: the only place the update order lives (CONVENTIONS "step").
//   1. insert       vehicles whose departure step has come, if their entry point is free;
//                   teleporting vehicles (SUMO runs) that find room ahead on their route
//   2. signals      every signal program's state at t
//   3. lane change  each vehicle every lc_every_ steps (staggered): mandatory or MOBIL, applied
//                   one at a time in lane order so that no two vehicles take the same gap
//   4. leaders      nearest vehicle, obstacle or holding stop line ahead, from the state at t
//   5. accelerate   every kernel from the state at t into `a` (synchronous update: nothing moves
//                   before every vehicle has its acceleration); phase 3 sorts the situations by
//                   model, and each model's kernel then runs over its vehicles in one vectorized
//                   loop (accel_batch.cpp)
//   6. integrate    all vehicles move at once; moves across connections at lane ends; exits;
//                   detectors; trip statistics and the gridlock watch (or teleports); the
//                   dwell of vehicles at their stops (stops.cpp)
//   7. ++step       t = step * dt is computed, never accumulated
// Invariants are checked on the way: a NaN or infinite acceleration (phase 4), a negative
// speed or non-finite position (phase 6), a negative gap (phase 4, and after the last step).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/diag.hpp"
#include "core/rng.hpp"
#include "sim/integrate.hpp"
#include "sim/world.hpp"

namespace psim {

void World::step() {
  insert_departures();
  if (!teleporting_.empty()) continue_teleports();
  update_signals();
  change_lanes();
  if (cfg_.platoons.enabled) manage_platoons();
  leaders_and_accelerations();
  integrate_and_move();
  if (!stopping_.empty()) update_stops();
  if (!teleport_due_.empty()) start_teleports();
  ++ctx_.step;
}

void World::update_signals() {
  const double t = ctx_.t();
  for (std::size_t s = 0; s < net_.signals.size(); ++s) signal_state_[s] = net_.signals[s].phase_at(t).state.c_str();
}

Situation World::situation_for(VehicleId i, const Ahead& ahead, double v_limit, ClassId* owner, bool draw) const {
  const std::size_t n = i.index();
  const VehicleId lead = ahead.leader;
  const bool platoons = cfg_.platoons.enabled && plat_id_[n] >= 0;
  *owner = platoons ? classes_.model_class_in_mode(veh_.cls[n], cooperative_mode(n))
                    : classes_.model_class(veh_.cls[n], lead.valid() ? veh_.cls[lead.index()] : ClassId());
  Situation s;
  s.v = veh_.v[n];
  if (lead.valid()) {
    s.v_l = veh_.v[lead.index()];
    s.a_l = (s.v_l - veh_.v_prev[lead.index()]) * (1.0 / ctx_.dt);  // effective, over the last step
  }
  // a platoon follower's feed-forward: the CAH sees the platoon leader's acceleration (the
  // smaller of it and the predecessor's when the leader brakes), docs/platoons.md
  if (platoons && lead.valid() && plat_state_[n] == PlatoonState::kFollower) {
    double a_leader;
    Intent intent;
    leader_info(n, &a_leader, &intent);
    s.a_l = intent == Intent::kBrake ? std::min(s.a_l, a_leader) : a_leader;
  }
  s.g = ahead.gap;
  s.v_limit = v_limit * veh_.speed_factor[n];
  s.dt = ctx_.dt;
  s.has_leader = ahead.gap != kNoGap;
  if (draw && speed_model_[owner->index()]) {
    // one independent draw per (seed, vehicle, step): same on any thread count
    s.xi = RandomStream(cfg_.seed ^ mix64(static_cast<std::uint64_t>(n) * 0x100000001b3ULL +
                                          static_cast<std::uint64_t>(ctx_.step)))
               .uniform();
  }
  return s;
}

void World::yield_to_merger(std::size_t l, VehicleId i, Ahead& a) const {
  const std::size_t n = i.index();
  // it stops g_min behind the merger's tail; who is already nearer goes on
  const double d = yield_pos_[l] - class_g_min_[veh_.cls[n].index()] - veh_.x[n];
  if (!(d > 0.0) || !(d < a.gap)) return;
  // only who can stop there at its comfortable deceleration makes room
  if (veh_.v[n] * veh_.v[n] > 2.0 * class_b_[veh_.cls[n].index()] * d) return;
  a = {VehicleId(), d};
}

double World::accel_behind(VehicleId i, const Ahead& a, double v_limit) const {
  ClassId owner;
  const Situation s = situation_for(i, a, v_limit, &owner, false);
  return accel(classes_[owner].model, s);
}

void World::leaders_and_accelerations() {
  const double dt = ctx_.dt;
  for (auto& b : batches_) b.clear();
  const bool platoons = cfg_.platoons.enabled;
  // Leaders, and each vehicle's situation into the batch of the model it uses now.
  for (std::size_t l = 0; l < lane_order_.size(); ++l) {
    const auto& order = lane_order_[l];
    const double v_limit = net_.lanes[l].speed_limit;
    const bool yielding = yield_until_[l] > ctx_.step;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const VehicleId i = order[k];
      const std::size_t n = i.index();
      Ahead ahead = nearest_ahead(l, k);
      if (yielding) yield_to_merger(l, i, ahead);
      store_leader(i, ahead);
      if (platoons && plat_id_[n] >= 0) platoon_step(i, ahead);
      ClassId owner;
      const Situation s = situation_for(i, ahead, v_limit, &owner);
      batches_[owner.index()].push(i, s);
      veh_.speed_model[n] = speed_model_[owner.index()];
    }
  }
  if (platoons) check_platoons();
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
  constexpr double kStopped = 0.1;  // m/s, SUMO's "waiting" speed
  const auto gridlock_steps = static_cast<std::int32_t>(std::min(cfg_.gridlock_time / dt, 2e9));
  for (std::size_t l = 0; l < lane_order_.size(); ++l) {
    auto& order = lane_order_[l];
    const bool has_detectors = !lane_detectors_[l].empty();
    const double v_limit = net_.lanes[l].speed_limit;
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
      // trip statistics (SUMO's tripinfo definitions; time at a scheduled stop is stopTime,
      // not waiting or lost) and the gridlock watch
      veh_.distance[n] += m.dx;
      if (veh_.stop_until[n] >= 0) {
        veh_.stop_time[n] += dt;
        continue;
      }
      const double v_allowed = std::min(v_limit * veh_.speed_factor[n], class_v_max_[veh_.cls[n].index()]);
      veh_.time_loss[n] += dt * std::max(0.0, 1.0 - m.v1 / v_allowed);
      if (m.v1 < kStopped) {
        veh_.waiting[n] += dt;
        if (v0 >= kStopped) ++veh_.stops[n];
        if (++veh_.standing[n] > gridlock_steps) {
          if (!cfg_.teleport) gridlock(i);
          veh_.standing[n] = 0;
          teleport_due_.push_back(i);
        }
      } else {
        veh_.standing[n] = 0;
      }
    }
    vehicle_updates_ += static_cast<std::int64_t>(order.size());
  }
  // Lane ends: the front vehicles of each lane that passed its end move on along the
  // connection their route takes, or leave. Lanes are handled one by one; a vehicle moved
  // onto a later lane is not moved twice because it enters behind that lane's vehicles and
  // its position is lane-local.
  for (std::size_t l = 0; l < lane_order_.size(); ++l) {
    auto& order = lane_order_[l];
    std::size_t passed = 0;
    while (passed < order.size() && veh_.x[order[passed].index()] > net_.lanes[l].length) ++passed;
    if (passed == 0) continue;
    moving_.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(passed));
    order.erase(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(passed));
    for (const VehicleId i : moving_) {
      const std::size_t n = i.index();
      LaneId lane(static_cast<int>(l));
      double x = veh_.x[n];
      double from = veh_.x_prev[n];  // start of this step's move, in the current lane's coordinates
      bool left = false;
      while (x > net_.lane(lane).length) {
        const double len = net_.lane(lane).length;
        bool leaves = false;
        const ConnectionId cid = next_connection(i, lane, veh_.route_pos[n], &leaves);
        if (leaves) {
          left = true;
          break;
        }
        if (!cid.valid()) {
          // The lane ends for this route: the vehicle stops at its end. A short overshoot (a
          // lane change close to the end) is held at the end and counted; a long one is a bug.
          // Short: 0.5 m, plus what emergency braking moves within one step (b_max dt^2,
          // which matters at SUMO's 1 s steps).
          constexpr double kRounding = 1e-6;  // m
          const double overshoot = 0.5 + class_b_max_[veh_.cls[n].index()] * dt * dt;
          if (x - len > overshoot)
            throw InvariantViolation(fmt::format(
                "vehicle {} drove {:.6f} m past the end of lane '{}', which does not continue on its route",
                i.value, x - len, net_.lane(lane).id));
          if (x - len > kRounding) {
            ++wall_overshoots_;
            veh_.v[n] = 0.0;
          }
          veh_.distance[n] -= x - len;
          x = len;
          break;
        }
        const LaneId next = net_.connection(cid).next();
        if (cfg_.platoons.enabled && net_.connection(cid).stop) platoon_crossing(i, net_.connection(cid));
        x -= len;
        from -= len;
        lane = next;
        if (!net_.link(net_.lane(next).link).internal && veh_.route[n].valid()) ++veh_.route_pos[n];
        // detectors on the lanes entered this step
        if (!lane_detectors_[lane.index()].empty()) detect(i, lane, from, x, veh_.v_prev[n], veh_.a[n]);
      }
      if (left) {
        veh_.arrive_lane[n] = lane;
        veh_.arrive_pos[n] = net_.lane(lane).length;
        veh_.arrive_speed[n] = veh_.v[n];
        veh_.active[n] = 0;
        veh_.arrive_step[n] = ctx_.step + 1;
        arrivals_.push_back(i);
        continue;
      }
      veh_.x[n] = x;
      veh_.lane[n] = lane;
      update_wall(i);
      insert_sorted(lane, i);
    }
  }
}

void World::gridlock(VehicleId i) const {
  const std::size_t n = i.index();
  const Lane& lane = net_.lane(veh_.lane[n]);
  const Link& link = net_.link(lane.link);
  const std::string node = link.to.valid() ? net_.nodes[link.to.index()].id : std::string("(none)");
  throw Gridlock(fmt::format(
      "gridlock at t = {:.2f} s: vehicle {} (class {}, trip {}) has stood for {:.0f} s on lane '{}' at x = {:.2f} of "
      "{:.2f} m, before node '{}', {} vehicles queued on the lane",
      ctx_.t(), i.value, classes_[veh_.cls[n]].name, veh_.trip[n], cfg_.gridlock_time, lane.id, veh_.x[n],
      lane.length, node, lane_order_[veh_.lane[n].index()].size()));
}

}  // namespace psim
