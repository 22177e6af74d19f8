// Phases 4 and 5 (docs/engine.md): for every vehicle, lane by lane and front first, the
// nearest thing ahead from the state at t (sim/road.cpp), the no-collision check, the step of
// its platoon state machine, the model it uses now and its situation, gathered per model;
// then every model's kernel over its vehicles at once (accel_batch.cpp) into `a`: nothing
// moves before every vehicle has its acceleration (synchronous update).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <fmt/format.h>

#include "core/diag.hpp"
#include "core/rng.hpp"
#include "sim/lane_parts.hpp"
#include "sim/phases.hpp"
#include "sim/platoon_steps.hpp"
#include "sim/situation.hpp"

namespace psim {

namespace {

// A column entry is written only when its value changes: most stay as they were from step to
// step, and an unwritten cache line can stay in both cores' caches while the other thread's
// part writes its neighbours (docs/engine.md, "Threads").
template <class T>
[[gnu::always_inline]] inline void keep(T& slot, T value) {
  if (!(slot == value)) slot = value;
}

[[noreturn]] void collision(const SimModel& m, const StepContext& ctx, const VehicleTable& veh, VehicleId i,
                            VehicleId j, double gap) {
  const auto& c = m.classes[veh.cls[i.index()]];
  std::string other = j.valid()
                          ? fmt::format("vehicle {} (lane '{}', x = {:.6f} m, v = {:.6f} m/s)", veh.key[j.index()],
                                        m.net.lane(veh.lane[j.index()]).id, veh.x[j.index()], veh.v[j.index()])
                          : std::string("an obstacle or stop line");
  throw InvariantViolation(
      fmt::format("collision at step {} (t = {:.2f} s): vehicle {} (class {}, lane '{}', x = {:.6f} m, v = {:.6f} m/s, "
                  "a = {:.6f} m/s^2) has gap {:.6f} m to {}",
                  ctx.step, ctx.t(), veh.key[i.index()], c.name, m.net.lane(veh.lane[i.index()]).id, veh.x[i.index()],
                  veh.v[i.index()], veh.a[i.index()], gap, other));
}

CollisionEvent collision_event(const StepContext& ctx, const VehicleTable& veh, VehicleId i, const Road::Ahead& a) {
  const std::size_t n = i.index();
  const VehicleId j = a.leader;
  // this step or the last (the move that made the overlap may be the last step's)
  auto moved = [&](const std::vector<Step>& col) {
    return col[n] >= ctx.step - 1 || (j.valid() && col[j.index()] >= ctx.step - 1);
  };
  const char* cause = moved(veh.depart_step)        ? "insertion"
                      : moved(veh.last_lane_change) ? "lane_change"
                      : j.valid() && veh.lane[j.index()] != veh.lane[n] ? "junction"
                                                                        : "following";
  return {ctx.step, ctx.t(), i, j, veh.lane[n], j.valid() ? veh.lane[j.index()] : LaneId(), a.gap, veh.v[n],
          j.valid() ? veh.v[j.index()] : 0.0, cause};
}

// Records the leader columns; a negative gap is a collision (InvariantViolation, or counted
// and clamped to 0 under OnCollision::kCount: the kernel then sees a touching leader and stops).
// Inlined: it runs for every vehicle in every step.
[[gnu::always_inline]] inline void store_leader(const SimModel& m, const StepContext& ctx, VehicleTable& veh,
                                                std::int64_t& collisions, std::vector<CollisionEvent>& events,
                                                VehicleId i, Road::Ahead& a) {
  constexpr double kTolerance = 1e-9;  // m, rounding allowance of the no-collision check
  const std::size_t n = i.index();
  keep(veh.leader[n], a.leader);
  veh.gap[n] = a.gap;
  if (a.gap < -kTolerance) {
    if (m.cfg.on_collision == SimConfig::OnCollision::kStop) collision(m, ctx, veh, i, a.leader, a.gap);
    if (veh.contact[n] == Contact::kClear) {
      ++collisions;
      events.push_back(collision_event(ctx, veh, i, a));
    }
    veh.contact[n] = Contact::kOverlapping;
    a.gap = veh.gap[n] = 0.0;
  } else {
    keep(veh.contact[n], Contact::kClear);
  }
}

// A lane's front vehicle standing at the line of a stop sign or all-way stop it takes has made
// its stop there.
void note_stop(const Road& road, VehicleTable& veh, std::size_t l, VehicleId i) {
  constexpr double kAtLine = 2.0;  // m
  const std::size_t n = i.index();
  const Lane& lane = road.m.net.lanes[l];
  if (lane.length - veh.x[n] > kAtLine) return;
  bool leaves = false;
  const ConnectionId c = road.next_connection(i, LaneId(static_cast<int>(l)), veh.route_pos[n], &leaves);
  if (!c.valid()) return;
  const Connection& cc = road.m.net.connection(c);
  if (!cc.stop && (cc.state == 's' || cc.state == 'w')) veh.stopped_at[n] = c;
}

// The vehicles of a plain lane from the k-th on (k > 0): each that has no wall and no stop
// ahead, does not overlap the vehicle ahead and, where the lane has more than one way out
// (`diverging`), cannot reach the lane's end within its braking distance and two steps (where
// Road::beyond_diverging looks beyond it), follows that vehicle and nothing else. It gets
// what the general path of find_leaders would give it, in a loop whose columns stay in
// registers. Returns the first k it could not take (order.size(): all taken).
std::size_t follow_plain(const SimModel& m, const StepContext& ctx, VehicleTable& veh,
                         std::vector<SituationBatch>& batches, const std::vector<VehicleId>& order, std::size_t k,
                         double v_limit, bool diverging, double lane_length) {
  const VehicleId* ord = order.data();
  const std::size_t end = order.size();
  const double* x = veh.x.data();
  const double* length = veh.length.data();
  const double* wall = veh.wall.data();
  const std::int32_t* next_stop = veh.next_stop.data();
  const double* v = veh.v.data();
  const double* v_prev = veh.v_prev.data();
  const double* speed_factor = veh.speed_factor.data();
  const double* max_speed = veh.max_speed.data();
  const ClassId* cls = veh.cls.data();
  VehicleId* leader = veh.leader.data();
  double* gap = veh.gap.data();
  double* hold = veh.hold.data();
  Contact* contact = veh.contact.data();
  Update* update = veh.update.data();
  const ClassProfile* profile = m.profile.data();
  SituationBatch* batch = batches.data();
  const double dt = ctx.dt, inv_dt = 1.0 / ctx.dt;
  // vehicle q's leader columns and situation; false: it takes the general path
  auto prepare = [&](std::size_t q, Situation& s, ClassId& owner) {
    const std::size_t n = ord[q].index(), j = ord[q - 1].index();
    if (wall[n] != Road::kNoGap || next_stop[n] >= 0) return false;
    if (diverging) {
      const double vn = v[n], to_end = lane_length - x[n];
      if (!(to_end > vn * vn / (2.0 * profile[cls[n].index()].b) + 2.0 * vn * dt)) return false;
    }
    const double g = x[j] - length[j] - x[n];
    if (!(g >= 0.0)) return false;  // an overlap (or rounding) takes the general path
    keep(leader[n], ord[q - 1]);
    gap[n] = g;
    keep(hold[n], Road::kNoGap);
    keep(contact[n], Contact::kClear);
    owner = m.classes.model_class(cls[n], cls[j]);
    s.v = v[n];
    s.v_l = v[j];
    s.a_l = (s.v_l - v_prev[j]) * inv_dt;
    s.g = g;
    s.v_limit = std::min(v_limit * speed_factor[n], max_speed[n]);
    s.dt = dt;
    s.has_leader = g != Road::kNoGap;
    keep(update[n], profile[owner.index()].update);
    return true;
  };
  Situation s;
  ClassId owner;
  // While the vehicles use the model of the first one (a lane of one model, the usual case),
  // their situations go to its batch through a tail kept open, without the batch's vectors
  // read again for each; from the first of another model on, each goes to its model's batch by
  // table look-up, with no branch on the model that a random order of classes would mispredict.
  if (k < end) {
    if (!prepare(k, s, owner)) return k;
    const ClassId first = owner;
    SituationBatch::Tail tail;
    tail.open(batch[first.index()], end - k);
    do {
      tail.push(ord[k], s);
      ++k;
    } while (k < end && prepare(k, s, owner) && owner == first);
    tail.close();
    if (k == end || owner == first) return k;  // all taken, or k takes the general path
    batch[owner.index()].push(ord[k], s);
    ++k;
  }
  for (; k < end; ++k) {
    if (!prepare(k, s, owner)) return k;
    batch[owner.index()].push(ord[k], s);
  }
  return k;
}

}  // namespace

void find_leaders(const SimModel& m, const StepContext& ctx, const LaneState& lanes, const SignalState& signals,
                  VehicleTable& veh, PlatoonData& platoons, Counters& counters, Scratch& scratch, Workers& workers) {
  const Road road{m, ctx, veh, lanes, signals};
  const bool with_platoons = m.cfg.platoons.enabled;
  // A stop sign's front vehicle standing at the line has made its stop, for all lanes before
  // any leader is sought (the all-way rule reads it of the foes, sim/right_of_way.cpp).
  for (const LaneId sl : m.stop_sign_lanes) {
    const std::size_t l = sl.index();
    if (!lanes.order[l].empty() && veh.v[lanes.order[l][0].index()] < 0.1) note_stop(road, veh, l, lanes.order[l][0]);
  }
  // The lanes in parts (one with platoon management: its state machine writes the platoons).
  const LaneParts one{1, {0, lanes.order.size()}};
  const LaneParts& cut = with_platoons ? one : scratch.lane_parts;
  const int parts = cut.count;
  auto part = [&](int p, std::size_t first, std::size_t end) {
    PartBuffers* own = p == 0 ? nullptr : &scratch.parts[static_cast<std::size_t>(p)];
    std::vector<SituationBatch>& batches = own ? own->batches : scratch.batches;
    if (own) {
      own->batches.resize(scratch.batches.size());
      own->collisions = 0;
      own->collision_events.clear();
    }
    for (auto& b : batches) b.clear();
    std::int64_t& collisions = own ? own->collisions : counters.collisions;
    std::vector<CollisionEvent>& events = own ? own->collision_events : counters.collision_events;
    for (const std::size_t l : occupied_in(lanes, first, end)) {
      const auto& order = lanes.order[l];
      const double v_limit = m.net.lanes[l].speed_limit;
      const bool yielding = lanes.yield_until[l] > ctx.step;
      // A plain lane (no obstacle, not merging, no wait point, nobody yielding, no platoons):
      // most vehicles behind the front one follow the vehicle ahead and nothing else, taken by
      // follow_plain.
      const bool plain = !with_platoons && !yielding && m.obstacles[l].empty() && !m.merging[l] && m.lane_wait[l] < 0.0;
      const bool diverging = m.net.lanes[l].out.size() > 1;
      for (std::size_t k = 0; k < order.size(); ++k) {
        if (plain && k > 0) {
          k = follow_plain(m, ctx, veh, batches, order, k, v_limit, diverging, m.lane_length[l]);
          if (k == order.size()) break;
        }
        const VehicleId i = order[k];
        const std::size_t n = i.index();
        Road::Ahead ahead = road.nearest_ahead(l, k);
        if (yielding) road.yield_to_merger(l, i, ahead);
        store_leader(m, ctx, veh, collisions, events, i, ahead);
        // only a lane's front vehicle meets a line; behind it none holds (a vehicle that was at
        // the front until another came in ahead must not find its old line when it is again)
        keep(veh.hold[n], k == 0 ? veh.x[n] + ahead.line : Road::kNoGap);
        if (with_platoons && veh.plat_id[n] >= 0) platoon_step(road, veh, platoons, i, ahead);
        // the lane's front vehicle slows down for a lower limit ahead (a turn) before it, and
        // approaches a minor movement cautiously (SUMO files); so does one behind it on a
        // junction lane before the wait point there
        double limit = v_limit;
        if (k == 0 || (m.cfg.minor_visibility && m.lane_wait[l] > veh.x[n])) {
          const double allowed = road.speed_ahead(i, LaneId(static_cast<int>(l)), m.net.lanes[l].length - veh.x[n]);
          limit = std::min(limit, allowed / veh.speed_factor[n]);
        }
        ClassId owner;
        const Situation s = situation_for(m, ctx, veh, platoons, i, ahead, limit, &owner);
        batches[owner.index()].push(i, s);
        keep(veh.update[n], m.profile[owner.index()].update);
      }
    }
  };
  for_lane_parts(workers, cut, part);
  scratch.batch_parts = parts;  // the situations of parts 1.. are merged by accelerate
  for (int p = 1; p < parts; ++p) {
    PartBuffers& own = scratch.parts[static_cast<std::size_t>(p)];
    counters.collisions += own.collisions;
    counters.collision_events.insert(counters.collision_events.end(), own.collision_events.begin(),
                                     own.collision_events.end());
  }
  // What right of way reads of the vehicles on the lanes in the next leaders phase: the gaps
  // of this one, from the first slot of a vehicle that has not left for good
  if (m.has_foes) {
    std::size_t& from = scratch.gone_below;
    while (from < veh.size() && !veh.active[from] && veh.gone(from)) ++from;
    std::copy(veh.gap.begin() + static_cast<std::ptrdiff_t>(from), veh.gap.end(),
              veh.gap_last.begin() + static_cast<std::ptrdiff_t>(from));
  }
  if (with_platoons) check_platoons(m, veh, platoons);
}

void accelerate(const SimModel& m, const StepContext& ctx, Scratch& scratch, VehicleTable& veh, Workers& workers) {
  const int parts = scratch.batch_parts;
  const std::size_t classes = scratch.batches.size();
  // The parts' situations after part 0's, in lane order, each copied by its own thread: the
  // batches as one serial pass would have filled them (part 0 wrote straight into them).
  auto own = [&](int p, std::size_t c) -> const SituationBatch& {
    return scratch.parts[static_cast<std::size_t>(p)].batches[c];
  };
  std::vector<std::size_t>& at = scratch.batch_rows;  // class c's part p from row(c, p), its end at row(c, parts)
  at.assign(classes * static_cast<std::size_t>(parts + 1), 0);
  const auto row = [&](std::size_t c, int p) -> std::size_t& {
    return at[c * static_cast<std::size_t>(parts + 1) + static_cast<std::size_t>(p)];
  };
  for (std::size_t c = 0; c < classes; ++c) {
    row(c, 1) = scratch.batches[c].size();
    for (int p = 1; p < parts; ++p) row(c, p + 1) = row(c, p) + own(p, c).size();
    scratch.batches[c].resize(row(c, parts));
  }
  if (parts > 1)
    workers.run([&](int p) {
      if (p == 0 || p >= parts) return;
      for (std::size_t c = 0; c < classes; ++c) scratch.batches[c].place(own(p, c), row(c, p));
    });
  // Every model over its vehicles at once (vectorized), straight into `a`; a stochastic
  // (speed-based) model gets each vehicle's draw of this step. Thread p takes the rows from its
  // part's first down to a multiple of 64: a row goes through the vector loop or its tail as in
  // one pass over the batch (accel_batch). Each notes its first non-finite acceleration.
  constexpr auto kNone = std::pair<std::size_t, std::size_t>{SIZE_MAX, SIZE_MAX};
  std::vector<std::pair<std::size_t, std::size_t>>& bad = scratch.batch_bad;  // per part: (class, row)
  bad.assign(static_cast<std::size_t>(parts), kNone);
  auto kernels = [&](int p) {
    if (p >= parts) return;
    for (std::size_t c = 0; c < classes; ++c) {
      SituationBatch& b = scratch.batches[c];
      const std::size_t first = p == 0 ? 0 : row(c, p) / 64 * 64;
      const std::size_t end = p + 1 == parts ? b.size() : row(c, p + 1) / 64 * 64;
      if (end <= first) continue;
      if (m.profile[c].update == Update::kSpeed)
        for (std::size_t k = first; k < end; ++k)
          b.xi[k] = step_draw(m.cfg.seed, static_cast<std::uint64_t>(veh.key[b.vehicle[k].index()]), ctx.step);
      // a ballistic model's acceleration bounded to stay safe; Krauss keeps its own safe speed
      const double bound = m.profile[c].update == Update::kBallistic ? m.profile[c].b_max : 0.0;
      double* a = veh.a.data();
      accel_batch(m.classes.all()[c].model, ctx.dt, b, first, end, a, bound);
      if (bad[static_cast<std::size_t>(p)] != kNone) continue;
      const VehicleId* vehicle = b.vehicle.data();
      for (std::size_t k = first; k < end; ++k)
        if (!std::isfinite(a[vehicle[k].index()])) {
          bad[static_cast<std::size_t>(p)] = {c, k};
          break;
        }
    }
  };
  if (parts > 1)
    workers.run(kernels);
  else
    kernels(0);
  // A NaN or infinite acceleration stops the run with the vehicle and its inputs: the first in
  // the batches' order.
  const auto [c, k] = *std::min_element(bad.begin(), bad.end());
  if (c == SIZE_MAX) return;
  const SituationBatch& b = scratch.batches[c];
  const std::size_t n = b.vehicle[k].index();
  throw InvariantViolation(fmt::format(
      "non-finite acceleration at step {} (t = {:.2f} s): vehicle {} (class {}, model of class {}) got a = {} "
      "from Situation{{v = {}, v_l = {}, g = {}, a_l = {}, v_limit = {}, has_leader = {}}}",
      ctx.step, ctx.t(), veh.key[n], m.classes[veh.cls[n]].name, m.classes.all()[c].name, veh.a[n], b.v[k], b.v_l[k],
      b.g[k], b.a_l[k], b.v_limit[k], b.g[k] != Road::kNoGap));
}

void store_leaders(const SimModel& m, const StepContext& ctx, const LaneState& lanes, const SignalState& signals,
                   VehicleTable& veh, Counters& counters) {
  const Road road{m, ctx, veh, lanes, signals};
  for (std::size_t l = 0; l < lanes.order.size(); ++l)
    for (std::size_t k = 0; k < lanes.order[l].size(); ++k) {
      Road::Ahead a = road.nearest_ahead(l, k);
      store_leader(m, ctx, veh, counters.collisions, counters.collision_events, lanes.order[l][k], a);
    }
  if (m.has_foes) veh.gap_last = veh.gap;
}

}  // namespace psim
