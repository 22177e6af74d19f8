// Teleports (SUMO's --time-to-teleport, for SUMO files): a vehicle that has stood for
// gridlock_time leaves its lane and moves on along its route, out of the traffic, at each
// link's speed limit. It re-enters, standing, at the start of the first link ahead with room
// on a lane that continues on its route, or arrives when its route is done.
#include <algorithm>

#include "sim/phases.hpp"
#include "sim/platoon_steps.hpp"
#include "sim/road.hpp"

namespace psim {

namespace {

// Steps to drive `link` at its speed limit (at least one).
Step drive_steps(const Network& net, LinkId link, double dt) {
  const Lane& lane = net.lane(net.link(link).lanes.front());
  return std::max<Step>(1, static_cast<Step>(net.link_length(link) / lane.speed_limit / dt));
}

}  // namespace

void start_teleports(const SimModel& m, const StepContext& ctx, TeleportData& tp, VehicleTable& veh, LaneState& lanes,
                     PlatoonData& platoons, Counters& counters) {
  for (const VehicleId i : tp.due) {
    const std::size_t n = i.index();
    counters.teleport_events.push_back({ctx.step, ctx.t(), i, veh.leader[n], veh.lane[n], veh.x[n], veh.gap[n],
                                        m.cfg.gridlock_time});  // it stood that long (trip_clock.cpp)
    if (m.cfg.platoons.enabled) leave_platoon(ctx, veh, platoons, i, "teleport");
    auto& order = lanes.order[veh.lane[n].index()];
    order.erase(std::find(order.begin(), order.end(), i));
    veh.active[n] = 0;  // off the lanes until it re-enters
    veh.v[n] = 0.0;
    ++counters.teleports;
    // the next link of its route (on a junction lane, route_pos already names it); a vehicle
    // without a route leaves at the end of its lane
    const bool internal = m.junction_lane[veh.lane[n].index()] != 0;
    const std::int32_t pos = veh.route_pos[n] + (internal ? 0 : 1);
    const bool routed = veh.route[n].valid();
    const Route* route = routed ? &m.routes.route(veh.route[n]) : nullptr;
    const Step next = routed && static_cast<std::size_t>(pos) < route->links.size()
                          ? ctx.step + drive_steps(m.net, route->links[static_cast<std::size_t>(pos)], ctx.dt)
                          : ctx.step;
    tp.under_way.push_back({i, pos, next});
  }
  tp.due.clear();
}

void continue_teleports(const SimModel& m, const StepContext& ctx, TeleportData& tp, VehicleTable& veh,
                        LaneState& lanes, PlatoonData& platoons, std::vector<VehicleId>& arrivals) {
  std::size_t kept = 0;
  for (Teleport t : tp.under_way) {
    const std::size_t n = t.vehicle.index();
    const RouteId r = veh.route[n];
    if (!r.valid()) {
      veh.arrive_lane[n] = veh.lane[n];
      veh.arrive_pos[n] = m.net.lane(veh.lane[n]).length;
      veh.arrive_speed[n] = 0.0;
      veh.arrive_step[n] = ctx.step;
      arrivals.push_back(t.vehicle);
      continue;
    }
    const Route& route = m.routes.route(r);
    if (static_cast<std::size_t>(t.pos) >= route.links.size()) {
      // the route is done: it arrives at the end of its last link
      const Link& last = m.net.link(route.links.back());
      veh.arrive_lane[n] = last.lanes.front();
      veh.arrive_pos[n] = m.net.lane(last.lanes.front()).length;
      veh.arrive_speed[n] = 0.0;
      veh.arrive_step[n] = ctx.step;
      arrivals.push_back(t.vehicle);
      continue;
    }
    // room at the start of a lane of this link that continues on the route: its minimal gap
    // ahead, and the vehicle behind (on a way into the lane) keeps its secure gap
    const Link& link = m.net.link(route.links[static_cast<std::size_t>(t.pos)]);
    const auto plan = m.routes.plan(r).at(static_cast<std::size_t>(t.pos));
    LaneId best;
    double best_run = 0.0;
    for (std::size_t q = 0; q < link.lanes.size(); ++q) {
      const LaneId l = link.lanes[q];
      const double x = std::min(veh.length[n], m.net.lane(l).length);
      const bool room = entry_speed(m, veh, lanes, veh.cls[n], l, x, 0.0, false, false) >= 0.0;
      if (room && plan[q].run > best_run) best = l, best_run = plan[q].run;
    }
    if (best.valid()) {
      veh.lane[n] = best;
      veh.x[n] = veh.x_prev[n] = std::min(veh.length[n], m.net.lane(best).length);
      veh.route_pos[n] = t.pos;
      veh.active[n] = 1;
      settle_on_lane(m, veh, t.vehicle);
      insert_sorted(lanes, veh, best, t.vehicle);
      lead_own_platoon(m, ctx, veh, platoons, t.vehicle);  // its old platoon went on without it
      continue;
    }
    // no room: once the time to drive this link has passed, it tries the next one
    if (ctx.step >= t.next_link) {
      ++t.pos;
      if (static_cast<std::size_t>(t.pos) < route.links.size())
        t.next_link = ctx.step + drive_steps(m.net, route.links[static_cast<std::size_t>(t.pos)], ctx.dt);
    }
    tp.under_way[kept++] = t;
  }
  tp.under_way.resize(kept);
}

}  // namespace psim
