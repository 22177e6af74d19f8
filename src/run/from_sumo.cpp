#include "run/from_sumo.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <set>
#include <string_view>
#include <unordered_map>

#include "core/limits.hpp"
#include "core/rng.hpp"
#include "core/strings.hpp"
#include "net/routing.hpp"
#include "run/sumo_routes.hpp"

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
                     static_cast<Step>(std::llround(st.duration / dt)), net.lane(lit->second).index});
    from_pos = p;
  }
  return ok;
}

// The vClasses whose vehicles may be equipped (cars; not buses, trucks, two-wheelers, trains).
bool car_like(const std::string& vclass) {
  for (const char* c : {"passenger", "private", "taxi", "hov", "evehicle", "ignoring", "custom1", "custom2"})
    if (vclass == c) return true;
  return false;
}

// The class table of a SUMO run: one class per vType in use (or of a model we simulate), then
// the platoonsim classes (docs/classes.md) that equipment and platoonsim.class name. A vType of
// a model we do not simulate is an error when a vehicle uses it and a warning otherwise.
ClassTable make_classes(const SumoScenario& s, const std::vector<char>& used, const SumoClasses& opt,
                        std::vector<ClassId>& of_vtype, WarningLog& warnings) {
  const SumoDemand& d = s.demand;
  build_class_table(opt.platoonsim, opt.preset);  // the platoonsim classes alone first (a class file's errors)
  std::vector<VehicleClassSpec> specs;
  DiagnosticSink sink;
  std::vector<std::string> ours;
  for (const VehicleClassSpec& p : opt.platoonsim) ours.push_back(p.name);
  of_vtype.assign(d.types.size(), ClassId());
  for (std::size_t k = 0; k < d.types.size(); ++k) {
    const SumoVType& t = d.types[k];
    auto error = [&](int line, std::string msg, std::string hint = "") { sink.error({t.file, line, 0, std::move(msg), std::move(hint)}); };
    // a vType may have a platoonsim class's id only if it is that class (as export-sumo writes it)
    const bool is_ours = std::find(ours.begin(), ours.end(), t.id) != ours.end();
    if (is_ours && t.platoonsim_class != t.id) {
      error(t.line, fmt::format("vType '{}' has the name of a platoonsim class", t.id),
            fmt::format("rename the vType, or make it that class: <param key=\"platoonsim.class\" value=\"{}\"/>", t.id));
      continue;
    }
    VehicleClassSpec spec;
    if (!t.platoonsim_class.empty()) {
      // that platoonsim class, with the vType's length (and, in its route, its vClass)
      const auto it = std::find_if(opt.platoonsim.begin(), opt.platoonsim.end(),
                                   [&](const VehicleClassSpec& p) { return p.name == t.platoonsim_class; });
      if (it == opt.platoonsim.end()) {
        const Diagnostic u = unknown_name("platoonsim class", t.platoonsim_class, ours);
        error(t.line, fmt::format("vType '{}': {}", t.id, u.message), u.hint);
        continue;
      }
      spec = *it;
      // SUMO simulates the vType's own model: say so where that is not the class's
      if (spec.model != t.model)
        warnings.warn("vType class model " + t.id,
                      {t.file, t.line, 0,
                       fmt::format("vType '{}' is run as platoonsim class '{}' (model {}), while SUMO runs its "
                                   "carFollowModel {}: the two simulators drive it differently",
                                   t.id, t.platoonsim_class, spec.model, t.sumo_model),
                       "to compare with SUMO, give the class file export-sumo was given (--classes), or a class of "
                       "model idm or krauss (docs/sumo.md)"});
    } else if (!t.platoonsim_model.empty() || !t.model.empty()) {
      // a model of ours: SUMO's Krauss or IDM as read, or platoonsim.model with the vType's values
      spec.model = t.platoonsim_model.empty() ? t.model : t.platoonsim_model;
      spec.params = t.platoonsim_model.empty() ? t.params : t.kinematics;
    } else {
      const std::string msg = fmt::format("vType '{}': car-following model '{}' is not supported (supported: Krauss, "
                                          "IDM, or a platoonsim class or model named by a <param>, docs/sumo.md)",
                                          t.id, t.sumo_model);
      if (used[k]) error(t.model_line, msg + "; its results would be wrong");
      else warnings.warn("vType model " + t.sumo_model, {t.file, t.model_line, 0, msg + "; no vehicle uses it", ""});
      continue;
    }
    spec.name = t.id;
    if (!is_ours) spec.letter = t.id;
    spec.length = t.length;
    spec.lc_help = t.lc_help;
    try {  // checked beside the platoonsim classes, which its standalone class may be
      std::vector<VehicleClassSpec> with = opt.platoonsim;
      with.push_back(spec);
      build_class_table(with, opt.preset);
    } catch (const InputError& e) {
      for (const Diagnostic& x : e.diagnostics()) error(t.line, "vType " + x.message, x.hint);
      continue;
    }
    of_vtype[k] = ClassId(static_cast<int>(specs.size()));
    specs.push_back(std::move(spec));
  }
  sink.throw_if_any();
  // the platoonsim classes, but for those a vType of the same id already is
  for (const VehicleClassSpec& p : opt.platoonsim)
    if (std::none_of(specs.begin(), specs.end(), [&](const VehicleClassSpec& q) { return q.name == p.name; }))
      specs.push_back(p);
  return build_class_table(specs, opt.preset);
}

}  // namespace

