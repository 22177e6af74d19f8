#include "run/from_sumo.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>

#include "core/rng.hpp"
#include "core/strings.hpp"
#include "net/routing.hpp"

namespace psim {

namespace {

// A vehicle's speed factor: a normal draw with the vType's mean and deviation, drawn again
// until it lies in [min, max] (SUMO's normc).
double speed_factor(const SumoVType& t, RandomStream rng) {
  if (t.speed_dev <= 0.0) return t.speed_mean;
  constexpr int kTries = 100;
  for (int k = 0; k < kTries; ++k) {
    // Box-Muller
    const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    const double x = t.speed_mean + t.speed_dev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    if (x >= t.speed_min && x <= t.speed_max) return x;
  }
  return t.speed_mean;
}

// The random streams of a SUMO run: named "sumo" and keyed by the configuration's seed, so
// that the same files and seed give the same run under any file name.
RunSeed sumo_seed(const SumoScenario& s) { return {"sumo", s.config.seed}; }

// The vType of vehicle v: its own, or one drawn from its distribution with the probabilities.
std::size_t vtype_of(const SumoScenario& s, const SumoVehicle& v) {
  if (const auto it = s.demand.type_index.find(v.type); it != s.demand.type_index.end()) return it->second;
  const auto& members = s.demand.distributions.at(v.type);
  double total = 0.0;
  for (const auto& [_, p] : members) total += p;
  double u = sumo_seed(s).stream("vType " + v.type, v.order).uniform() * total;
  for (const auto& [k, p] : members) {
    if (u < p) return k;
    u -= p;
  }
  return members.back().first;
}

// The stops of vehicle v on its route, in route order (each after the one before); false,
// with the errors in `sink`, if a stopping place is not defined or a stop is off the route.
bool stops_on_route(const SumoScenario& s, const SumoVehicle& v, const Route& rt, double dt, DiagnosticSink& sink,
                    std::vector<VehicleStop>& stops) {
  const Network& net = s.net.net;
  bool ok = true;
  std::size_t from_pos = 0;
  for (const SumoStop& st : v.stops) {
    std::string lane_id = st.lane;
    double end = st.end_pos;
    if (!st.stop_id.empty()) {
      const auto it = s.stopping_places.find(st.stop_id);
      if (it == s.stopping_places.end()) {
        sink.error({st.file, st.line, 0, fmt::format("vehicle '{}': stopping place '{}' is not defined", v.id, st.stop_id), ""});
        ok = false;
        continue;
      }
      lane_id = it->second.lane;
      end = it->second.end_pos;
    }
    const auto lit = s.net.lanes.find(lane_id);
    std::size_t p = from_pos;
    if (lit != s.net.lanes.end())
      while (p < rt.links.size() && rt.links[p] != net.lane(lit->second).link) ++p;
    if (lit == s.net.lanes.end() || p == rt.links.size()) {
      sink.error({st.file, st.line, 0, fmt::format("vehicle '{}': stop on lane '{}', which is not on its route (after "
                                                   "its previous stop)", v.id, lane_id), ""});
      ok = false;
      continue;
    }
    const double len = net.lane(lit->second).length;
    stops.push_back({static_cast<std::int32_t>(p), end < 0.0 ? len : std::min(end, len),
                     static_cast<Step>(std::llround(st.duration / dt))});
    from_pos = p;
  }
  return ok;
}

ClassTable make_classes(const SumoDemand& d) {
  std::vector<VehicleClassSpec> specs;
  DiagnosticSink sink;
  for (const SumoVType& t : d.types) {
    VehicleClassSpec s;
    s.name = t.id;
    s.letter = t.id;
    s.model = t.model;
    s.params = t.params;
    s.length = t.length;
    try {
      build_class_table({s}, "");
    } catch (const InputError& e) {
      for (const Diagnostic& x : e.diagnostics()) sink.error({t.file, t.line, 0, "vType " + x.message, x.hint});
      continue;
    }
    specs.push_back(std::move(s));
  }
  sink.throw_if_any();
  return build_class_table(specs, "");
}

}  // namespace

Scenario sumo_scenario(SumoScenario raw) {
  const SumoScenario& s = raw;
  Scenario out;
  out.name = s.config.file;
  out.file = s.config.file;
  out.seed = s.config.seed;
  out.classes = make_classes(s.demand);
  const Network& net = s.net.net;
  SimConfig& cfg = out.config;
  cfg.dt = s.config.step_length;
  cfg.seed = sumo_seed(s).engine_key();
  cfg.teleport = s.config.time_to_teleport > 0.0;
  cfg.gridlock_time = cfg.teleport ? s.config.time_to_teleport : 1e9;
  cfg.on_collision = SimConfig::OnCollision::kCount;  // as SUMO, which warns and goes on
  // lane changes: strategic ones from 400 m before the lane leaves the route, considered
  // every step; discretionary ones (MOBIL) every 2 s, as LC2013 wants a lasting speed gain
  cfg.lane_change.mandatory_distance = 400;
  cfg.lane_change.interval = 1.0;
  cfg.lane_change.discretionary_interval = 2.0;
  // each vType is its own class: one mix per class, nobody equipped
  for (std::size_t c = 0; c < out.classes.size(); ++c) out.mixes.push_back({{{ClassId(static_cast<int>(c)), 1.0}}, {}, 0.0, false});

  // Routes (one per edge list and vClass), vehicle types drawn from their distributions.
  DiagnosticSink sink;
  const Router router(net);
  std::map<std::pair<std::string, VClassMask>, RouteId> routes;
  std::map<std::pair<std::string, std::string>, std::string> trip_routes;
  std::vector<const SumoVehicle*> order;
  for (const SumoVehicle& v : s.demand.vehicles) order.push_back(&v);
  std::stable_sort(order.begin(), order.end(),
                   [](const SumoVehicle* a, const SumoVehicle* b) { return a->depart < b->depart; });
  for (const SumoVehicle* v : order) {
    const std::size_t type = vtype_of(s, *v);
    const SumoVType& vt = s.demand.types[type];
    auto error = [&](std::string msg) { sink.error({v->file, v->line, 0, std::move(msg), ""}); };
    const std::string* edges = &v->edges;
    if (edges->empty()) {
      const LinkId* from = s.net.edge(v->from);
      const LinkId* to = s.net.edge(v->to);
      if (!from || !to) {
        error(fmt::format("trip '{}': edge '{}' does not exist", v->id, !from ? v->from : v->to));
        continue;
      }
      auto& cached = trip_routes[{v->from, v->to}];
      if (cached.empty()) {
        const Route r = router.shortest(*from, *to);
        for (LinkId l : r.links) cached += (cached.empty() ? "" : " ") + net.link(l).id;
      }
      if (cached.empty()) {
        error(fmt::format("trip '{}': edge '{}' cannot be reached from '{}'", v->id, v->to, v->from));
        continue;
      }
      edges = &cached;
    }
    RouteId route;
    const auto key = std::make_pair(*edges, vt.vclass);  // (as written: identical texts share a route)
    if (const auto it = routes.find(key); it != routes.end()) {
      route = it->second;
    } else {
      Route r;
      r.id = fmt::format("route{}", routes.size());
      r.vclass = vt.vclass;
      bool ok = true;
      for (const std::string& e : split_words(*edges)) {
        const LinkId* l = s.net.edge(e);
        if (!l) {
          error(fmt::format("vehicle '{}': route edge '{}' does not exist", v->id, e));
          ok = false;
          break;
        }
        r.links.push_back(*l);
      }
      if (!ok) continue;
      try {
        out.plans.push_back(plan_route(net, r));
      } catch (const InputError& e) {
        error(fmt::format("vehicle '{}' (vClass {}): {}", v->id, vt.vclass_name, e.diagnostics().front().message));
        continue;
      }
      out.routes.push_back(std::move(r));
      route = RouteId(static_cast<int>(out.routes.size() - 1));
      routes[key] = route;
    }
    const Route& rt = out.routes[route.index()];
    Departure d;
    d.step = static_cast<Step>(std::llround(v->depart / cfg.dt));
    d.cls = ClassId(static_cast<int>(type));
    d.route = route;
    d.trip = static_cast<std::int32_t>(out.vehicles.size());
    const Link& first = net.link(rt.links.front());
    if (v->depart_lane >= 0) {
      if (v->depart_lane >= static_cast<int>(first.lanes.size())) {
        error(fmt::format("vehicle '{}': departLane {} does not exist on edge '{}' ({} lanes)", v->id, v->depart_lane,
                          first.id, first.lanes.size()));
        continue;
      }
      d.lane = first.lanes[static_cast<std::size_t>(v->depart_lane)];
    } else if (v->depart_lane == -2) {
      for (LaneId l : first.lanes)
        if (net.lane(l).allow & vt.vclass) {
          d.lane = l;
          break;
        }
    }
    if (!stops_on_route(s, *v, rt, cfg.dt, sink, d.stops)) continue;
    d.v = v->depart_speed >= 0.0 ? v->depart_speed : -1.0;
    d.speed_factor = speed_factor(vt, sumo_seed(s).stream("speedFactor", v->order));
    ScenarioVehicle sv;
    sv.id = v->id;
    sv.origin = net.link(rt.links.front()).id;
    sv.destination = net.link(rt.links.back()).id;
    sv.mix = static_cast<std::int32_t>(type);
    sv.departure = std::move(d);
    out.vehicles.push_back(std::move(sv));
  }
  sink.throw_if_any();
  out.end = s.config.end >= 0.0 ? static_cast<Step>(std::llround(s.config.end / cfg.dt)) : std::numeric_limits<Step>::max();
  out.warnings = std::move(raw.warnings);
  out.net = std::move(raw.net.net);
  return out;
}

}  // namespace psim
