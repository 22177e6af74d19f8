// Teleports (SUMO's --time-to-teleport, for SUMO files; issue 6): a vehicle that has stood
// for gridlock_time leaves its lane and moves on along its route, out of the traffic, at
// each link's speed limit. It re-enters, standing, at the start of the first link ahead
// with room on a lane that continues on its route, or arrives when its route is done.
#include <algorithm>

#include "sim/world.hpp"

namespace psim {

namespace {

// Steps to drive `link` at its speed limit (at least one).
Step drive_steps(const Network& net, LinkId link, double dt) {
  const Lane& lane = net.lane(net.link(link).lanes.front());
  return std::max<Step>(1, static_cast<Step>(net.link_length(link) / lane.speed_limit / dt));
}

}  // namespace

void World::start_teleports() {
  for (const VehicleId i : teleport_due_) {
    const std::size_t n = i.index();
    auto& order = lane_order_[veh_.lane[n].index()];
    order.erase(std::find(order.begin(), order.end(), i));
    veh_.active[n] = 0;  // off the lanes until it re-enters
    veh_.v[n] = 0.0;
    ++teleports_;
    // the next link of its route (on a junction lane, route_pos already names it)
    const bool internal = net_.link(net_.lane(veh_.lane[n]).link).internal;
    const std::int32_t pos = veh_.route_pos[n] + (internal ? 0 : 1);
    const Route& route = routes_[veh_.route[n].index()];
    const Step next = static_cast<std::size_t>(pos) < route.links.size()
                          ? ctx_.step + drive_steps(net_, route.links[static_cast<std::size_t>(pos)], ctx_.dt)
                          : ctx_.step;
    teleporting_.push_back({i, pos, next});
  }
  teleport_due_.clear();
}

void World::continue_teleports() {
  std::size_t kept = 0;
  for (Teleport tp : teleporting_) {
    const std::size_t n = tp.vehicle.index();
    const RouteId r = veh_.route[n];
    const Route& route = routes_[r.index()];
    if (static_cast<std::size_t>(tp.pos) >= route.links.size()) {
      // the route is done: it arrives at the end of its last link
      const Link& last = net_.link(route.links.back());
      veh_.arrive_lane[n] = last.lanes.front();
      veh_.arrive_pos[n] = net_.lane(last.lanes.front()).length;
      veh_.arrive_speed[n] = 0.0;
      veh_.arrive_step[n] = ctx_.step;
      arrivals_.push_back(tp.vehicle);
      continue;
    }
    // room at the start of a lane of this link that continues on the route
    const Link& link = net_.link(route.links[static_cast<std::size_t>(tp.pos)]);
    const auto& plan = plans_[r.index()].at[static_cast<std::size_t>(tp.pos)];
    const double g_min = class_g_min_[veh_.cls[n].index()];
    LaneId best;
    double best_run = 0.0;
    for (std::size_t q = 0; q < link.lanes.size(); ++q) {
      const LaneId l = link.lanes[q];
      const double x = std::min(veh_.length[n], net_.lane(l).length);
      const auto& order = lane_order_[l.index()];
      const bool room = order.empty() || veh_.x[order.back().index()] - veh_.length[order.back().index()] >= x + g_min;
      if (room && plan[q].run > best_run) best = l, best_run = plan[q].run;
    }
    if (best.valid()) {
      veh_.lane[n] = best;
      veh_.x[n] = veh_.x_prev[n] = std::min(veh_.length[n], net_.lane(best).length);
      veh_.route_pos[n] = tp.pos;
      veh_.active[n] = 1;
      update_wall(tp.vehicle);
      insert_sorted(best, tp.vehicle);
      continue;
    }
    // no room: once the time to drive this link has passed, it tries the next one
    if (ctx_.step >= tp.next_link) {
      ++tp.pos;
      if (static_cast<std::size_t>(tp.pos) < route.links.size())
        tp.next_link = ctx_.step + drive_steps(net_, route.links[static_cast<std::size_t>(tp.pos)], ctx_.dt);
    }
    teleporting_[kept++] = tp;
  }
  teleporting_.resize(kept);
}

}  // namespace psim
