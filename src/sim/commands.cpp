// Commands given to vehicles between steps (docs/python.md, "Control"), with the meaning of
// SUMO's TraCI vehicle commands under its default speed and lane-change modes:
//   set_speed / slow_down   the speed is driven to a value (at once, or along a linear ramp)
//                           within the class's maximum acceleration and comfortable
//                           deceleration, and never faster than it can still stop its minimal
//                           gap behind what is ahead braking comfortably (a leader, a red line,
//                           a stop): the command replaces the car-following model, not the
//                           safety bound;
//   set_max_speed           a cap on the vehicle's desired speed, which the model then drives;
//   change_lane             the vehicle moves to a lane index of each link when it is safe, as a
//                           mandatory change, and keeps to it while the request holds;
//   remove_vehicle          it leaves the network now, without a trip record;
//   set_route, set_class    a new route from where it is, a new class (model, length, platoon);
//   platoon_leave / _join   it leaves its platoon and holds off joining, or may join again.
// Phase 5b (apply_speed_commands) runs after the kernels, on the commanded vehicles only.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "sim/engine.hpp"
#include "sim/phases.hpp"
#include "sim/platoon_steps.hpp"
#include "sim/road.hpp"

namespace psim {

namespace {

constexpr double kMaxCommandDuration = 86400.0;  // s

// Vehicle i exists and is in the network (on a lane or teleporting), else InputError.
void check_in_network(const SimData& d, VehicleId i, const char* what) {
  const VehicleTable& veh = d.veh;
  if (!i.valid() || i.index() >= veh.size())
    throw InputError(fmt::format("{}: no vehicle slot {}", what, i.value));
  if (veh.gone(i.index()))
    throw InputError(fmt::format("{}: vehicle slot {} is no longer in the network", what, i.value));
}

void check_speed(double v, const char* what) {
  if (!std::isfinite(v) || v < 0.0 || v > 1000.0)
    throw InputError(fmt::format("{}: speed {} m/s must be a number in [0, 1000]", what, v));
}

Step duration_steps(const StepContext& ctx, double duration, const char* what) {
  if (!std::isfinite(duration) || duration < 0.0 || duration > kMaxCommandDuration)
    throw InputError(fmt::format("{}: duration {} s must be in [0, {}]", what, duration, kMaxCommandDuration));
  return ctx.steps(duration);
}

void add_commanded(std::vector<VehicleId>& commanded, VehicleId i) {
  if (std::find(commanded.begin(), commanded.end(), i) == commanded.end()) commanded.push_back(i);
}

}  // namespace

void apply_speed_commands(const SimModel& m, const StepContext& ctx, VehicleTable& veh,
                          std::vector<VehicleId>& commanded) {
  std::size_t kept = 0;
  for (const VehicleId i : commanded) {
    const std::size_t n = i.index();
    if (std::isnan(veh.cmd_speed[n])) continue;  // released
    if (!veh.active[n]) {
      if (!veh.gone(n)) commanded[kept++] = i;  // teleporting: kept
      continue;
    }
    // the speed asked for at t + dt: the command, or the ramp's value then
    double target = veh.cmd_speed[n];
    const bool ramp = veh.cmd_end[n] >= 0;
    const Step next = ctx.step + 1;
    if (ramp && next < veh.cmd_end[n]) {
      const double f = static_cast<double>(next - veh.cmd_start[n]) /
                       static_cast<double>(veh.cmd_end[n] - veh.cmd_start[n]);
      target = veh.cmd_from[n] + (target - veh.cmd_from[n]) * f;
    }
    // never above the lane's limit for it, its own cap or its class's desired speed
    const ClassProfile& p = m.of(veh.cls[n]);
    const double limit = m.net.lane(veh.lane[n]).speed_limit * veh.speed_factor[n];
    target = std::min({target, limit, veh.max_speed[n], p.v_max});
    // within the class's acceleration and comfortable deceleration, and safe behind what is
    // ahead (both braking comfortably; a line or an obstacle stands)
    const double v = veh.v[n];
    double a = std::clamp((target - v) / ctx.dt, -p.b, p.a_max);
    if (veh.gap[n] < std::numeric_limits<double>::infinity()) {
      const VehicleId lead = veh.leader[n];
      const double v_l = lead.valid() ? veh.v[lead.index()] : 0.0;
      a = std::min(a, safe_accel(v, std::max(0.0, veh.gap[n] - p.g_min), v_l, p.b, p.b, ctx.dt));
    }
    veh.a[n] = a;
    if (ramp && next >= veh.cmd_end[n]) {  // the ramp is done: the model drives again
      veh.cmd_speed[n] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    commanded[kept++] = i;
  }
  commanded.resize(kept);
}

void Engine::set_speed(VehicleId i, double v) {
  check_in_network(data_, i, "set_speed");
  VehicleTable& veh = data_.veh;
  const std::size_t n = i.index();
  if (v < 0.0 && std::isfinite(v)) {  // SUMO's setSpeed(-1): the model drives again
    veh.cmd_speed[n] = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  check_speed(v, "set_speed");
  veh.cmd_speed[n] = v;
  veh.cmd_end[n] = -1;
  add_commanded(data_.commanded, i);
}

void Engine::slow_down(VehicleId i, double v, double duration) {
  check_in_network(data_, i, "slow_down");
  check_speed(v, "slow_down");
  VehicleTable& veh = data_.veh;
  const std::size_t n = i.index();
  const Step now = data_.ctx.step;
  veh.cmd_speed[n] = v;
  veh.cmd_from[n] = veh.v[n];
  veh.cmd_start[n] = now;
  veh.cmd_end[n] = now + std::max<Step>(1, duration_steps(data_.ctx, duration, "slow_down"));
  add_commanded(data_.commanded, i);
}

void Engine::set_max_speed(VehicleId i, double v) {
  check_in_network(data_, i, "set_max_speed");
  // a desired speed of 0 is no model's input: a vehicle is stopped by set_speed(i, 0)
  if (!std::isfinite(v) || v < 0.1 || v > 1000.0)
    throw InputError(fmt::format("set_max_speed: speed {} m/s must be a number in [0.1, 1000]; set_speed(0) stops a vehicle", v));
  data_.veh.max_speed[i.index()] = v;
}

void Engine::change_lane(VehicleId i, int lane_index, double duration) {
  check_in_network(data_, i, "change_lane");
  if (!model_.cfg.lane_change.enabled)
    throw InputError("change_lane: this scenario has lane changes off (docs/scenarios.md)");
  if (lane_index < 0 || lane_index > 19)
    throw InputError(fmt::format("change_lane: lane index {} must be in [0, 19]", lane_index));
  VehicleTable& veh = data_.veh;
  const std::size_t n = i.index();
  veh.lc_want[n] = lane_index;
  veh.lc_want_until[n] = data_.ctx.step + duration_steps(data_.ctx, duration, "change_lane");
  veh.next_lane_change_check[n] = std::min(veh.next_lane_change_check[n], data_.ctx.step);
}

void Engine::remove_vehicle(VehicleId i) {
  check_in_network(data_, i, "remove_vehicle");
  SimData& d = data_;
  VehicleTable& veh = d.veh;
  const std::size_t n = i.index();
  if (model_.cfg.platoons.enabled) leave_platoon(d.ctx, veh, d.platoons, i, "removed");
  if (veh.active[n]) {
    auto& order = d.lanes.order[veh.lane[n].index()];
    order.erase(std::find(order.begin(), order.end(), i));
  } else {  // teleporting
    auto& tp = d.teleports.under_way;
    tp.erase(std::remove_if(tp.begin(), tp.end(), [&](const Teleport& t) { return t.vehicle == i; }), tp.end());
  }
  veh.active[n] = 0;
  veh.removed[n] = 1;
  veh.v[n] = 0.0;
  veh.cmd_speed[n] = std::numeric_limits<double>::quiet_NaN();
  auto drop = [&](std::vector<VehicleId>& list) { list.erase(std::remove(list.begin(), list.end(), i), list.end()); };
  drop(d.stopping);
  drop(d.commanded);
  d.removed.push_back(i);
}

void Engine::set_route(VehicleId i, RouteId r) {
  check_in_network(data_, i, "set_route");
  VehicleTable& veh = data_.veh;
  const std::size_t n = i.index();
  if (!r.valid() || r.index() >= model_.routes.size()) throw InputError(fmt::format("set_route: no route {}", r.value));
  if (!veh.active[n]) throw InputError(fmt::format("set_route: vehicle slot {} is teleporting", i.value));
  const Lane& lane = model_.net.lane(veh.lane[n]);
  const Link& link = model_.net.link(lane.link);
  const Route& route = model_.routes.route(r);
  if (link.internal)
    throw InputError(fmt::format("set_route: vehicle slot {} is inside junction '{}'; a route starts on a link",
                                 i.value, link.id));
  if (route.links.front() != lane.link)
    throw InputError(fmt::format("set_route: route '{}' starts on '{}', not on '{}' where the vehicle is", route.id,
                                 model_.net.link(route.links.front()).id, link.id));
  if (veh.next_stop[n] >= 0) throw InputError(fmt::format("set_route: vehicle slot {} has stops ahead", i.value));
  veh.route[n] = r;
  veh.route_pos[n] = 0;
  settle_on_lane(model_, veh, i);
  veh.next_lane_change_check[n] = std::min(veh.next_lane_change_check[n], data_.ctx.step);
}

void Engine::set_class(VehicleId i, ClassId c) {
  check_in_network(data_, i, "set_class");
  if (!c.valid() || c.index() >= model_.classes.size()) throw InputError(fmt::format("set_class: no class {}", c.value));
  SimData& d = data_;
  VehicleTable& veh = d.veh;
  const std::size_t n = i.index();
  if (!veh.active[n]) throw InputError(fmt::format("set_class: vehicle slot {} is teleporting", i.value));
  // a longer body needs that much room to the vehicle behind on its lane
  const double grow = model_.classes[c].length - veh.length[n];
  const auto& order = d.lanes.order[veh.lane[n].index()];
  const auto it = std::find(order.begin(), order.end(), i);
  if (grow > 0.0 && it + 1 != order.end() && veh.gap[(it + 1)->index()] < grow)
    throw InputError(fmt::format("set_class: no room behind vehicle slot {} for a body {} m longer", i.value, grow));
  if (model_.cfg.platoons.enabled) leave_platoon(d.ctx, veh, d.platoons, i, "class");
  veh.cls[n] = c;
  veh.length[n] = model_.classes[c].length;
  if (model_.cfg.platoons.enabled && model_.classes[c].cooperative) lead_own_platoon(model_, d.ctx, veh, d.platoons, i);
}

void Engine::platoon_leave(VehicleId i, double hold) {
  check_in_network(data_, i, "platoon_leave");
  const std::size_t n = i.index();
  if (!model_.cfg.platoons.enabled || data_.veh.plat_id[n] < 0)
    throw InputError(fmt::format("platoon_leave: vehicle slot {} is in no platoon (platoon management is {}; "
                                 "only cooperative classes form platoons)",
                                 i.value, model_.cfg.platoons.enabled ? "on" : "off"));
  const Step until = data_.ctx.step + duration_steps(data_.ctx, hold, "platoon_leave");
  split_off(data_.ctx, data_.veh, data_.platoons, i, "command");
  data_.veh.plat_hold[n] = until;
}

void Engine::platoon_join(VehicleId i) {
  check_in_network(data_, i, "platoon_join");
  if (!model_.cfg.platoons.enabled || data_.veh.plat_id[i.index()] < 0)
    throw InputError(fmt::format("platoon_join: vehicle slot {} cannot be in a platoon", i.value));
  data_.veh.plat_hold[i.index()] = data_.ctx.step;
}

}  // namespace psim
