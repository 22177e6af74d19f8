// Phase 8, lane ends: the front vehicles of each lane that passed its end move on along the
// connection their route takes, or leave the network at the end of their route. Lanes are
// handled one by one; a vehicle moved onto a later lane is not moved twice because it enters
// behind that lane's vehicles and its position is lane-local. Each moved vehicle's connection
// at the end of its new lane is looked up after all have moved (nothing in between reads it),
// in one loop whose route-plan look-ups, cache misses each, overlap.
#include <fmt/format.h>

#include "core/diag.hpp"
#include "sim/phases.hpp"
#include "sim/platoon_steps.hpp"
#include "sim/road.hpp"

namespace psim {

void cross_lane_ends(const SimModel& m, const StepContext& ctx, VehicleTable& veh, LaneState& lanes,
                     PlatoonData& platoons, DetectorLog& detectors, std::vector<VehicleId>& arrivals,
                     Counters& counters, Scratch& scratch) {
  const double dt = ctx.dt;
  auto& moving = scratch.moving;
  auto& settling = scratch.settling;
  settling.clear();
  for (std::size_t l = 0; l < lanes.order.size(); ++l) {
    auto& order = lanes.order[l];
    std::size_t passed = 0;
    while (passed < order.size() && veh.x[order[passed].index()] > m.lane_length[l]) ++passed;
    if (passed == 0) continue;
    moving.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(passed));
    order.erase(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(passed));
    for (const VehicleId i : moving) {
      const std::size_t n = i.index();
      LaneId lane(static_cast<int>(l));
      double x = veh.x[n];
      double from = veh.x_prev[n];  // start of this step's move, in the current lane's coordinates
      bool left = false;
      while (x > m.net.lane(lane).length) {
        const double len = m.net.lane(lane).length;
        bool leaves = false;
        const ConnectionId cid = next_connection(m, veh, i, lane, veh.route_pos[n], &leaves);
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
          const double overshoot = 0.5 + m.profile[veh.cls[n].index()].b_max * dt * dt;
          if (x - len > overshoot)
            throw InvariantViolation(
                fmt::format("vehicle {} drove {:.6f} m past the end of lane '{}', which does not continue on its route",
                            veh.key[n], x - len, m.net.lane(lane).id));
          if (x - len > kRounding) {
            ++counters.wall_overshoots;
            veh.v[n] = 0.0;
          }
          veh.distance[n] -= x - len;
          x = len;
          break;
        }
        const Connection& c = m.net.connection(cid);
        if (m.cfg.platoons.enabled && c.stop) platoon_crossing(m, ctx, veh, platoons, i, c);
        x -= len;
        from -= len;
        lane = c.next();
        if (!m.junction_lane[lane.index()] && veh.route[n].valid()) ++veh.route_pos[n];
        // detectors on the lanes entered this step
        if (!m.detectors[lane.index()].empty())
          record_crossings(m, ctx, veh, i, lane, from, x, veh.v_prev[n], veh.a[n], detectors);
      }
      if (left) {
        veh.arrive_lane[n] = lane;
        veh.arrive_pos[n] = m.net.lane(lane).length;
        veh.arrive_speed[n] = veh.v[n];
        veh.active[n] = 0;
        veh.arrive_step[n] = ctx.step + 1;
        arrivals.push_back(i);
        continue;
      }
      veh.x[n] = x;
      veh.lane[n] = lane;
      insert_sorted(lanes, veh, lane, i);
      settling.push_back(i);
    }
  }
  for (const VehicleId i : settling) settle_on_lane(m, veh, i);
}

}  // namespace psim
