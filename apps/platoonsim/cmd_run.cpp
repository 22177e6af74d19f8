// platoonsim run SCENARIO --out DIR: one scenario file, embedded scenario or SUMO configuration
// through the one run pipeline (docs/scenarios.md, docs/sumo.md); its outputs (docs/outputs.md).
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <set>

#include "command.hpp"
#include "core/diag.hpp"
#include "core/workers.hpp"
#include "io/results/network_outputs.hpp"
#include "run/from_sumo.hpp"
#include "run/fcd.hpp"
#include "run/observers.hpp"

namespace psim::app {

namespace {

// s of simulated time between two renumberings of the vehicles in lane order (docs/engine.md,
// "Vehicles in lane order"; the interval measured in docs/performance.md)
constexpr double kRenumberEvery = 20.0;

struct RunCommand {
  ScenarioOptions scenario_options;
  std::string scenario, out;
  bool json = false;
  bool no_trajectories = false;
  bool fcd = false;
  bool keep_other_files = false;
  FcdOptions fcd_options;
  std::string fcd_format = "both";
  double end = -1.0;
  int threads = 0;  // 0: the machine's
  bool phase_times = false;
  const CLI::Option* fcd_period_option = nullptr;
  const CLI::Option* fcd_begin_option = nullptr;
  const CLI::Option* fcd_end_option = nullptr;
  const CLI::Option* fcd_format_option = nullptr;
  const CLI::Option* no_trajectories_option = nullptr;
};

void print_counts(const RunResult& r) {
  std::cout << fmt::format("trips: {} in the demand, {} inserted ({} delayed at entry), {} arrived, {} in the "
                           "network, {} waiting to enter, {} not yet due\n",
                           r.demand, r.inserted, r.delayed_insertions, r.arrived, r.in_network, r.waiting,
                           r.not_yet_due);
  std::cout << fmt::format("lane changes: {}; most vehicles at once: {}; collisions: {}; teleports: {}\n",
                           r.lane_changes, r.peak_vehicles, r.collisions, r.teleports);
}

// A SUMO run's vehicles follow their vTypes; --classes and --set change the platoonsim classes,
// which only vehicles equipped by --share or vTypes naming a platoonsim class use. Say so when
// the flags change no vehicle of this run, instead of ignoring them silently.
std::string unused_class_flags(const Scenario& s, const RunOptions& opt, const ClassOptions& flags) {
  if (flags.class_file.empty() && flags.overrides.empty()) return "";
  std::set<std::string> used;
  for (const ClassChoice& c : vehicle_classes(s, opt.equipment)) used.insert(s.classes[c.cls].name);
  std::string out;
  for (const std::string& o : flags.overrides) {
    const std::string cls = o.substr(0, o.find('.'));
    if (!used.count(cls))
      out += fmt::format("warning: --set {}: no vehicle of this SUMO run is of class '{}', so it changes nothing "
                         "(vehicles follow their vTypes unless equipped by --share; docs/sumo.md)\n",
                         o, cls);
  }
  if (!flags.class_file.empty()) {
    bool any = false;
    for (const VehicleClassSpec& c : class_specs(flags.source())) any = any || used.count(c.name) > 0;
    if (!any)
      out += fmt::format("warning: --classes {}: no vehicle of this SUMO run is of a platoonsim class, so it changes "
                         "nothing (vehicles follow their vTypes unless equipped by --share; docs/sumo.md)\n",
                         flags.class_file);
  }
  return out;
}

int run(RunCommand& o) {
  const bool sumo = is_sumo_config(o.scenario);
  if (sumo && o.no_trajectories_option->count() > 0)
    throw InputError("--no-trajectories applies to TOML scenarios (a SUMO configuration has no time-space path)");
  if (!o.fcd && (o.fcd_period_option->count() || o.fcd_begin_option->count() || o.fcd_end_option->count() ||
                 o.fcd_format_option->count()))
    throw InputError("--fcd-period, --fcd-begin, --fcd-end and --fcd-format go with --fcd");
  if (o.fcd_options.end < o.fcd_options.begin)
    throw InputError(fmt::format("--fcd-end {} is before --fcd-begin {}", o.fcd_options.end, o.fcd_options.begin));
  const int threads = o.threads > 0 ? o.threads : default_threads();
  const Scenario s = o.scenario_options.load(o.scenario, threads);
  if (sumo) std::cerr << s.warnings.format();
  RunOptions opt = o.scenario_options.run_options(s);
  opt.record_path = !o.no_trajectories;
  opt.end = o.end;
  opt.keep_partial = true;
  opt.threads = threads;
  opt.renumber_every = kRenumberEvery;
  opt.phase_times = o.phase_times;
  const std::string class_warnings = sumo ? unused_class_flags(s, opt, o.scenario_options.classes) : "";
  std::cerr << class_warnings;
  std::unique_ptr<OutputDir> out;
  if (!o.out.empty()) {
    ManifestOptions m = run_manifest("run " + o.scenario, o.keep_other_files);
    m.may_write = network_file_names();
    out = std::make_unique<OutputDir>(o.out, m);
  }
  std::unique_ptr<FcdObserver> fcd;
  const RunDemand names(s, {});
  if (o.fcd) {
    if (!out) throw InputError("--fcd needs --out DIR");
    const double steps = o.fcd_options.period / s.config.dt;
    if (steps < 1.0 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-6)
      throw InputError(fmt::format("--fcd-period {} s must be a multiple of the step, {} s", o.fcd_options.period,
                                   s.config.dt));
    const bool xml = o.fcd_format != "npz", npz = o.fcd_format != "xml";
    fcd = std::make_unique<FcdObserver>(
        xml ? &out->open("fcd.xml") : nullptr, npz ? &out->open("fcd.npz") : nullptr,
        [&names](std::int32_t trip, std::size_t) { return names.name(trip); }, o.fcd_options);
    out->write("network.json", network_geometry_json(s.net));
  }
  std::vector<Observer*> extra;
  if (fcd) extra.push_back(fcd.get());
  const RunResult r = run_scenario(s, opt, extra);
  if (out) {
    write_network_outputs(*out, r, s.reports, threads);
    if (sumo) out->write("warnings.txt", s.warnings.format() + class_warnings);
    out->commit(r.status);
  }
  if (r.status != "complete") {
    std::cerr << fmt::format("platoonsim: the run stopped at t = {} s ({}): {}\n", r.sim_time, r.status, r.stop_message);
    if (out)
      std::cerr << fmt::format("platoonsim: {} holds what it recorded up to then; summary.json and manifest.json say "
                               "\"status\": \"{}\"\n",
                               o.out, r.status);
    return 1;
  }
  if (o.json) {
    std::cout << network_summary_json(r).dump(2) << "\n";
    return 0;
  }
  const double rate = r.wall_s > 0 ? 1e-6 * static_cast<double>(r.vehicle_updates) / r.wall_s : 0.0;
  if (sumo)
    std::cout << fmt::format("{}: {:.0f} s simulated in {:.2f} s ({:.1f} M vehicle-updates/s)\n", r.scenario,
                             r.sim_time, r.wall_s, rate);
  else
    std::cout << fmt::format("scenario {}: {} % {} vehicles, {:.0f} s simulated in {:.2f} s ({:.1f} M vehicle-updates/s)\n",
                             r.scenario, r.share, r.equipped_class, r.sim_time, r.wall_s, rate);
  print_counts(r);
  if (sumo) {
    const TripMeans m = trip_means(r);
    std::cout << fmt::format("arrived trips: route length {:.2f} m, speed {:.2f} m/s, duration {:.2f} s, waiting {:.2f} s, "
                             "time loss {:.2f} s, depart delay {:.2f} s\n",
                             m.route_length, m.speed, m.duration, m.waiting_time, m.time_loss, m.depart_delay);
    if (out) std::cout << "wrote " << o.out << "/tripinfo.xml, trips.csv, summary.json and the other outputs\n";
    return 0;
  }
  for (const ReportSpec& rep : s.reports) {
    const GroupStats g = group_stats(r, rep.from, rep.to);
    std::cout << fmt::format("{} ({} -> {}): ", rep.name, rep.from, rep.to);
    for (const auto& [name, st] : {std::pair{"ordinary", g.ordinary}, {"equipped", g.equipped}, {"all", g.all}})
      std::cout << fmt::format("{} {} trips, MTT {:.1f} s, STD {:.1f} s; ", name, st.trips, st.mtt, st.std);
    std::cout << "\n";
  }
  if (out)
    std::cout << "wrote " << o.out
              << "/{trips,route_stats,class_stats,reports,detectors,detector_counts,link_counts}.csv, tripinfo.xml, "
                 "summary.json\n";
  return 0;
}

}  // namespace

Handler setup_run(CLI::App& sub) {
  auto o = std::make_shared<RunCommand>();
  sub.add_option("scenario", o->scenario,
                 "scenario file (TOML), a SUMO configuration (.sumocfg), or an embedded scenario: arterial")
      ->required();
  o->scenario_options.add_to(sub);
  sub.add_option("--out", o->out, "directory for trips.csv and the other outputs (docs/outputs.md)");
  o->no_trajectories_option = sub.add_flag("--no-trajectories", o->no_trajectories, "do not record the time-space path");
  sub.add_flag("--json", o->json, "print one JSON summary object");
  add_keep_other_files(sub, o->keep_other_files);
  sub.add_flag("--fcd", o->fcd,
               "also write every vehicle at every record: DIR/fcd.xml (SUMO's FCD), DIR/fcd.npz (columns for numpy "
               "and the viewer) and DIR/network.json (lane shapes); docs/outputs.md");
  o->fcd_period_option = sub.add_option("--fcd-period", o->fcd_options.period, "s between two FCD records (default 1)")
                             ->check(finite_in(0.0, 86400.0, true));
  o->fcd_begin_option = sub.add_option("--fcd-begin", o->fcd_options.begin, "first time recorded, s (default 0)")
                            ->check(finite_in(0.0, 1e9));
  o->fcd_end_option = sub.add_option("--fcd-end", o->fcd_options.end, "last time recorded, s (default: the end)")
                          ->check(finite_in(0.0, 1e9));
  o->fcd_format_option =
      sub.add_option("--fcd-format", o->fcd_format, "both (default), npz (fcd.npz only) or xml (SUMO's fcd.xml only)")
          ->check(CLI::IsMember({"both", "npz", "xml"}));
  sub.add_option("--end", o->end, "end of the run, s (default: the scenario's or configuration's end)")
      ->check(finite_in(0.0, 1e9));
  sub.add_option("--threads", o->threads,
                 "threads of the step and of routing trips (default: all cores); the outputs are the same for any number "
                 "(docs/engine.md)")
      ->check(whole_in(1, 1024));
  sub.add_flag("--phase-times", o->phase_times,
               "add the step loop's wall time per phase of the step to summary.json (phase_s; docs/scenarios.md)");
  return [o] { return run(*o); };
}

}  // namespace psim::app
