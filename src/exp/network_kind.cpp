// Network runs as a sweep kind (docs/sweeps.md, "Network runs"): one run of a scenario file,
// an embedded scenario or a SUMO configuration with the given classes, equipment, platoon
// management, demand scale and seed, through the one run pipeline. A run of a sweep is the
// same run as `platoonsim run` with the same values: its demand seed is the scenario's (or
// `seed`) plus the replicate index. Metrics: the travel times of one report group by class,
// and the run's means and counts.
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "core/diag.hpp"
#include "core/strings.hpp"
#include "exp/experiment.hpp"
#include "io/results/network_outputs.hpp"
#include "run/load.hpp"
#include "run/pipeline.hpp"

namespace psim {

namespace {

using T = ParamDecl::Type;

const std::vector<std::string> kMetrics = {
    "mtt",           "std",          "trips",         "mtt_ordinary",   "std_ordinary",    "trips_ordinary",
    "mtt_equipped",  "std_equipped", "trips_equipped", "arrived",       "inserted",        "mean_duration",
    "mean_waiting",  "mean_time_loss", "mean_depart_delay", "collisions", "teleports",      "platoon_joins",
    "platoon_splits"};

LoadOptions load_options(const RunParams& p, int replicate) {
  LoadOptions o;
  o.classes.class_file = str(p, "classes");
  o.classes.overrides = split_list(str(p, "set"), ',');
  o.classes.preset = str(p, "preset");
  o.classes.flag = "set";
  o.demand_scale = num(p, "demand_scale");
  if (num(p, "seed") >= 0.0) o.seed = static_cast<std::uint64_t>(num(p, "seed"));
  o.seed_offset = static_cast<std::uint64_t>(replicate);
  if (num(p, "dt") > 0.0) o.dt = num(p, "dt");
  return o;
}

RunOptions run_options(const RunParams& p, const Scenario& s) {
  RunOptions o;
  o.equipment.share = num(p, "share");
  if (!str(p, "equipped").empty()) {
    o.equipment.equipped = parse_class_shares(str(p, "equipped"), s.classes, "equipped");
    o.equipment.text = str(p, "equipped");
  }
  const std::string& platoons = str(p, "platoons");
  o.platoons = platoons == "on" ? 1 : platoons == "off" ? 0 : -1;
  o.end = num(p, "end");
  o.record_path = str(p, "trajectories") == "on";
  return o;
}

// The report group the metrics are of: `report` by name, or the scenario's first.
const ReportSpec* report_of(const RunParams& p, const Scenario& s) {
  const std::string& name = str(p, "report");
  for (const ReportSpec& r : s.reports)
    if (name.empty() || r.name == name) return &r;
  if (name.empty()) return nullptr;
  std::vector<std::string> names;
  for (const ReportSpec& r : s.reports) names.push_back(r.name);
  throw InputError(unknown_name("report group", name, names));
}

ParamProblems check(const RunParams& p) {
  ParamProblems problems;
  auto add = [&](const std::string& key, const InputError& e) {
    for (const auto& d : e.diagnostics())
      problems.push_back({key, (d.file.empty() ? "" : d.file + (d.line > 0 ? fmt::format(":{}", d.line) : "") + ": ") +
                                   d.message + (d.hint.empty() ? "" : " (" + d.hint + ")")});
  };
  Scenario s;
  try {
    s = load_scenario(str(p, "scenario"), load_options(p, 0));
  } catch (const InputError& e) {
    add("scenario", e);
    return problems;
  }
  try {
    run_options(p, s);
  } catch (const InputError& e) {
    add("equipped", e);
  }
  try {
    report_of(p, s);
  } catch (const InputError& e) {
    add("report", e);
  }
  if (!str(p, "preset").empty()) {
    try {
      find_preset(str(p, "preset"));
    } catch (const InputError& e) {
      add("preset", e);
    }
  }
  return problems;
}

RunOutput run(const RunParams& p, const RunContext& ctx) {
  const Scenario s = load_scenario(str(p, "scenario"), load_options(p, ctx.replicate));
  const RunOptions opt = run_options(p, s);
  const RunResult r = run_scenario(s, opt);
  RunOutput out;
  // the report group's travel times by class, then the run's means and counts
  const ReportSpec* rep = report_of(p, s);
  const GroupStats g = rep ? group_stats(r, rep->from, rep->to) : GroupStats{};
  const TripMeans means = trip_means(r);
  std::int64_t joins = 0, splits = 0;
  for (const PlatoonEvent& e : r.platoon_events) (e.event == "join" ? joins : splits) += e.event != "abort";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto mtt = [&](const TravelStats& t) { return rep && t.trips > 0 ? t.mtt : nan; };
  auto sd = [&](const TravelStats& t) { return rep ? t.std : nan; };
  out.metrics = {mtt(g.all),
                 sd(g.all),
                 static_cast<double>(g.all.trips),
                 mtt(g.ordinary),
                 sd(g.ordinary),
                 static_cast<double>(g.ordinary.trips),
                 mtt(g.equipped),
                 sd(g.equipped),
                 static_cast<double>(g.equipped.trips),
                 static_cast<double>(r.arrived),
                 static_cast<double>(r.inserted),
                 means.trips ? means.duration : nan,
                 means.trips ? means.waiting_time : nan,
                 means.trips ? means.time_loss : nan,
                 means.trips ? means.depart_delay : nan,
                 static_cast<double>(r.collisions),
                 static_cast<double>(r.teleports),
                 static_cast<double>(joins),
                 static_cast<double>(splits)};
  if (ctx.save_trips) {
    out.files.emplace_back("trips.csv", trips_csv(r));
    out.files.emplace_back("summary.json", network_summary_json(r).dump(2) + "\n");
    if (r.platoons)
      for (auto& f : contents(platoon_files(r))) out.files.push_back(std::move(f));
  }
  if (ctx.save_trajectories)
    for (auto& f : contents(time_space_files(r))) out.files.push_back(std::move(f));
  return out;
}

double no_equilibrium(const RunParams&) { return std::numeric_limits<double>::quiet_NaN(); }

}  // namespace

ExperimentKind network_kind() {
  return {
      "network",
      "one run of a network scenario or SUMO configuration (docs/sweeps.md); metrics: travel times of a report "
      "group by class, the run's means and counts",
      {
          {"scenario", T::kString, std::string("arterial"), 0, 0, false, {},
           "scenario file (TOML), embedded scenario or SUMO configuration (.sumocfg)"},
          {"classes", T::kString, std::string(""), 0, 0, false, {}, "class file (docs/classes.md)"},
          {"set", T::kString, std::string(""), 0, 0, false, {}, "class overrides \"CLASS.PARAM=V, ...\""},
          {"preset", T::kString, std::string(""), 0, 0, false, {}, "IIDM exponent preset (\"\": the scenario's)"},
          {"share", T::kNumber, -1.0, -1.0, 100.0, false, {}, "percent of equipped vehicles (-1: the scenario's)"},
          {"equipped", T::kString, std::string(""), 0, 0, false, {},
           "equipped class or mix, e.g. cacc or acc=1,cacc=1 (\"\": the scenario's)"},
          {"platoons", T::kString, std::string("scenario"), 0, 0, false, {"scenario", "on", "off"},
           "platoon management"},
          {"demand_scale", T::kNumber, 1.0, 0.0, 100.0, false, {}, "every demand row's flow times this"},
          {"seed", T::kInteger, -1.0, -1.0, 9007199254740992.0, false, {},
           "demand seed (-1: the scenario's); the replicate index is added"},
          {"end", T::kNumber, -1.0, -1.0, 1e7, false, {}, "end of the run, s (-1: the scenario's)"},
          {"dt", T::kNumber, -1.0, -1.0, 1.0, false, {}, "step length, s (-1: the scenario's)"},
          {"report", T::kString, std::string(""), 0, 0, false, {}, "report group of the metrics (\"\": the first)"},
          {"trajectories", T::kString, std::string("off"), 0, 0, false, {"off", "on"},
           "record the scenario's time-space path"},
      },
      kMetrics,
      check,
      run,
      no_equilibrium,
  };
}

}  // namespace psim
