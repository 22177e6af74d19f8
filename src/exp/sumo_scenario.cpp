#include "exp/sumo_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <memory>

#include "core/rng.hpp"
#include "core/strings.hpp"
#include "exp/fcd_output.hpp"
#include "exp/run_loop.hpp"
#include "net/routing.hpp"

namespace psim {

namespace {

// The elements of an additional file that are not demand: signal programs, detectors, and
// what is warned about.
void read_additional(const XmlFile& f, SumoScenario& s, DiagnosticSink& sink, WarningLog& warnings) {
  SumoNetwork& sn = s.net;
  for (pugi::xml_node n : f.root().children()) {
    const std::string name = n.name();
    if (name == "tlLogic") {
      read_sumo_tl_logic(f, n, sn, sink, warnings);
    } else if (name == "e1Detector" || name == "inductionLoop") {
      XmlAttrs a(f, n, sink);
      const std::string id = a.str("id"), lane = a.str("lane");
      double pos = a.num("pos");
      const auto it = sn.lanes.find(lane);
      if (it == sn.lanes.end()) {
        sink.error(f.at(n, fmt::format("detector '{}' is on lane '{}', which does not exist", id, lane)));
        continue;
      }
      const double len = sn.net.lane(it->second).length;
      if (pos < 0.0) pos += len;  // SUMO: negative positions count from the lane end
      if (!(pos >= 0.0 && pos <= len)) {
        sink.error(f.at(n, fmt::format("detector '{}': pos {} is not on lane '{}' ({} m)", id, a.num("pos"), lane, len)));
        continue;
      }
      sn.net.add_detector(id, it->second, std::min(pos, len - 1e-6));
      warnings.warn("detector output", f.at(n, "induction loops are simulated, but their SUMO output file is not "
                                               "written: crossings go to detectors.csv and detector_counts.csv"));
    } else if (is_sumo_demand_element(name)) {
      continue;  // read by the demand reader
    } else if (name == "busStop" || name == "trainStop" || name == "containerStop" || name == "parkingArea" ||
               name == "chargingStation") {
      XmlAttrs a(f, n, sink);
      const std::string id = a.str("id"), lane = a.str("lane");
      const auto it = sn.lanes.find(lane);
      if (it == sn.lanes.end()) {
        sink.error(f.at(n, fmt::format("<{}> '{}' is on lane '{}', which does not exist", name, id, lane)));
        continue;
      }
      const double len = sn.net.lane(it->second).length;
      double end = a.num_or("endPos", len);
      if (end < 0.0) end += len;
      s.stopping_places[id] = {lane, std::clamp(end, 0.0, len)};
      if (name == "parkingArea")
        warnings.warn("parkingArea", f.at(n, "a parkingArea is taken as a stop on the lane (vehicles do not leave it)"));
      if (n.child("access") || n.attribute("lines").empty() == false)
        warnings.warn("stop persons", f.at(n, "persons, lines and access of stopping places are not simulated"));
    } else if (!name.empty()) {
      warnings.warn("element " + name, f.at(n, fmt::format("<{}> is not simulated", name)));
    }
  }
}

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

SumoScenario load_sumo_scenario(const std::string& sumocfg) {
  SumoScenario s;
  s.config = read_sumo_config(sumocfg, s.warnings);
  s.net = read_sumo_net(XmlFile(s.config.net), s.warnings);
  DiagnosticSink sink;
  s.demand.begin = s.config.begin;
  s.demand.end = s.config.end;
  s.demand.seed = s.config.seed;
  // SUMO's order: additional files (vTypes may be there), then route files
  for (const std::string& p : s.config.additionals) {
    const XmlFile f(p);
    read_additional(f, s, sink, s.warnings);
    read_sumo_demand(f, s.demand, sink, s.warnings);
  }
  for (const std::string& p : s.config.routes) {
    const XmlFile f(p);
    read_sumo_demand(f, s.demand, sink, s.warnings);
    for (pugi::xml_node n : f.root().children())
      if (!is_sumo_demand_element(n.name()) && *n.name())
        s.warnings.warn(std::string("element ") + n.name(),
                        f.at(n, fmt::format("<{}> in a route file is not simulated", n.name())));
  }
  sink.throw_if_any();
  validate(s.net.net);
  s.classes = make_classes(s.demand);
  return s;
}

NetworkRunResult run_sumo_scenario(const SumoScenario& s, const SumoRunOptions& opt) {
  const Network& net = s.net.net;
  SimConfig cfg;
  cfg.dt = s.config.step_length;
  cfg.seed = sumo_seed(s).engine_key();
  cfg.teleport = s.config.time_to_teleport > 0.0;
  cfg.gridlock_time = cfg.teleport ? s.config.time_to_teleport : 1e9;
  cfg.on_collision = SimConfig::OnCollision::kCount;  // as SUMO, which warns and goes on
  cfg.keep_clear = true;
  // lane changes: strategic ones from 400 m before the lane leaves the route, considered
  // every step; discretionary ones (MOBIL) every 2 s, as LC2013 wants a lasting speed gain
  cfg.lane_change.mandatory_distance = 400;
  cfg.lane_change.interval = 1.0;
  cfg.lane_change.discretionary_interval = 2.0;
  Engine world(net, s.classes, cfg);

  // Routes (one per edge list and vClass), vehicle types drawn from their distributions.
  DiagnosticSink sink;
  const Router router(net);
  std::map<std::pair<std::string, VClassMask>, RouteId> routes;
  std::map<std::pair<std::string, std::string>, std::string> trip_routes;
  std::vector<const SumoVehicle*> order;
  for (const SumoVehicle& v : s.demand.vehicles) order.push_back(&v);
  std::stable_sort(order.begin(), order.end(),
                   [](const SumoVehicle* a, const SumoVehicle* b) { return a->depart < b->depart; });
  std::vector<std::string> names;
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
        route = world.add_route(std::move(r));
      } catch (const InputError& e) {
        error(fmt::format("vehicle '{}' (vClass {}): {}", v->id, vt.vclass_name, e.diagnostics().front().message));
        continue;
      }
      routes[key] = route;
    }
    Departure d;
    d.step = static_cast<Step>(std::llround(v->depart / cfg.dt));
    d.cls = ClassId(static_cast<int>(type));
    d.route = route;
    d.trip = static_cast<std::int32_t>(names.size());
    const Link& first = net.link(world.routes()[route.index()].links.front());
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
    if (!stops_on_route(s, *v, world.routes()[route.index()], cfg.dt, sink, d.stops)) continue;
    d.v = v->depart_speed >= 0.0 ? v->depart_speed : -1.0;
    d.speed_factor = speed_factor(vt, sumo_seed(s).stream("speedFactor", v->order));
    world.schedule(d);
    names.push_back(v->id);
  }
  sink.throw_if_any();

  NetworkRunResult res;
  res.scenario = s.config.file;
  const double end = opt.end >= 0.0 ? opt.end : s.config.end;
  const Step last = end >= 0.0 ? static_cast<Step>(std::llround(end / cfg.dt)) : std::numeric_limits<Step>::max();
  std::unique_ptr<FcdWriter> fcd;
  if (opt.fcd) fcd = std::make_unique<FcdWriter>(*opt.fcd, names, opt.fcd_every);
  res.wall_s = run_world(world, last, {}, [&] {
    res.peak_vehicles = std::max(res.peak_vehicles, world.in_network());
    if (fcd) fcd->record(world);
  });
  if (fcd) fcd->finish();
  check_conservation(world, names.size());
  collect_counts(world, names.size(), res);
  for (const VehicleId i : world.arrivals()) {
    TripRecord r = trip_record(world, i);
    r.name = names[static_cast<std::size_t>(r.trip)];
    const Route& rt = world.routes()[world.vehicles().route[i.index()].index()];
    r.origin = net.link(rt.links.front()).id;
    r.destination = net.link(rt.links.back()).id;
    res.trips.push_back(std::move(r));
  }
  std::sort(res.trips.begin(), res.trips.end(), [](const TripRecord& a, const TripRecord& b) { return a.trip < b.trip; });
  return res;
}

}  // namespace psim
