#include "sim/engine.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "sim/lane_parts.hpp"
#include "sim/phases.hpp"
#include "sim/situation.hpp"

namespace psim {

Engine::Engine(const Network& net, const ClassTable& classes, SimConfig cfg)
    : model_(net, classes, cfg), workers_(std::make_unique<Workers>(1)) {
  SimData& d = data_;
  d.ctx.dt = model_.cfg.dt;
  const std::size_t lanes = net.lanes.size();
  d.lanes.order.resize(lanes);
  d.lanes.yield_pos.assign(lanes, 0.0);
  d.lanes.yield_until.assign(lanes, 0);
  d.lanes.approach.resize(lanes);
  d.detectors.last_crossing_t.assign(net.detectors.size(), std::numeric_limits<double>::quiet_NaN());
  d.detectors.last_clear_t.assign(net.detectors.size(), -std::numeric_limits<double>::infinity());
  start_signals(model_, d.ctx, d.signals);
  d.scratch.batches.resize(classes.size());
  d.veh.info_ring = static_cast<std::size_t>(model_.info_steps + 1);
}

void Engine::set_threads(int threads, int part_vehicles) {
  if (threads < 1 || part_vehicles < 1)
    throw InputError(fmt::format("set_threads: threads ({}) and vehicles per part ({}) must each be at least 1",
                                 threads, part_vehicles));
  if (threads != workers_->size()) workers_ = std::make_unique<Workers>(threads);
  part_vehicles_ = part_vehicles;
  data_.scratch.lane_parts.next_cut = data_.ctx.step;  // cut for them at the next step
}

void Engine::set_renumbering(Step every, std::size_t from_vehicles) {
  if (every < 0) throw InputError(fmt::format("set_renumbering: {} steps; 0 (never) or more", every));
  renumber_every_ = model_.cfg.platoons.enabled ? 0 : every;
  renumber_from_ = from_vehicles;
}

void Engine::cut_lanes() {
  // Any cut gives the same results (sim/lane_parts.hpp), and a cut reads every lane: the lanes
  // are cut again every few steps, as their vehicles move on, and at once for other threads.
  constexpr Step kCutEvery = 10;
  Scratch& s = data_.scratch;
  if (data_.ctx.step < s.lane_parts.next_cut && s.lane_parts.count <= workers_->size()) return;
  split_lanes(data_.lanes, workers_->size(), part_vehicles_, in_network(), s.lane_parts);
  s.lane_parts.next_cut = data_.ctx.step + kCutEvery;
  const auto count = static_cast<std::size_t>(s.lane_parts.count);
  if (s.parts.size() < count) s.parts.resize(count);
}

RouteId Engine::add_route(Route route) {
  const Network& net = model_.net;
  for (LinkId l : route.links)
    if (!l.valid() || l.index() >= net.links.size() || net.link(l).internal)
      throw InputError(fmt::format("route '{}' names a link that does not exist or is inside a junction", route.id));
  RoutePlan plan = plan_route(net, route);
  return add_route(std::move(route), std::move(plan));
}

RouteId Engine::add_route(Route route, RoutePlan plan) { return model_.routes.add(std::move(route), std::move(plan)); }

void Engine::share_routes(const std::vector<Route>& routes, const std::vector<RoutePlan>& plans) {
  if (model_.routes.size() != 0) throw InputError("share_routes: the engine has routes already");
  if (routes.size() != plans.size()) throw InputError("share_routes: one plan per route");
  model_.routes.share(routes, plans);
}

VehicleId Engine::add_vehicle(ClassId cls, LaneId lane, double x, double v, RouteId route) {
  const Network& net = model_.net;
  if (!cls.valid() || cls.index() >= model_.classes.size()) throw InputError("add_vehicle: unknown class id");
  if (!lane.valid() || lane.index() >= net.lanes.size()) throw InputError("add_vehicle: unknown lane id");
  const Lane& l = net.lane(lane);
  if (!(x >= 0.0 && x <= l.length) || !(v >= 0.0) || !std::isfinite(v))
    throw InputError(fmt::format("vehicle at x = {} m, v = {} m/s does not fit lane '{}' of length {} m", x, v,
                                 l.id, l.length));
  if (route.valid() && (route.index() >= model_.routes.size() || model_.routes.route(route).links.front() != l.link))
    throw InputError(fmt::format("vehicle on lane '{}' is not on the first link of its route", l.id));
  return place_vehicle(model_, data_.ctx, data_.veh, data_.lanes, data_.platoons, cls, lane, x, v, route);
}

void Engine::set_signal_phase(SignalId s, int phase, double duration) {
  if (duration < 0.0 && s.valid() && s.index() < model_.net.signals.size() && phase >= 0 &&
      static_cast<std::size_t>(phase) < model_.net.signals[s.index()].phases.size())
    duration = model_.net.signals[s.index()].phases[static_cast<std::size_t>(phase)].min();
  switch_signal(model_, data_.ctx, data_.signals, s, phase, duration);
}

void Engine::schedule(const Departure& d) {
  const Network& net = model_.net;
  if (!d.cls.valid() || d.cls.index() >= model_.classes.size()) throw InputError("schedule: unknown class id");
  if (d.route.valid() ? d.route.index() >= model_.routes.size() : !d.lane.valid())
    throw InputError("schedule: a departure needs a known route or a lane");
  if (d.lane.valid() && (d.lane.index() >= net.lanes.size() ||
                         (d.route.valid() && net.lane(d.lane).link != model_.routes.route(d.route).links.front())))
    throw InputError("schedule: the departure lane is not on the first link of the route");
  if (d.step < data_.ctx.step) throw InputError("schedule: the departure step has passed");
  auto& pending = data_.queue.pending;
  auto it = std::upper_bound(pending.begin() + static_cast<std::ptrdiff_t>(data_.queue.next_pending), pending.end(),
                             d.step, [](Step s, const Departure& e) { return s < e.step; });
  pending.insert(it, d);
}

void Engine::run(Step n) {
  for (Step k = 0; k < n; ++k) step();
  check_final_state();
}

void Engine::check_final_state() {
  list_occupied(data_.lanes);
  cut_lanes();
  register_approaches(model_, data_.ctx, data_.signals, data_.veh, data_.lanes, data_.scratch, *workers_);
  store_leaders(model_, data_.ctx, data_.lanes, data_.signals, data_.veh, data_.counters);
}

bool Engine::uses_cooperative_model(VehicleId i) const { return cooperative_mode(data_.veh.plat_state[i.index()]); }

}  // namespace psim
