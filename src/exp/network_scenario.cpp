#include "exp/network_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "core/diag.hpp"
#include "core/rng.hpp"
#include "exp/run_loop.hpp"
#include "net/routing.hpp"

namespace psim {

namespace {

Diagnostic at(const ScenarioSpec& s, int line, std::string msg, std::string hint = "") {
  return {s.file, line, 0, std::move(msg), std::move(hint)};
}

std::vector<std::string> link_names(const BuiltNetwork& b) {
  std::vector<std::string> v;
  for (const auto& [k, _] : b.links) v.push_back(k);
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

std::vector<Trip> make_trips(const ScenarioSpec& spec, const BuiltNetwork& built, Engine& world) {
  DiagnosticSink sink;
  const Router router(built.net);
  std::map<std::pair<std::string, std::string>, RouteId> od_routes;
  struct Pending {
    double t;
    std::size_t row;
    RouteId route;
  };
  std::vector<Pending> all;
  auto lookup = [&](const std::string& id, int line) -> const BuiltNetwork::Segments* {
    const auto* seg = built.find(id);
    if (!seg) {
      Diagnostic d = unknown_name("link", id, link_names(built));
      sink.error(at(spec, line, fmt::format("demand names link '{}', which does not exist", id), d.hint));
    }
    return seg;
  };
  for (std::size_t r = 0; r < spec.demand.size(); ++r) {
    const DemandSpec& d = spec.demand[r];
    RouteId route;
    if (d.route.empty()) {
      const auto* from = lookup(d.from, d.line);
      const auto* to = lookup(d.to, d.line);
      if (!from || !to) continue;
      auto key = std::make_pair(d.from, d.to);
      if (auto it = od_routes.find(key); it != od_routes.end()) {
        route = it->second;
      } else {
        Route rt = router.shortest(from->first, to->last);
        if (rt.links.empty()) {
          sink.error(at(spec, d.line, fmt::format("destination '{}' cannot be reached from '{}'", d.to, d.from)));
          continue;
        }
        rt.id = d.from + ">" + d.to;
        route = world.add_route(std::move(rt));
        od_routes[key] = route;
      }
    } else {
      Route rt;
      rt.id = fmt::format("route@{}", d.line);
      bool ok = true;
      for (const std::string& id : d.route) {
        const auto* seg = lookup(id, d.line);
        if (!seg) {
          ok = false;
          continue;
        }
        rt.links.push_back(seg->first);
        if (seg->last != seg->first) rt.links.push_back(seg->last);
      }
      if (!ok) continue;
      try {
        route = world.add_route(std::move(rt));
      } catch (const InputError& e) {
        sink.error(at(spec, d.line, e.diagnostics().front().message));
        continue;
      }
    }
    // Poisson departures of this row, from its own stream: the same for every share
    RandomStream rng = RunSeed{spec.name, spec.seed}.stream("demand", r);
    const double rate = d.flow / 3600.0;
    for (double t = d.begin;;) {
      t += -std::log1p(-rng.uniform()) / rate;
      if (t >= d.end) break;
      all.push_back({t, r, route});
    }
  }
  sink.throw_if_any();
  std::stable_sort(all.begin(), all.end(), [](const Pending& a, const Pending& b) { return a.t < b.t; });
  std::vector<Trip> trips;
  trips.reserve(all.size());
  for (std::size_t k = 0; k < all.size(); ++k) {
    const DemandSpec& d = spec.demand[all[k].row];
    Trip t;
    t.id = static_cast<std::int32_t>(k);
    t.depart = static_cast<Step>(std::llround(all[k].t / spec.dt));
    t.route = all[k].route;
    t.u = RunSeed{spec.name, spec.seed}.stream("equipment", k).uniform();
    t.share = d.share;
    t.origin = d.route.empty() ? d.from : d.route.front();
    t.destination = d.route.empty() ? d.to : d.route.back();
    trips.push_back(t);
  }
  return trips;
}

NetworkRunResult run_network(const ScenarioSpec& spec, const ClassTable& classes, const NetworkRunOptions& opt) {
  const BuiltNetwork built = [&] {
    // detectors are part of the network; they name described links
    BuiltNetwork b = build_network(spec.network);
    DiagnosticSink sink;
    for (const DetectorSpec& d : spec.detectors) {
      const auto* seg = b.find(d.link);
      if (!seg) {
        sink.error(at(spec, d.line, fmt::format("detector '{}' is on link '{}', which does not exist", d.id, d.link)));
        continue;
      }
      const Link& link = b.net.link(seg->first);
      if (d.lane < 0 || d.lane >= static_cast<int>(link.lanes.size()) || !(d.pos >= 0.0) ||
          !(d.pos < b.net.lane(link.lanes[static_cast<std::size_t>(d.lane)]).length)) {
        sink.error(at(spec, d.line, fmt::format("detector '{}': lane {} at {} m is not on link '{}'", d.id, d.lane,
                                                d.pos, d.link)));
        continue;
      }
      b.net.add_detector(d.id, link.lanes[static_cast<std::size_t>(d.lane)], d.pos);
    }
    sink.throw_if_any();
    return b;
  }();
  const double share = opt.share >= 0.0 ? opt.share : spec.share;
  const std::string equipped_name = opt.equipped_class.empty() ? spec.equipped_class : opt.equipped_class;
  const ClassId base = classes.find(spec.base_class);
  const ClassId equipped = classes.find(equipped_name);

  SimConfig cfg = spec.sim;
  cfg.dt = spec.dt;
  cfg.seed = RunSeed{spec.name, spec.seed}.engine_key();
  if (opt.platoons >= 0) cfg.platoons.enabled = opt.platoons == 1;
  Engine world(built.net, classes, cfg);
  const std::vector<Trip> trips = make_trips(spec, built, world);
  std::vector<char> is_equipped(trips.size(), 0);
  for (const Trip& t : trips) {
    const double s = t.share >= 0.0 ? t.share : share;
    is_equipped[static_cast<std::size_t>(t.id)] = t.u * 100.0 < s ? 1 : 0;
    world.schedule({t.depart, is_equipped[static_cast<std::size_t>(t.id)] ? equipped : base, LaneId(), -1.0, -1.0,
                    t.route, t.id});
  }

  // Reports and the time-space path: where each lane lies along the path.
  NetworkRunResult res;
  std::vector<double> lane_offset(built.net.lanes.size(), std::numeric_limits<double>::quiet_NaN());
  struct PathSignal {
    std::string node;
    double pos;
    ConnectionId conn;
  };
  std::vector<PathSignal> path_signals;
  const TrajectorySpec& tr = spec.trajectories;
  if (opt.record_trajectories && !tr.path.empty()) {
    std::vector<LinkId> path;
    for (const std::string& id : tr.path) {
      const auto* seg = built.find(id);
      if (!seg) throw InputError(at(spec, tr.line, fmt::format("trajectory path names link '{}', which does not exist", id)));
      path.push_back(seg->first);
      if (seg->last != seg->first) path.push_back(seg->last);
    }
    double offset = 0.0;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const Link& link = built.net.link(path[k]);
      for (LaneId l : link.lanes) lane_offset[l.index()] = offset;
      const double len = built.net.link_length(path[k]);
      if (k + 1 < path.size()) {
        bool joined = false;
        double via = 0.0;  // length of the junction lane between the two links
        for (LaneId l : link.lanes)
          for (ConnectionId cid : built.net.lane(l).out) {
            const Connection& c = built.net.connection(cid);
            if (built.net.lane(c.to).link != path[k + 1]) continue;
            joined = true;
            if (c.via.valid()) {
              lane_offset[c.via.index()] = offset + len;
              via = built.net.lane(c.via).length;
            }
            if (c.stop && (path_signals.empty() || path_signals.back().pos != offset + len) && c.dir == 's')
              path_signals.push_back({built.net.nodes[link.to.index()].id, offset + len, cid});
          }
        if (!joined)
          throw InputError(at(spec, tr.line, fmt::format("trajectory path: link '{}' does not lead to '{}'", link.id,
                                                         built.net.link(path[k + 1]).id)));
        offset += len + via;
      } else {
        offset += len;
      }
    }
  }
  const Step rec_begin = static_cast<Step>(std::llround(tr.begin / spec.dt));
  const Step rec_end = static_cast<Step>(std::llround(tr.end / spec.dt));
  const Step rec_every = std::max<Step>(1, static_cast<Step>(std::llround(tr.every / spec.dt)));
  auto record = [&]() {
    const Step s = world.context().step;
    if (s < rec_begin || s > rec_end || (s - rec_begin) % rec_every != 0) return;
    const VehicleTable& vt = world.vehicles();
    for (std::size_t n = 0; n < vt.size(); ++n) {
      if (!vt.active[n]) continue;
      const double off = lane_offset[vt.lane[n].index()];
      if (std::isnan(off)) continue;
      res.trajectories.push_back({world.time(), vt.trip[n], classes[vt.cls[n]].name, off + vt.x[n], vt.v[n]});
    }
    for (const PathSignal& ps : path_signals) {
      const Connection& c = built.net.connection(ps.conn);
      res.signals.push_back({world.time(), ps.node, ps.pos,
                             built.net.signals[c.stop->signal.index()].state_at(world.time(), c.stop->link_index)});
    }
  };
  const bool recording = opt.record_trajectories && !tr.path.empty();

  // The run: until every trip is done, or the scenario's end.
  const Step last = static_cast<Step>(std::llround(spec.end / spec.dt));
  const Step size_every = std::max<Step>(1, static_cast<Step>(std::llround(1.0 / spec.dt)));
  res.wall_s = run_world(
      world, last, recording ? std::function<void()>(record) : std::function<void()>(), [&] {
        res.peak_vehicles = std::max(res.peak_vehicles, world.in_network());
        if (cfg.platoons.enabled && world.context().step % size_every == 0) {
          std::vector<std::int32_t> hist(static_cast<std::size_t>(cfg.platoons.max_size) + 1, 0);
          for (const Platoon& p : world.platoons())
            if (!p.members.empty()) ++hist[p.members.size()];
          res.platoon_sizes.emplace_back(world.time(), std::move(hist));
        }
      });
  check_conservation(world, trips.size());

  res.scenario = spec.name;
  res.equipped_class = equipped_name;
  res.share = share;
  res.platoons = cfg.platoons.enabled;
  collect_counts(world, trips.size(), res);
  const VehicleTable& vt = world.vehicles();
  for (const VehicleId i : world.arrivals()) {
    const Trip& t = trips[static_cast<std::size_t>(vt.trip[i.index()])];
    TripRecord r = trip_record(world, i);
    r.origin = t.origin;
    r.destination = t.destination;
    r.equipped = is_equipped[static_cast<std::size_t>(t.id)] != 0;
    res.trips.push_back(r);
  }
  std::sort(res.trips.begin(), res.trips.end(), [](const TripRecord& a, const TripRecord& b) { return a.trip < b.trip; });
  return res;
}

}  // namespace psim
