#include "exp/run_loop.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

namespace psim {

double run_world(Engine& world, Step last, const std::function<void()>& before, const std::function<void()>& after) {
  const auto start = std::chrono::steady_clock::now();
  while (world.context().step < last) {
    if (before) before();
    world.step();
    if (after) after();
    if (world.not_yet_due() == 0 && world.waiting() == 0 && world.in_network() == 0) break;
  }
  world.check_final_state();  // the no-collision check on the final state
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void check_conservation(const Engine& world, std::size_t departures) {
  const std::size_t due = departures - world.not_yet_due();
  if (world.inserted() != world.arrived() + world.in_network() || due != world.inserted() + world.waiting())
    throw InvariantViolation(fmt::format("conservation broken: {} due, {} inserted, {} arrived, {} in the network, "
                                         "{} waiting",
                                         due, world.inserted(), world.arrived(), world.in_network(), world.waiting()));
}

void collect_counts(const Engine& world, std::size_t demand, NetworkRunResult& res) {
  const Network& net = world.network();
  res.demand = demand;
  res.inserted = world.inserted();
  res.arrived = world.arrived();
  res.in_network = world.in_network();
  res.waiting = world.waiting();
  res.not_yet_due = world.not_yet_due();
  res.delayed_insertions = world.delayed_insertions();
  res.lane_changes = world.lane_changes();
  res.wall_overshoots = world.wall_overshoots();
  res.collisions = world.collisions();
  res.teleports = world.teleports();
  res.vehicle_updates = world.vehicle_updates();
  res.steps = world.context().step;
  res.sim_time = world.time();
  res.crossings = world.crossings();
  res.platoon_events = world.platoon_events();
  res.platoon_crossings = world.platoon_crossings();
  for (const Node& nd : net.nodes) res.node_ids.push_back(nd.id);
  for (const Detector& d : net.detectors) res.detector_ids.push_back(d.id);
  // vehicles that entered each link: every link of the route up to the current one
  const VehicleTable& vt = world.vehicles();
  std::vector<std::int64_t> entered(net.links.size(), 0);
  for (std::size_t n = 0; n < vt.size(); ++n) {
    const Route& rt = world.routes()[vt.route[n].index()];
    for (std::int32_t p = 0; p <= vt.route_pos[n]; ++p) ++entered[rt.links[static_cast<std::size_t>(p)].index()];
  }
  for (std::size_t k = 0; k < net.links.size(); ++k)
    if (!net.links[k].internal) res.link_counts.emplace_back(net.links[k].id, entered[k]);
}

TripRecord trip_record(const Engine& world, VehicleId i) {
  const VehicleTable& vt = world.vehicles();
  const Network& net = world.network();
  const std::size_t n = i.index();
  const double dt = world.context().dt;
  auto seconds = [&](Step s) { return std::round(static_cast<double>(s) * dt * 1e6) / 1e6; };
  TripRecord r;
  r.trip = vt.trip[n];
  r.cls = world.classes()[vt.cls[n]].name;
  r.route = world.routes()[vt.route[n].index()].id;
  r.depart_planned = seconds(vt.planned_depart[n]);
  r.depart = seconds(vt.depart_step[n]);
  r.arrival = seconds(vt.arrive_step[n]);
  r.travel_time = r.arrival - r.depart;
  r.route_length = vt.distance[n];
  r.time_loss = vt.time_loss[n];
  r.waiting = vt.waiting[n];
  r.stops = vt.stops[n];
  r.depart_lane = net.lane(vt.depart_lane[n]).id;
  r.arrival_lane = net.lane(vt.arrive_lane[n]).id;
  r.depart_pos = vt.depart_pos[n];
  r.depart_speed = vt.depart_speed[n];
  r.arrival_pos = vt.arrive_pos[n];
  r.arrival_speed = vt.arrive_speed[n];
  r.speed_factor = vt.speed_factor[n];
  r.stop_time = vt.stop_time[n];
  return r;
}

}  // namespace psim
