// platoonsim run SCENARIO --out DIR: one network scenario (issue 4; docs/scenarios.md).
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "core/diag.hpp"
#include "exp/network_output.hpp"
#include "exp/network_scenario.hpp"
#include "exp/scenarios.hpp"
#include "exp/sumo_scenario.hpp"

namespace psim::app {

namespace {

struct RunOptions {
  ClassOptions classes;
  std::string scenario, out;
  double share = -1.0;
  std::string equipped;
  bool json = false;
  bool no_trajectories = false;
  std::string platoons;
  bool fcd = false;
  double fcd_every = 1.0;
  double end = -1.0;
  const CLI::Option* preset = nullptr;
  const CLI::Option *fcd_option = nullptr, *end_option = nullptr;
  std::vector<const CLI::Option*> toml_only;  // options that only a TOML scenario takes
};

bool is_sumo_config(const std::string& path) {
  const std::string ext = ".sumocfg";
  return path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

void print_counts(const NetworkRunResult& r) {
  std::cout << fmt::format("trips: {} in the demand, {} inserted ({} delayed at entry), {} arrived, {} in the "
                           "network, {} waiting to enter, {} not yet due\n",
                           r.demand, r.inserted, r.delayed_insertions, r.arrived, r.in_network, r.waiting,
                           r.not_yet_due);
  std::cout << fmt::format("lane changes: {}; most vehicles at once: {}; collisions: {}; teleports: {}\n",
                           r.lane_changes, r.peak_vehicles, r.collisions, r.teleports);
}

// platoonsim run path/run.sumocfg --out DIR: the SUMO files as they are (issue 6).
int run_sumo(RunOptions& o) {
  for (const CLI::Option* opt : o.toml_only)
    if (opt->count() > 0)
      throw InputError(fmt::format("{} applies to TOML scenarios, not to a SUMO configuration", opt->get_name()));
  const SumoScenario s = load_sumo_scenario(o.scenario);
  std::cerr << s.warnings.format();
  std::unique_ptr<OutputDir> out;
  if (!o.out.empty()) out = std::make_unique<OutputDir>(o.out);
  SumoRunOptions opt;
  opt.end = o.end;
  if (o.fcd) {
    if (!out) throw InputError("--fcd needs --out DIR");
    opt.fcd = &out->open("fcd.xml");
    opt.fcd_every = o.fcd_every;
  }
  const NetworkRunResult r = run_sumo_scenario(s, opt);
  if (out) {
    write_network_outputs(*out, r, {});
    out->write("warnings.txt", s.warnings.format());
    out->commit();
  }
  if (o.json) {
    std::cout << network_summary_json(r).dump(2) << "\n";
    return 0;
  }
  const TripMeans m = trip_means(r);
  std::cout << fmt::format("{}: {:.0f} s simulated in {:.2f} s ({:.1f} M vehicle-updates/s)\n", r.scenario, r.sim_time,
                           r.wall_s, r.wall_s > 0 ? 1e-6 * static_cast<double>(r.vehicle_updates) / r.wall_s : 0.0);
  print_counts(r);
  std::cout << fmt::format("arrived trips: route length {:.2f} m, speed {:.2f} m/s, duration {:.2f} s, waiting {:.2f} s, "
                           "time loss {:.2f} s, depart delay {:.2f} s\n",
                           m.route_length, m.speed, m.duration, m.waiting_time, m.time_loss, m.depart_delay);
  if (out) std::cout << "wrote " << o.out << "/tripinfo.xml, trips.csv, summary.json and the other outputs\n";
  return 0;
}

int run(RunOptions& o) {
  if (is_sumo_config(o.scenario)) return run_sumo(o);
  for (const CLI::Option* opt : {o.fcd_option, o.end_option})
    if (opt->count() > 0) throw InputError(fmt::format("{} applies to SUMO configurations (.sumocfg)", opt->get_name()));
  const ScenarioSpec spec = load_network_scenario(o.scenario);
  if (o.preset->count() == 0) o.classes.preset = spec.preset;
  const ClassTable classes = o.classes.build();
  if (!o.equipped.empty()) classes.find(o.equipped);
  std::unique_ptr<OutputDir> out;
  if (!o.out.empty()) out = std::make_unique<OutputDir>(o.out);
  NetworkRunOptions opt;
  opt.share = o.share;
  opt.equipped_class = o.equipped;
  opt.record_trajectories = !o.no_trajectories;
  if (o.platoons == "on") opt.platoons = 1;
  else if (o.platoons == "off") opt.platoons = 0;
  else if (!o.platoons.empty()) throw InputError(unknown_name("--platoons value", o.platoons, {"on", "off"}));
  const NetworkRunResult r = run_network(spec, classes, opt);
  if (out) {
    write_network_outputs(*out, r, spec.reports);
    out->commit();
  }
  if (o.json) {
    std::cout << network_summary_json(r).dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("scenario {}: {} % {} vehicles, {:.0f} s simulated in {:.2f} s ({:.1f} M vehicle-updates/s)\n",
                           r.scenario, r.share, r.equipped_class, r.sim_time, r.wall_s,
                           r.wall_s > 0 ? 1e-6 * static_cast<double>(r.vehicle_updates) / r.wall_s : 0.0);
  print_counts(r);
  for (const ReportSpec& rep : spec.reports) {
    const GroupStats g = group_stats(r, rep.from, rep.to);
    std::cout << fmt::format("{} ({} -> {}): ", rep.name, rep.from, rep.to);
    for (const auto& [name, s] : {std::pair{"ordinary", g.ordinary}, {"equipped", g.equipped}, {"all", g.all}})
      std::cout << fmt::format("{} {} trips, MTT {:.1f} s, STD {:.1f} s; ", name, s.trips, s.mtt, s.std);
    std::cout << "\n";
  }
  if (out) std::cout << "wrote " << o.out << "/{trips,route_stats,class_stats,reports,detectors,detector_counts,link_counts}.csv, tripinfo.xml, summary.json\n";
  return 0;
}

}  // namespace

Handler setup_run(CLI::App& sub) {
  auto o = std::make_shared<RunOptions>();
  sub.add_option("scenario", o->scenario,
                 "scenario file (TOML), a SUMO configuration (.sumocfg), or an embedded scenario: arterial")
      ->required();
  o->classes.add_to(sub, false);
  o->preset = sub.get_option("--preset");
  sub.add_option("--out", o->out, "directory for trips.csv and the other outputs (docs/outputs.md)");
  sub.add_option("--share", o->share, "percent of equipped vehicles, 0-100 (default: the scenario's)")
      ->check(CLI::Range(0.0, 100.0));
  sub.add_option("--equipped", o->equipped, "class of the equipped vehicles: acc | cacc (default: the scenario's)");
  sub.add_option("--platoons", o->platoons, "platoon management: on | off (default: the scenario's [platoons])");
  sub.add_flag("--no-trajectories", o->no_trajectories, "do not record the time-space path");
  sub.add_flag("--json", o->json, "print one JSON summary object");
  o->fcd_option = sub.add_flag("--fcd", o->fcd, "SUMO runs: also write SUMO's FCD output, DIR/fcd.xml");
  sub.add_option("--fcd-period", o->fcd_every, "SUMO runs: s between two FCD records (default 1)")
      ->check(CLI::PositiveNumber);
  o->end_option = sub.add_option("--end", o->end, "SUMO runs: end of the run, s (default: the configuration's end)")
      ->check(CLI::NonNegativeNumber);
  for (const char* name : {"--share", "--equipped", "--platoons", "--no-trajectories", "--preset"})
    o->toml_only.push_back(sub.get_option(name));
  return [o] { return run(*o); };
}

}  // namespace psim::app