Scenario sumo_scenario(SumoScenario raw, const SumoClasses& opt, int threads) {
  const SumoScenario& s = raw;
  Scenario out;
  out.name = s.config.file;
  out.file = s.config.file;
  out.seed = s.config.seed;
  out.preset = opt.preset;
  const Network& net = s.net.net;
  // Each vehicle's vType (drawn from its distribution), then the classes of the vTypes in use.
  std::vector<const SumoVehicle*> order;
  for (const SumoVehicle& v : s.demand.vehicles) order.push_back(&v);
  std::stable_sort(order.begin(), order.end(),
                   [](const SumoVehicle* a, const SumoVehicle* b) { return a->depart < b->depart; });
  std::vector<std::size_t> vtype;
  std::vector<char> used(s.demand.types.size(), 0);
  for (const SumoVehicle* v : order) {
    vtype.push_back(vtype_of(s, *v));
    used[vtype.back()] = 1;
  }
  std::vector<ClassId> class_of;
  out.classes = make_classes(s, used, opt, class_of, raw.warnings);
  SimConfig& cfg = out.config;
  cfg.dt = s.config.step_length;
  cfg.seed = sumo_seed(s).engine_key();
  cfg.yellow_min_decel = s.config.yellow_min_decel;
  cfg.teleport = s.config.time_to_teleport > 0.0;
  cfg.gridlock_time = cfg.teleport ? s.config.time_to_teleport : 1e9;
  cfg.on_collision = SimConfig::OnCollision::kCount;  // as SUMO, which warns and goes on
  cfg.signals_switch_early = true;                     // fixed-time phases on SUMO's steps
  cfg.minor_visibility = true;                         // minor movements approached as SUMO's
  cfg.keep_clear_sumo = true;                          // junction blocking counted as SUMO's
  cfg.shared_junction_start = true;                    // diverging junction lanes share their start
  // lane changes: strategic ones from 400 m before the lane leaves the route, or later as
  // LC2013's look-ahead lets them (its look-ahead distance beyond the queue on the lane the
  // route needs), considered every second; discretionary ones (MOBIL) every 2 s, as LC2013
  // wants a lasting speed gain, and, as LC2013, not away from the lanes the route needs where
  // the change could not be undone in time; the vehicle behind on the target lane lets an
  // urgent changer in (LC2013's cooperation)
  cfg.lane_change.mandatory_distance = 400;
  cfg.lane_change.interval = 1.0;
  cfg.lane_change.discretionary_interval = 2.0;
  cfg.lane_change.distance_per_lane = true;
  cfg.lane_change.fall_behind_blocker = true;
  cfg.lane_change.followers_help = true;
  cfg.lane_change.stay_near_best = true;
  cfg.lane_change.strategic_lookahead = true;
  // one mix per vType: its own class, nobody equipped unless the run asks (and for cars only)
  for (std::size_t k = 0; k < s.demand.types.size(); ++k) {
    ClassMix m;
    if (class_of[k].valid()) m.base = {{class_of[k], 1.0}};
    m.fixed = !car_like(s.demand.types[k].vclass_name) || !s.demand.types[k].platoonsim_class.empty();
    out.mixes.push_back(m);
  }

  // Routes (one per edge list and vClass), vehicle types drawn from their distributions.
  DiagnosticSink sink;
  const Router router(net);
  const RoutePlanner planner(net);
  // (routes are keyed by views into the demand's own edge texts, until those go below)
  struct RouteKeyHash {
    std::size_t operator()(const std::pair<std::string_view, VClassMask>& k) const {
      return std::hash<std::string_view>{}(k.first) ^ (std::hash<VClassMask>{}(k.second) * 0x9e3779b97f4a7c15ULL);
    }
  };
  // Route ids as SUMO names them (TraCI's getRouteID): a named route's id (the first in order of
  // names when two list the same edges), else "!" and the id of the first vehicle that drives it;
  // a second route of the same edges for another vClass adds "#" and the vClass.
  std::map<std::string_view, std::string> route_name;
  for (const auto& [name, text] : s.demand.routes)
    if (auto [it, fresh] = route_name.try_emplace(text, name); !fresh && name < it->second) it->second = name;
  std::set<std::string> route_ids;
  // The trips' routes, found before the vehicles are read, all at once (by origin and
  // destination; no links where the destination cannot be reached). Where some vehicle's route
  // is written out, a trip's route is shared by its edges' text as those are, so that a trip
  // shares a written route of the same edges; else by origin and destination alone, without
  // texts (a city's 200 000 trips had 140 MB of them).
  std::map<std::pair<std::string, std::string>, std::size_t> trip_index;
  std::vector<Route> trip_found;
  std::vector<std::string> trip_text;
  const bool any_written =
      std::any_of(order.begin(), order.end(), [](const SumoVehicle* v) { return !v->edges.empty(); });
  {
    std::vector<std::pair<LinkId, LinkId>> ods;
    for (const SumoVehicle* v : order) {
      const LinkId* from = v->edges.empty() ? s.net.edge(v->from) : nullptr;
      const LinkId* to = v->edges.empty() ? s.net.edge(v->to) : nullptr;
      if (from && to && trip_index.try_emplace({v->from, v->to}, ods.size()).second) ods.emplace_back(*from, *to);
    }
    trip_found = router.shortest(ods, threads);
    if (any_written) {
      trip_text.resize(trip_found.size());
      for (std::size_t k = 0; k < trip_found.size(); ++k)
        for (LinkId l : trip_found[k].links) trip_text[k] += (trip_text[k].empty() ? "" : " ") + net.link(l).id;
    }
  }
  // Each distinct route the vehicles ask for, in the order of first use: by its edges' text
  // (as written, or a trip's found route's where some route is written out; identical texts
  // share a route) or, for trips without texts, by origin and destination. Its first vehicle
  // names it as SUMO does (by `text`, where given: its edges, for a named route of the same
  // edges). Then all of them read and planned at once, on the threads.
  std::vector<RouteRequest> requests;
  std::unordered_map<std::pair<std::string_view, VClassMask>, std::size_t, RouteKeyHash> by_text;
  std::map<std::pair<std::size_t, VClassMask>, std::size_t> by_trip;
  auto request = [&](const SumoVehicle& v, const SumoVType& vt, const std::vector<LinkId>* links,
                     std::string_view text) {
    const auto known = text.empty() ? route_name.end() : route_name.find(text);  // (empty: a trip without texts)
    std::string id = known != route_name.end() ? known->second : "!" + v.id;
    if (!route_ids.insert(id).second) {
      id += "#" + vt.vclass_name;
      route_ids.insert(id);
    }
    requests.push_back({std::move(id), links, text, vt.vclass});
  };
  constexpr std::size_t kNoRequest = std::numeric_limits<std::size_t>::max();  // a trip's edges are wrong
  std::vector<std::size_t> request_of(order.size(), kNoRequest);
  for (std::size_t q = 0; q < order.size(); ++q) {
    const SumoVehicle* v = order[q];
    const SumoVType& vt = s.demand.types[vtype[q]];
    std::string_view edges = v->edges;
    const std::vector<LinkId>* links = nullptr;
    if (edges.empty()) {
      if (!s.net.edge(v->from) || !s.net.edge(v->to)) continue;
      const std::size_t od = trip_index.at({v->from, v->to});
      if (trip_found[od].links.empty()) continue;
      links = &trip_found[od].links;
      if (!any_written) {
        const auto [it, fresh] = by_trip.try_emplace({od, vt.vclass}, requests.size());
        if (fresh) request(*v, vt, links, {});
        request_of[q] = it->second;
        continue;
      }
      edges = trip_text[od];
    }
    const auto [it, fresh] = by_text.try_emplace({edges, vt.vclass}, requests.size());
    if (fresh) request(*v, vt, links, edges);
    request_of[q] = it->second;
  }
  // (a load with any error stops below: the routes are those of the requests, in their order)
  std::vector<RouteProblem> problems = read_routes(s.net, router, requests, threads, out.routes);
  // The files' texts go before the plans are made, which then take the memory the network's
  // document left (docs/performance.md, "Fresh memory"): nothing reads the edges' texts after.
  by_text.clear();
  route_name.clear();
  raw.demand.texts.clear();
  plan_routes(planner, out.routes, threads, out.plans, problems);
  out.vehicles.reserve(order.size());  // (grown by doubling, its old buffers would stay unused)
  for (std::size_t q = 0; q < order.size(); ++q) {
    const SumoVehicle* v = order[q];
    const std::size_t type = vtype[q];
    const SumoVType& vt = s.demand.types[type];
    auto error = [&](std::string msg) { sink.error({v->file, v->line, 0, std::move(msg), ""}); };
    const std::size_t k = request_of[q];
    if (k == kNoRequest) {  // a trip the pre-pass found no route for: which of its edges is wrong
      const LinkId* from = s.net.edge(v->from);
      const LinkId* to = s.net.edge(v->to);
      if (!from || !to)
        error(fmt::format("trip '{}': edge '{}' does not exist", v->id, !from ? v->from : v->to));
      else
        error(fmt::format("trip '{}': edge '{}' cannot be reached from '{}'", v->id, v->to, v->from));
      continue;
    }
    // a route that cannot run is an error of each vehicle on it
    const auto problem = std::lower_bound(problems.begin(), problems.end(), k,
                                          [](const RouteProblem& p, std::size_t r) { return p.request < r; });
    if (problem != problems.end() && problem->request == k) {
      if (!problem->missing_edge.empty())
        error(fmt::format("vehicle '{}': route edge '{}' does not exist", v->id, problem->missing_edge));
      else
        error(fmt::format("vehicle '{}' (vClass {}): {}", v->id, vt.vclass_name, problem->plan_error));
      continue;
    }
    const RouteId route(static_cast<int>(k));
    const Route& rt = out.routes[route.index()];
    Departure d;
    if (!(v->depart >= 0.0 && v->depart / cfg.dt <= static_cast<double>(kMaxSteps))) {
      error(fmt::format("vehicle '{}': depart {} s is before 0 or past the last step a run may take ({} steps of {} s)",
                        v->id, v->depart, kMaxSteps, cfg.dt));
      continue;
    }
    d.step = static_cast<Step>(std::llround(v->depart / cfg.dt));
    d.cls = class_of[type];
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
    d.lane_choice = v->lane_choice;
    if (!stops_on_route(s, *v, rt, cfg.dt, sink, d.stops)) continue;
    d.pos = v->pos_mode;
    d.x = v->depart_pos;
    if (d.pos == DepartPos::kGiven && std::abs(d.x) > net.lane(first.lanes.front()).length) {
      // SUMO inserts such a vehicle at the lane end, with a warning
      raw.warnings.warn("departPos beyond",
                        {v->file, v->line, 0,
                         fmt::format("vehicle '{}': departPos {} is beyond edge '{}' ({:.2f} m); it enters at the "
                                     "edge's end",
                                     v->id, d.x, first.id, net.lane(first.lanes.front()).length),
                         ""});
      d.x = net.lane(first.lanes.front()).length;
    }
    if (v->depart_at_stop && !d.stops.empty() && d.stops.front().route_pos == 0) {
      d.pos = DepartPos::kGiven;  // departPos="stop": at the end of a stop on the first edge
      d.x = d.stops.front().pos;
    }
    d.speed = v->speed_mode;
    d.v = v->depart_speed;
    d.draw_key = sumo_seed(s).stream("depart", v->order).next_u64();
    d.speed_factor =
        v->speed_factor > 0.0 ? v->speed_factor : speed_factor(vt, sumo_seed(s).stream("speedFactor", v->order));
    ScenarioVehicle sv;
    sv.id = v->id;
    sv.origin = net.link(rt.links.front()).id;
    sv.destination = net.link(rt.links.back()).id;
    sv.mix = static_cast<std::int32_t>(type);
    sv.u = sumo_seed(s).stream("equipment", v->order).uniform();
    sv.w = sumo_seed(s).stream("class", v->order).uniform();
    sv.departure = std::move(d);
    out.vehicles.push_back(std::move(sv));
  }
  sink.collapse_repeats();
  sink.throw_if_any();
  out.end = s.config.end >= 0.0 ? static_cast<Step>(std::llround(s.config.end / cfg.dt)) : std::numeric_limits<Step>::max();
  out.warnings = std::move(raw.warnings);
  out.net = std::move(raw.net.net);
  return out;
}

}  // namespace psim
