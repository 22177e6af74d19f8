#include "run/from_toml.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "core/diag.hpp"
#include "core/limits.hpp"
#include "core/rng.hpp"
#include "net/build.hpp"
#include "net/routing.hpp"

namespace psim {

namespace {

Diagnostic at(const ScenarioSpec& s, int line, std::string msg, std::string hint = "") {
  return {s.file, line, 0, std::move(msg), std::move(hint)};
}

std::vector<std::string> link_names(const Scenario& s) {
  std::vector<std::string> v;
  for (const auto& [k, _] : s.links) v.push_back(k);
  std::sort(v.begin(), v.end());
  return v;
}

// The network with its detectors; detectors name described links.
void build(const ScenarioSpec& spec, Scenario& s) {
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
  s.net = std::move(b.net);
  for (const auto& [id, seg] : b.links) s.links[id] = {seg.first, seg.last};
}

// The class mixes: the scenario's own ([equipment]), and each demand row's that gives its own
// share or class distribution; returns the mix of each row.
std::vector<std::int32_t> class_mixes(const ScenarioSpec& spec, Scenario& s) {
  DiagnosticSink sink;
  ClassMix own;
  own.base = {{s.classes.find(spec.base_class), 1.0}};
  own.equipped = parse_class_shares(spec.equipped_class, s.classes, "[equipment] class");
  own.share = spec.share;
  s.mixes.push_back(own);
  std::vector<std::int32_t> row_mix;
  for (const DemandSpec& d : spec.demand) {
    if (d.classes.empty() && d.share < 0.0) {
      row_mix.push_back(0);
      continue;
    }
    ClassMix m = own;
    m.own_share = true;
    if (d.share >= 0.0) m.share = d.share;
    if (!d.classes.empty()) {
      // the row's distribution: equipped classes (docs/classes.md) form the equipped group
      m.base.clear();
      m.equipped.clear();
      double total = 0.0, equipped = 0.0;
      for (const auto& [name, weight] : d.classes) {
        ClassId c;
        try {
          c = s.classes.find(name);
        } catch (const InputError& e) {
          const Diagnostic& x = e.diagnostics().front();
          sink.error(at(spec, d.line, "demand classes: " + x.message, x.hint));
          continue;
        }
        (s.classes[c].equipped ? m.equipped : m.base).push_back({c, weight});
        total += weight;
        if (s.classes[c].equipped) equipped += weight;
      }
      if (m.base.empty() && total > 0.0) sink.error(at(spec, d.line, "demand classes: at least one class must not be equipped"));
      m.share = total > 0.0 ? 100.0 * equipped / total : 0.0;
    }
    row_mix.push_back(static_cast<std::int32_t>(s.mixes.size()));
    s.mixes.push_back(m);
  }
  sink.throw_if_any();
  return row_mix;
}

// The demand's trips: Poisson departures of each row from its own stream (the same for every
// share), routed by shortest path, in departure order; each trip's class draws.
void make_trips(const ScenarioSpec& spec, const TomlOptions& opt, Scenario& s) {
  DiagnosticSink sink;
  const Router router(s.net);
  std::map<std::pair<std::string, std::string>, RouteId> od_routes;
  const RunSeed seed{spec.name, spec.seed};
  const std::vector<std::int32_t> row_mix = class_mixes(spec, s);
  struct Pending {
    double t;
    std::size_t row;
    RouteId route;
  };
  std::vector<Pending> all;
  auto lookup = [&](const std::string& id, int line) -> const Scenario::LinkSpan* {
    const auto* seg = s.find_link(id);
    if (!seg) {
      Diagnostic d = unknown_name("link", id, link_names(s));
      sink.error(at(spec, line, fmt::format("demand names link '{}', which does not exist", id), d.hint));
    }
    return seg;
  };
  const RoutePlanner planner(s.net);
  auto add_route = [&](Route rt) {
    s.plans.push_back(planner.plan(rt));  // throws if its links are not connected
    s.routes.push_back(std::move(rt));
    return RouteId(static_cast<int>(s.routes.size() - 1));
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
        route = add_route(std::move(rt));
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
        route = add_route(std::move(rt));
      } catch (const InputError& e) {
        sink.error(at(spec, d.line, e.diagnostics().front().message));
        continue;
      }
    }
    RandomStream rng = seed.stream("demand", r);
    const double rate = d.flow * opt.demand_scale / 3600.0;
    const double expected = rate * (d.end - d.begin);
    if (!(expected <= static_cast<double>(kMaxTripsPerRow))) {
      sink.error(at(spec, d.line, fmt::format("this demand row expands to about {:.3g} trips ({} veh/h for {} s); one "
                                              "row may give at most {}", expected, d.flow * opt.demand_scale,
                                              d.end - d.begin, kMaxTripsPerRow)));
      continue;
    }
    if (all.size() + static_cast<std::size_t>(expected) > static_cast<std::size_t>(kMaxTrips)) {
      sink.error(at(spec, d.line, fmt::format("with this demand row the scenario has more than {} trips", kMaxTrips)));
      break;
    }
    for (double t = d.begin;;) {
      t += -std::log1p(-rng.uniform()) / rate;
      if (t >= d.end) break;
      all.push_back({t, r, route});
    }
  }
  sink.throw_if_any();
  std::stable_sort(all.begin(), all.end(), [](const Pending& a, const Pending& b) { return a.t < b.t; });
  s.vehicles.reserve(all.size());
  for (std::size_t k = 0; k < all.size(); ++k) {
    const DemandSpec& d = spec.demand[all[k].row];
    ScenarioVehicle v;
    v.departure.step = static_cast<Step>(std::llround(all[k].t / spec.dt));
    v.departure.route = all[k].route;
    v.departure.trip = static_cast<std::int32_t>(k);
    v.mix = row_mix[all[k].row];
    v.u = seed.stream("equipment", k).uniform();
    if (s.mixes[static_cast<std::size_t>(v.mix)].base.size() > 1 || s.mixes[static_cast<std::size_t>(v.mix)].equipped.size() > 1)
      v.w = seed.stream("class", k).uniform();
    v.origin = d.route.empty() ? d.from : d.route.front();
    v.destination = d.route.empty() ? d.to : d.route.back();
    s.vehicles.push_back(std::move(v));
  }
}

