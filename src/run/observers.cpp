#include "run/observers.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace psim {

void TripObserver::finish(const Engine& e, RunResult& r) {
  const VehicleTable& vt = e.vehicles();
  const Network& net = e.network();
  const double dt = e.context().dt;
  auto seconds = [&](Step s) { return std::round(static_cast<double>(s) * dt * 1e6) / 1e6; };
  // the arrived vehicles by trip number (each arrives once), then their records in that order
  std::vector<VehicleId> arrived(e.arrivals().begin(), e.arrivals().end());
  std::sort(arrived.begin(), arrived.end(),
            [&](VehicleId a, VehicleId b) { return vt.trip[a.index()] < vt.trip[b.index()]; });
  r.trips.reserve(r.trips.size() + arrived.size());
  for (const VehicleId i : arrived) {
    const std::size_t n = i.index();
    const ScenarioVehicle& v = demand_[vt.trip[n]];
    TripRecord t;
    t.trip = vt.trip[n];
    t.name = v.id;
    t.cls = e.classes()[vt.cls[n]].name;
    t.origin = v.origin;
    t.destination = v.destination;
    t.route = e.routes()[vt.route[n].index()].id;
    t.depart_planned = seconds(vt.planned_depart[n]);
    t.depart = seconds(vt.depart_step[n]);
    t.arrival = seconds(vt.arrive_step[n]);
    t.travel_time = t.arrival - t.depart;
    t.route_length = vt.distance[n];
    t.time_loss = vt.time_loss[n];
    t.waiting = vt.waiting[n];
    t.stops = vt.stops[n];
    t.depart_lane = net.lane(vt.depart_lane[n]).id;
    t.arrival_lane = net.lane(vt.arrive_lane[n]).id;
    t.depart_pos = vt.depart_pos[n];
    t.depart_speed = vt.depart_speed[n];
    t.arrival_pos = vt.arrive_pos[n];
    t.arrival_speed = vt.arrive_speed[n];
    t.equipped = demand_.equipped(t.trip);
    t.speed_factor = vt.speed_factor[n];
    t.stop_time = vt.stop_time[n];
    r.trips.push_back(std::move(t));
  }
  // the collisions, their vehicles by input id (the trip number for generated trips)
  auto name = [&](VehicleId i) {
    if (!i.valid()) return std::string();
    const std::int32_t trip = vt.trip[i.index()];
    return trip < 0 ? std::to_string(vt.key[i.index()]) : demand_.name(trip);
  };
  for (const CollisionEvent& c : e.collision_events())
    r.collision_records.push_back({c.t, name(c.vehicle), name(c.leader), net.lane(c.lane).id,
                                   c.leader_lane.valid() ? net.lane(c.leader_lane).id : std::string(), c.gap, c.v,
                                   c.v_leader, c.cause});
  for (const TeleportEvent& t : e.teleport_events())
    r.teleport_records.push_back({t.t, name(t.vehicle), name(t.leader), net.lane(t.lane).id, t.pos, t.gap, t.waited});
}

void CountObserver::after_step(const Engine& e) { peak_ = std::max(peak_, e.in_network()); }

void CountObserver::finish(const Engine& e, RunResult& r) {
  const Network& net = e.network();
  r.inserted = e.inserted();
  r.arrived = e.arrived();
  r.in_network = e.in_network();
  r.removed = e.removed();
  r.waiting = e.waiting();
  r.not_yet_due = e.not_yet_due();
  const Counters& c = e.counters();
  r.delayed_insertions = c.delayed_insertions;
  r.lane_changes = c.lane_changes;
  r.wall_overshoots = c.wall_overshoots;
  r.collisions = c.collisions;
  r.teleports = c.teleports;
  r.vehicle_updates = c.vehicle_updates;
  r.steps = e.context().step;
  r.sim_time = e.time();
  r.peak_vehicles = peak_;
  r.crossings = e.crossings();
  const VehicleTable& vt = e.vehicles();
  for (Crossing& c : r.crossings) c.vehicle = VehicleId(vt.key[c.vehicle.index()]);  // (by key in the outputs)
  for (const Node& nd : net.nodes) r.node_ids.push_back(nd.id);
  for (const Detector& d : net.detectors) r.detector_ids.push_back(d.id);
  // vehicles that entered each link: every link of the route up to the current one; and per class
  std::vector<std::int64_t> entered(net.links.size(), 0), per_class(e.classes().size(), 0);
  for (std::size_t n = 0; n < vt.size(); ++n) {
    ++per_class[vt.cls[n].index()];
    if (!vt.route[n].valid()) continue;
    const Route& rt = e.routes()[vt.route[n].index()];
    for (std::int32_t p = 0; p <= vt.route_pos[n]; ++p) ++entered[rt.links[static_cast<std::size_t>(p)].index()];
  }
  for (std::size_t k = 0; k < net.links.size(); ++k)
    if (!net.links[k].internal) r.link_counts.emplace_back(net.links[k].id, entered[k]);
  for (std::size_t k = 0; k < per_class.size(); ++k)
    r.class_counts.emplace_back(e.classes().all()[k].name, per_class[k]);
}

void TimeSpaceObserver::before_step(const Engine& e) {
  const Step s = e.context().step;
  if (s < path_.begin || s > path_.end || (s - path_.begin) % path_.every != 0) return;
  const VehicleTable& vt = e.vehicles();
  for (std::size_t key = 0; key < vt.size(); ++key) {  // (in key order: the same whatever renumbers the slots)
    const std::size_t n = vt.slot_of_key[key].index();
    if (!vt.active[n]) continue;
    const double off = path_.lane_offset[vt.lane[n].index()];
    if (std::isnan(off)) continue;
    points_.push_back({e.time(), vt.trip[n], e.classes()[vt.cls[n]].name, off + vt.x[n], vt.v[n]});
  }
  for (const TimeSpacePath::StopLine& sl : path_.stop_lines) {
    const Connection& c = e.network().connection(sl.conn);
    signals_.push_back({e.time(), sl.node, sl.pos,
                        e.network().signals[c.stop->signal.index()].state_at(e.time(), c.stop->link_index)});
  }
}

void TimeSpaceObserver::finish(const Engine&, RunResult& r) {
  r.trajectories = std::move(points_);
  r.signals = std::move(signals_);
}

PlatoonObserver::PlatoonObserver(const Engine& e) : every_(std::max<Step>(1, e.context().steps(1.0))) {}

void PlatoonObserver::after_step(const Engine& e) {
  if (e.context().step % every_ != 0) return;
  std::vector<std::int32_t> hist(static_cast<std::size_t>(e.config().platoons.max_size) + 1, 0);
  for (const Platoon& p : e.platoons())
    if (!p.members.empty()) ++hist[p.members.size()];
  sizes_.emplace_back(e.time(), std::move(hist));
}

void PlatoonObserver::finish(const Engine& e, RunResult& r) {
  r.platoons = true;
  r.platoon_events = e.platoon_events();
  r.platoon_crossings = e.platoon_crossings();
  r.platoon_sizes = std::move(sizes_);
}

}  // namespace psim
