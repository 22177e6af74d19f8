// Phase 8, lane ends: the front vehicles of each lane that passed its end move on along the
// connection their route takes, or leave the network at the end of their route.
//
// On one part of the lanes, lanes are handled one by one; a vehicle moved onto a later lane is
// not moved twice because it enters behind that lane's vehicles and its position is lane-local.
// On several parts (threads; docs/engine.md, "Threads"), each part first takes the passed
// vehicles off its own lanes and moves them along their routes, writing only their columns;
// then each part puts the vehicles that came onto its lanes in place, in the order one part
// would have: the parts' moves in part order, which is lane order. A vehicle enters behind
// every vehicle that passed the end of its new lane, so taking those off before or after
// makes no difference. Detector crossings on the lanes entered are recorded after the moves,
// in the same order. Platoon management keeps to one part (its crossings share the platoons).
//
// Each moved vehicle's connection at the end of its new lane is looked up after all have
// moved (nothing in between reads it), in one loop whose route-plan look-ups, cache misses
// each, overlap.
#include <exception>
#include <fmt/format.h>

#include "core/diag.hpp"
#include "sim/lane_parts.hpp"
#include "sim/phases.hpp"
#include "sim/platoon_steps.hpp"
#include "sim/road.hpp"

namespace psim {

namespace {

// Where a vehicle past its lane's end got to along its route (its columns are written).
enum class Walk { kMoved, kArrived };

// Moves i, past the end of lane l, along its route; `cross(lane, from, x, v)` for each lane it
// enters (detector crossings), `platoon(c)` for each connection it takes.
template <class Cross, class Platoon>
Walk walk(const SimModel& m, VehicleTable& veh, VehicleId i, std::size_t l, double dt, std::int64_t& overshoots,
          Cross&& cross, Platoon&& platoon) {
  const std::size_t n = i.index();
  LaneId lane(static_cast<int>(l));
  double x = veh.x[n];
  double from = veh.x_prev[n];  // start of this step's move, in the current lane's coordinates
  while (x > m.net.lane(lane).length) {
    const double len = m.net.lane(lane).length;
    bool leaves = false;
    const ConnectionId cid = next_connection(m, veh, i, lane, veh.route_pos[n], &leaves);
    if (leaves) {
      veh.arrive_lane[n] = lane;
      veh.arrive_pos[n] = m.net.lane(lane).length;
      veh.arrive_speed[n] = veh.v[n];
      veh.active[n] = 0;
      return Walk::kArrived;
    }
    if (!cid.valid()) {
      // The lane ends for this route: the vehicle stops at its end. A short overshoot (a
      // lane change close to the end) is held at the end and counted; a long one is a bug.
      // Short: 0.5 m, plus what emergency braking moves within one step (b_max dt^2,
      // which matters at SUMO's 1 s steps).
      constexpr double kRounding = 1e-6;  // m
      const double overshoot = 0.5 + m.profile[veh.cls[n].index()].b_max * dt * dt;
      if (x - len > overshoot)
        throw InvariantViolation(
            fmt::format("vehicle {} drove {:.6f} m past the end of lane '{}', which does not continue on its route",
                        veh.key[n], x - len, m.net.lane(lane).id));
      if (x - len > kRounding) {
        ++overshoots;
        veh.v[n] = 0.0;
      }
      veh.distance[n] -= x - len;
      x = len;
      break;
    }
    const Connection& c = m.net.connection(cid);
    platoon(c);
    x -= len;
    from -= len;
    lane = c.next();
    if (!m.junction_lane[lane.index()] && veh.route[n].valid()) ++veh.route_pos[n];
    // detectors on the lanes entered this step
    if (!m.detectors[lane.index()].empty()) cross(lane, from, x, veh.v[n]);
  }
  veh.x[n] = x;
  veh.lane[n] = lane;
  return Walk::kMoved;
}

// f(l, i) for each vehicle i past the end of a lane l of [first, end), front first, taken off
// the lane (into `passed`) before any of that lane's is handed over.
template <class F>
void each_passed(const SimModel& m, const VehicleTable& veh, LaneState& lanes, std::size_t first, std::size_t end,
                 std::vector<VehicleId>& passed, F&& f) {
  for (const std::size_t l : occupied_in(lanes, first, end)) {
    auto& order = lanes.order[l];
    std::size_t k = 0;
    while (k < order.size() && veh.x[order[k].index()] > m.lane_length[l]) ++k;
    if (k == 0) continue;
    passed.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k));
    order.erase(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k));
    for (const VehicleId i : passed) f(l, i);
  }
}

