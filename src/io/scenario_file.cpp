#include "io/scenario_file.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "core/diag.hpp"
#include "io/input_file.hpp"
#include "core/limits.hpp"
#include "io/toml_reader.hpp"

namespace psim {

namespace {


void read_network(TomlReader& r, const toml::table& root, NetworkSpec& net) {
  for (const toml::table* t : r.tables(root, "node")) {
    NodeSpec n;
    n.line = r.line(*t);
    r.keys(*t, {"id", "x", "y", "type", "radius", "major"}, "[[node]]");
    r.text(*t, "id", n.id, true, t);
    r.number(*t, "x", n.x);
    r.number(*t, "y", n.y);
    r.number(*t, "radius", n.radius);
    r.texts(*t, "major", n.major);
    std::string type = "priority";
    r.text(*t, "type", type);
    static const std::vector<std::pair<std::string, NodeKind>> kTypes = {
        {"priority", NodeKind::kPriority},        {"traffic_light", NodeKind::kTrafficLight},
        {"right_before_left", NodeKind::kRightBeforeLeft}, {"allway_stop", NodeKind::kAllwayStop},
        {"unregulated", NodeKind::kUnregulated}};
    bool known = false;
    std::vector<std::string> names;
    for (const auto& [name, kind] : kTypes) {
      names.push_back(name);
      if (name == type) n.kind = kind, known = true;
    }
    if (!known) {
      const Diagnostic d = unknown_name("node type", type, names);
      r.error(*t->get("type"), d.message, d.hint);
    }
    if (!n.major.empty() && n.kind != NodeKind::kPriority && n.kind != NodeKind::kTrafficLight)
      r.error(*t->get("major"), fmt::format("node '{}': 'major' applies to priority and traffic_light nodes", n.id));
    net.nodes.push_back(n);
  }
  for (const toml::table* t : r.tables(root, "link")) {
    LinkSpec l;
    l.line = r.line(*t);
    r.keys(*t, {"id", "from", "to", "lanes", "speed", "length", "pocket_lanes", "pocket_length", "priority"}, "[[link]]");
    r.text(*t, "id", l.id, true, t);
    r.text(*t, "from", l.from, true, t);
    r.text(*t, "to", l.to, true, t);
    r.integer(*t, "lanes", l.lanes);
    r.number(*t, "speed", l.speed);
    r.number(*t, "length", l.length);
    if (t->get("length") && !(l.length > 0.0))
      r.error(*t->get("length"), fmt::format("link '{}' has length {}; must be > 0 m", l.id, l.length));
    r.integer(*t, "pocket_lanes", l.pocket_lanes);
    r.number(*t, "pocket_length", l.pocket_length);
    r.integer(*t, "priority", l.priority);
    net.links.push_back(l);
  }
  for (const toml::table* t : r.tables(root, "connection")) {
    ConnectionSpec c;
    c.line = r.line(*t);
    r.keys(*t, {"from", "from_lane", "to", "to_lane", "dir"}, "[[connection]]");
    r.text(*t, "from", c.from, true, t);
    r.text(*t, "to", c.to, true, t);
    r.integer(*t, "from_lane", c.from_lane);
    r.integer(*t, "to_lane", c.to_lane);
    std::string dir;
    r.text(*t, "dir", dir);
    if (!dir.empty()) {
      if (dir.size() != 1 || std::string("slrtLR").find(dir[0]) == std::string::npos)
        r.error(*t->get("dir"), fmt::format("dir '{}' is not one of s, l, r, t, L, R", dir));
      else
        c.dir = dir[0];
    }
    net.connections.push_back(c);
  }
  for (const toml::table* t : r.tables(root, "signal")) {
    SignalSpec s;
    s.line = r.line(*t);
    r.keys(*t, {"node", "offset", "yellow", "all_red", "phase"}, "[[signal]]");
    r.text(*t, "node", s.node, true, t);
    r.number(*t, "offset", s.offset);
    r.number(*t, "yellow", s.yellow);
    r.number(*t, "all_red", s.all_red);
    for (const toml::table* p : r.tables(*t, "phase")) {
      PhaseSpec ph;
      ph.line = r.line(*p);
      r.keys(*p, {"duration", "state", "green", "permissive"}, "[[signal.phase]]");
      if (!p->get("duration")) r.error(*p, "a phase needs a 'duration' (s)");
      r.number(*p, "duration", ph.duration);
      r.text(*p, "state", ph.state);
      r.texts(*p, "green", ph.green);
      r.texts(*p, "permissive", ph.permissive);
      const bool movements = p->get("green") || p->get("permissive");
      if (p->get("state") && movements) r.error(*p, "a phase has either 'state' or 'green' / 'permissive', not both");
      if (!p->get("state") && !movements) r.error(*p, "a phase needs 'state', or 'green' and / or 'permissive'");
      s.phases.push_back(ph);
    }
    net.signals.push_back(s);
  }
}

void read_sim(TomlReader& r, const toml::table& root, ScenarioSpec& s) {
  if (const toml::table* t = r.table(root, "scenario")) {
    r.keys(*t, {"name", "dt", "end", "seed", "preset", "gridlock_time", "lookahead"}, "[scenario]");
    r.text(*t, "name", s.name);
    r.number(*t, "dt", s.dt);
    r.number(*t, "end", s.end);
    std::int64_t seed = static_cast<std::int64_t>(s.seed);
    r.integer_in(*t, "seed", seed, 0, kMaxSeed);
    s.seed = static_cast<std::uint64_t>(seed);
    r.text(*t, "preset", s.preset);
    r.number(*t, "gridlock_time", s.sim.gridlock_time);
    r.number(*t, "lookahead", s.sim.lookahead);
    const std::string bad_dt = step_length_error("dt =", s.dt, 1.0);
    if (!bad_dt.empty()) r.error(*t, bad_dt);
    if (!(s.end > 0.0 && s.end <= 1e7)) r.error(*t, fmt::format("end = {} s must be in (0, 1e7]", s.end));
    else if (bad_dt.empty())
      if (const std::string e = step_count_error(fmt::format("end = {} s", s.end), s.end, s.dt); !e.empty())
        r.error(*t, e);
    if (!(s.sim.gridlock_time > 0.0)) r.error(*t, "gridlock_time must be > 0 s");
  }
  s.sim.dt = s.dt;
  if (const toml::table* t = r.table(root, "equipment")) {
    r.keys(*t, {"base", "class", "share"}, "[equipment]");
    r.text(*t, "base", s.base_class);
    r.text(*t, "class", s.equipped_class);
    r.number(*t, "share", s.share);
    if (!(s.share >= 0.0 && s.share <= 100.0)) r.error(*t, fmt::format("share = {} must be in [0, 100] (%)", s.share));
  }
  if (const toml::table* t = r.table(root, "platoons")) {
    PlatoonConfig& pc = s.sim.platoons;
    r.keys(*t, {"enabled", "join_distance", "join_time_gap", "max_size", "split_distance", "info_delay", "leaving_time"},
           "[platoons]");
    r.boolean(*t, "enabled", pc.enabled);
    r.number(*t, "join_distance", pc.join_distance);
    r.number(*t, "join_time_gap", pc.join_time_gap);
    r.integer(*t, "max_size", pc.max_size);
    r.number(*t, "split_distance", pc.split_distance);
    r.number(*t, "info_delay", pc.info_delay);
    r.number(*t, "leaving_time", pc.leaving_time);
    if (const std::string e = check_config(pc); !e.empty()) r.error(*t, e);
  }
  if (const toml::table* t = r.table(root, "lane_change")) {
    LaneChangeConfig& lc = s.sim.lane_change;
    r.keys(*t, {"enabled", "politeness", "threshold", "b_safe", "interval", "cooldown", "mandatory_distance",
            "b_safe_mandatory", "force_after"},
           "[lane_change]");
    r.boolean(*t, "enabled", lc.enabled);
    r.number(*t, "politeness", lc.mobil.politeness);
    r.number(*t, "threshold", lc.mobil.threshold);
    r.number(*t, "b_safe", lc.mobil.b_safe);
    r.number(*t, "interval", lc.interval);
    r.number(*t, "cooldown", lc.cooldown);
    r.number(*t, "mandatory_distance", lc.mandatory_distance);
    r.number(*t, "b_safe_mandatory", lc.b_safe_mandatory);
    r.number(*t, "force_after", lc.force_after);
    if (const std::string e = check_config(lc); !e.empty()) r.error(*t, e);
  }
}

void read_traffic(TomlReader& r, const toml::table& root, ScenarioSpec& s) {
  for (const toml::table* t : r.tables(root, "demand")) {
    DemandSpec d;
    d.line = r.line(*t);
    r.keys(*t, {"from", "to", "route", "flow", "begin", "end", "share", "classes"}, "[[demand]]");
    r.text(*t, "from", d.from);
    r.text(*t, "to", d.to);
    r.texts(*t, "route", d.route);
    r.number(*t, "flow", d.flow);
    r.number(*t, "begin", d.begin);
    r.number(*t, "end", d.end);
    r.number(*t, "share", d.share);
    if (d.route.empty() && (d.from.empty() || d.to.empty()))
      r.error(*t, "a demand needs 'from' and 'to' links, or a 'route'");
    if (!d.route.empty() && (!d.from.empty() || !d.to.empty()))
      r.error(*t, "a demand has either 'from'/'to' or 'route', not both");
    if (!(d.flow > 0.0)) r.error(*t, fmt::format("flow = {} veh/h must be > 0", d.flow));
    if (!(d.begin >= 0.0 && d.end > d.begin)) r.error(*t, fmt::format("begin = {} s and end = {} s: need 0 <= begin < end", d.begin, d.end));
    if (t->get("share") && !(d.share >= 0.0 && d.share <= 100.0))
      r.error(*t->get("share"), fmt::format("share = {} must be in [0, 100] (%)", d.share));
    if (const toml::node* c = t->get("classes")) {
      // classes = { ordinary = 50, acc = 25, cacc = 25 }: weights of the row's classes
      if (const toml::table* ct = c->as_table()) {
        for (const auto& [k, v] : *ct) {
          const auto w = v.value<double>();
          if (!w || !std::isfinite(*w) || *w < 0.0)
            r.error(v, fmt::format("classes: the weight of '{}' must be a number >= 0", k.str()));
          else
            d.classes.emplace_back(std::string(k.str()), *w);
        }
        if (ct->empty()) r.error(*c, "classes: give at least one class and its weight");
      } else {
        r.error(*c, "'classes' must be a table of class weights, e.g. { ordinary = 50, acc = 25, cacc = 25 }");
      }
      if (t->get("share")) r.error(*c, "a demand has either 'share' or 'classes', not both");
    }
    s.demand.push_back(d);
  }
  for (const toml::table* t : r.tables(root, "detector")) {
    DetectorSpec d;
    d.line = r.line(*t);
    r.keys(*t, {"id", "link", "lane", "pos"}, "[[detector]]");
    r.text(*t, "id", d.id, true, t);
    r.text(*t, "link", d.link, true, t);
    r.integer(*t, "lane", d.lane);
    r.number(*t, "pos", d.pos);
    s.detectors.push_back(d);
  }
  for (const toml::table* t : r.tables(root, "report")) {
    ReportSpec rep;
    rep.line = r.line(*t);
    r.keys(*t, {"name", "from", "to"}, "[[report]]");
    r.text(*t, "name", rep.name, true, t);
    r.text(*t, "from", rep.from, true, t);
    r.text(*t, "to", rep.to, true, t);
    s.reports.push_back(rep);
  }
  if (const toml::table* t = r.table(root, "trajectories")) {
    TrajectorySpec& tr = s.trajectories;
    tr.line = r.line(*t);
    r.keys(*t, {"path", "begin", "end", "every"}, "[trajectories]");
    r.texts(*t, "path", tr.path);
    r.number(*t, "begin", tr.begin);
    r.number(*t, "end", tr.end);
    r.number(*t, "every", tr.every);
    if (tr.path.empty()) r.error(*t, "trajectories need a 'path' of links");
    if (!(tr.end > tr.begin) || !(tr.every > 0.0)) r.error(*t, "trajectories need begin < end and every > 0 s");
  }
}

}  // namespace

ScenarioSpec parse_scenario_toml(const std::string& text, const std::string& file) {
  const toml::table root = parse_toml(text, file);
  TomlReader r(file);
  r.keys(root, {"scenario", "equipment", "lane_change", "platoons", "node", "link", "connection", "signal", "demand", "detector",
                "report", "trajectories"},
         "the scenario file");
  ScenarioSpec s;
  s.file = file;
  s.network.file = file;
  read_sim(r, root, s);
  read_network(r, root, s.network);
  read_traffic(r, root, s);
  r.throw_if_any();
  return s;
}

ScenarioSpec read_scenario_file(const std::string& path) {
  const std::string text = read_input_file(path, "scenario file");
  return parse_scenario_toml(text, path);
}

}  // namespace psim