// The time-space path: where each lane lies along it, and its stop lines on through movements.
void time_space_path(const ScenarioSpec& spec, Scenario& s) {
  const TrajectorySpec& tr = spec.trajectories;
  if (tr.path.empty()) return;
  const Network& net = s.net;
  TimeSpacePath& p = s.path;
  p.lane_offset.assign(net.lanes.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<LinkId> path;
  for (const std::string& id : tr.path) {
    const auto* seg = s.find_link(id);
    if (!seg) throw InputError(at(spec, tr.line, fmt::format("trajectory path names link '{}', which does not exist", id)));
    path.push_back(seg->first);
    if (seg->last != seg->first) path.push_back(seg->last);
  }
  double offset = 0.0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Link& link = net.link(path[k]);
    for (LaneId l : link.lanes) p.lane_offset[l.index()] = offset;
    const double len = net.link_length(path[k]);
    if (k + 1 == path.size()) {
      offset += len;
      continue;
    }
    bool joined = false;
    double via = 0.0;  // length of the junction lane between the two links
    for (LaneId l : link.lanes)
      for (ConnectionId cid : net.lane(l).out) {
        const Connection& c = net.connection(cid);
        if (net.lane(c.to).link != path[k + 1]) continue;
        joined = true;
        if (c.via.valid()) {
          p.lane_offset[c.via.index()] = offset + len;
          via = net.lane(c.via).length;
        }
        if (c.stop && (p.stop_lines.empty() || p.stop_lines.back().pos != offset + len) && c.dir == 's')
          p.stop_lines.push_back({net.nodes[link.to.index()].id, offset + len, cid});
      }
    if (!joined)
      throw InputError(at(spec, tr.line, fmt::format("trajectory path: link '{}' does not lead to '{}'", link.id,
                                                     net.link(path[k + 1]).id)));
    offset += len + via;
  }
  p.begin = static_cast<Step>(std::llround(tr.begin / spec.dt));
  p.end = static_cast<Step>(std::llround(tr.end / spec.dt));
  p.every = std::max<Step>(1, static_cast<Step>(std::llround(tr.every / spec.dt)));
}

}  // namespace

Scenario toml_scenario(const ScenarioSpec& spec, ClassTable classes, const TomlOptions& opt) {
  if (!(opt.demand_scale >= 0.0) || !std::isfinite(opt.demand_scale))
    throw InputError(fmt::format("demand scale {} must be >= 0", opt.demand_scale));
  Scenario s;
  s.name = spec.name;
  s.file = spec.file;
  s.seed = spec.seed;
  s.classes = std::move(classes);
  s.preset = spec.preset;
  build(spec, s);
  s.config = spec.sim;
  s.config.dt = spec.dt;
  s.config.seed = RunSeed{spec.name, spec.seed}.engine_key();
  make_trips(spec, opt, s);
  time_space_path(spec, s);
  s.reports = spec.reports;
  s.equipped_text = spec.equipped_class;
  s.end = static_cast<Step>(std::llround(spec.end / spec.dt));
  return s;
}

}  // namespace psim