void arrive(const StepContext& ctx, VehicleTable& veh, VehicleId i, std::vector<VehicleId>& arrivals) {
  veh.arrive_step[i.index()] = ctx.step + 1;
  arrivals.push_back(i);
}

}  // namespace

void cross_lane_ends(const SimModel& m, const StepContext& ctx, VehicleTable& veh, LaneState& lanes,
                     PlatoonData& platoons, DetectorLog& detectors, std::vector<VehicleId>& arrivals,
                     Counters& counters, Scratch& scratch, Workers& workers) {
  const double dt = ctx.dt;
  const LaneParts& cut = scratch.lane_parts;
  const int parts = m.cfg.platoons.enabled ? 1 : cut.count;
  if (parts == 1) {
    PartBuffers& own = scratch.parts[0];
    own.settling.clear();
    each_passed(m, veh, lanes, 0, lanes.order.size(), own.passed, [&](std::size_t l, VehicleId i) {
      auto cross = [&](LaneId lane, double from, double x, double v) {
        record_crossings(m, ctx, veh, i, lane, from, x, veh.v_prev[i.index()], veh.a[i.index()], v, detectors);
      };
      auto platoon = [&](const Connection& c) {
        if (m.cfg.platoons.enabled && c.stop) platoon_crossing(m, ctx, veh, platoons, i, c);
      };
      if (walk(m, veh, i, l, dt, counters.wall_overshoots, cross, platoon) == Walk::kArrived) {
        arrive(ctx, veh, i, arrivals);
        return;
      }
      insert_sorted(lanes, veh, veh.lane[i.index()], i);
      own.settling.push_back(i);
    });
    for (const VehicleId i : own.settling) settle_on_lane(m, veh, i);
    return;
  }

  // Each part moves the passed vehicles of its own lanes (their columns only).
  workers.run([&](int p) {
    if (p >= parts) return;
    PartBuffers& own = scratch.parts[static_cast<std::size_t>(p)];
    own.moved.clear();
    own.arrived.clear();
    own.crossings.clear();
    own.wall_overshoots = 0;
    own.error = nullptr;
    try {
      const auto part = static_cast<std::size_t>(p);
      each_passed(m, veh, lanes, cut.bounds[part], cut.bounds[part + 1], own.passed, [&](std::size_t l, VehicleId i) {
        auto cross = [&](LaneId lane, double from, double x, double v) {
          own.crossings.push_back({i, lane, from, x, veh.v_prev[i.index()], veh.a[i.index()], v});
        };
        auto no_platoon = [](const Connection&) {};
        if (walk(m, veh, i, l, dt, own.wall_overshoots, cross, no_platoon) == Walk::kArrived)
          own.arrived.push_back(i);
        else
          own.moved.push_back(i);
      });
    } catch (...) {
      // kept for after the merge of what it did before, as one part would have stopped there
      own.error = std::current_exception();
    }
  });
  // The parts that come before the first that failed, and that one's moves up to the failure.
  int merged = parts;
  for (int p = 0; p < parts; ++p)
    if (scratch.parts[static_cast<std::size_t>(p)].error) {
      merged = p + 1;
      break;
    }
  // Each part puts the vehicles that came onto its lanes in place, in part order.
  workers.run([&](int q) {
    if (q >= parts) return;
    const std::size_t first = cut.bounds[static_cast<std::size_t>(q)];
    const std::size_t end = cut.bounds[static_cast<std::size_t>(q) + 1];
    std::vector<VehicleId>& settling = scratch.parts[static_cast<std::size_t>(q)].settling;
    settling.clear();
    for (int p = 0; p < merged; ++p)
      for (const VehicleId i : scratch.parts[static_cast<std::size_t>(p)].moved) {
        const LaneId lane = veh.lane[i.index()];
        if (lane.index() < first || lane.index() >= end) continue;
        insert_sorted(lanes, veh, lane, i);
        settling.push_back(i);
      }
    for (const VehicleId i : settling) settle_on_lane(m, veh, i);
  });
  for (int p = 0; p < merged; ++p) {
    PartBuffers& own = scratch.parts[static_cast<std::size_t>(p)];
    for (const PendingCrossing& c : own.crossings)
      record_crossings(m, ctx, veh, c.vehicle, c.lane, c.from, c.to, c.v0, c.a, c.v1, detectors);
    for (const VehicleId i : own.arrived) arrive(ctx, veh, i, arrivals);
    counters.wall_overshoots += own.wall_overshoots;
    if (own.error) std::rethrow_exception(own.error);
  }
}

}  // namespace psim
