#include "report/reproduce.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/diag.hpp"
#include "exp/equilibrium_table.hpp"
#include "exp/runner.hpp"
#include "io/results/network_outputs.hpp"
#include "io/scenario_sources.hpp"
#include "exp/table4.hpp"
#include "io/csv.hpp"
#include "io/output_dir.hpp"

namespace psim {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct SweepResult {
  Plan plan;
  SweepOutcome outcome;
};

// The summary of the case whose parameters have the given text values (nullptr if none).
const CaseSummary* find_case(const SweepResult& r, const std::map<std::string, std::string>& want) {
  for (const auto& c : r.outcome.cases) {
    bool ok = true;
    for (const auto& [k, v] : want) {
      auto it = c.spec->params.find(k);
      ok = ok && it != c.spec->params.end() && to_text(it->second) == v;
    }
    if (ok) return &c;
  }
  return nullptr;
}

// The paper's value for a case: the [[paper]] entry whose parameters all match.
double paper_value(const Plan& plan, const CaseSpec& c) {
  for (const auto& entry : plan.spec.paper) {
    bool ok = true;
    for (const auto& [k, l] : entry)
      if (k != "value") ok = ok && c.params.count(k) && to_text(c.params.at(k)) == to_text(l.value);
    if (ok) return std::get<double>(entry.at("value").value);
  }
  return std::nan("");
}

std::string cell(double v) { return std::isnan(v) ? "-" : fmt::format("{:g}", v); }

const char* kPresets[] = {"paper-table", "paper-printed"};

struct Report {
  std::string md;
  void line(const std::string& s = "") { md += s + "\n"; }
};

void table2_section(Report& r, const SweepResult& t2, std::ostream& csv) {
  CsvWriter w(csv);
  w.header({"preset", "a_max", "downstream", "count", "paper", "equilibrium"});
  int matches[2] = {0, 0}, cells = 0;
  r.line("## Table 2: vehicles through the stop bar in the first minute (all ordinary, IIDM)");
  r.line();
  r.line("| a_max (m/s²) | downstream | paper | paper-table (δ1=8, δ2=4) | paper-printed (δ1=4, δ2=8) |");
  r.line("|---|---|---|---|---|");
  for (double a : {0.8, 1.5, 2.5})
    for (const char* d : {"free", "red"}) {
      double ours[2];
      double paper = std::nan("");
      for (int p = 0; p < 2; ++p) {
        const CaseSummary* c = find_case(t2, {{"preset", kPresets[p]}, {"a_max", fmt::format("{}", a)}, {"downstream", d}});
        ours[p] = c ? c->stats.median : std::nan("");
        if (c) {
          paper = paper_value(t2.plan, *c->spec);
          w.row(std::string(kPresets[p]), a, std::string(d), ours[p], paper, c->equilibrium);
          matches[p] += ours[p] == paper;
        }
      }
      ++cells;
      r.line(fmt::format("| {} | {} | {} | {} | {} |", a, d, cell(paper), cell(ours[0]), cell(ours[1])));
    }
  r.line();
  r.line(fmt::format("**Finding.** With the exponents as printed in the paper (δ1 = 4, δ2 = 8) {} of {} cells match "
                     "Table 2; with the two swapped (δ1 = 8, δ2 = 4, preset `paper-table`) {} of {} match. "
                     "The paper's Table 2 was evidently computed with the swapped exponents.",
                     matches[1], cells, matches[0], cells));
  r.line();
}

void mixed_section(Report& r, const SweepResult& mq) {
  r.line("## Mixed queues (Section 4): vehicles per minute against the share of ACC / CACC");
  r.line();
  r.line("Median over random queues (each vehicle equipped independently), with [q1, q3] and (min–max); "
         "0 % and 100 % are deterministic (one run). Equilibrium: eq. 15 (free) and eq. 16 (red, Δ = 300 m, k = 1).");
  r.line();
  r.line("| downstream | equipped | share | runs | paper-table | paper-printed | equilibrium |");
  r.line("|---|---|---|---|---|---|---|");
  for (const char* d : {"free", "red"})
    for (const char* e : {"acc", "cacc"})
      for (double p : {0, 10, 25, 50, 75, 90, 100}) {
        std::string cols[2];
        double eq = std::nan("");
        std::size_t runs = 0;
        for (int k = 0; k < 2; ++k) {
          const CaseSummary* c = find_case(mq, {{"preset", kPresets[k]}, {"downstream", d}, {"equipped", e},
                                                {"penetration", fmt::format("{}", p)}});
          if (!c) continue;
          const Summary& s = c->stats;
          cols[k] = fmt::format("{:g} [{:g}, {:g}] ({:g}–{:g})", s.median, s.q1, s.q3, s.min, s.max);
          eq = c->equilibrium;
          runs = s.n;
        }
        if (runs) r.line(fmt::format("| {} | {} | {:g} % | {} | {} | {} | {:.2f} |", d, e, p, runs, cols[0], cols[1], eq));
      }
  r.line();
}

void interleave_section(Report& r, const SweepResult& il, std::ostream& csv) {
  CsvWriter w(csv);
  w.header({"preset", "downstream", "pattern", "count", "equilibrium"});
  r.line("## Interleaving check (Section 4)");
  r.line();
  r.line("The paper: 50 % CACC interleaved with ordinary vehicles gains nothing over 50 % ACC, because a CACC vehicle "
         "behind an ordinary one drives as ACC.");
  r.line();
  r.line("| preset | downstream | O,C,O,C,… | O,A,O,A,… | O,O,C,C,… | O,O,A,A,… | O,C = O,A? |");
  r.line("|---|---|---|---|---|---|---|");
  for (const char* p : kPresets)
    for (const char* d : {"free", "red"}) {
      double v[4];
      const char* patterns[] = {"O,C", "O,A", "O,O,C,C", "O,O,A,A"};
      for (int k = 0; k < 4; ++k) {
        const CaseSummary* c = find_case(il, {{"preset", p}, {"downstream", d}, {"pattern", patterns[k]}});
        v[k] = c ? c->stats.median : std::nan("");
        if (c) w.row(std::string(p), std::string(d), std::string(patterns[k]), v[k], c->equilibrium);
      }
      r.line(fmt::format("| {} | {} | {} | {} | {} | {} | {} |", p, d, cell(v[0]), cell(v[1]), cell(v[2]), cell(v[3]),
                         v[0] == v[1] ? "yes" : "no"));
    }
  r.line();
}

void claim_section(Report& r, const SweepResult& mq, std::ostream& csv) {
  CsvWriter w(csv);
  w.header({"preset", "downstream", "count_0", "median_cacc_50", "gain_percent", "equilibrium_gain_percent"});
  r.line("## The paper's claim: \"at 50 % CACC, 24 to 44 % more intersection throughput\"");
  r.line();
  r.line("Gain of the median count at 50 % CACC over the all-ordinary queue (0 %), by downstream condition.");
  r.line();
  r.line("| preset | downstream | 0 % | 50 % CACC (median) | gain | equilibrium gain (eqs. 15-16) |");
  r.line("|---|---|---|---|---|---|");
  double lo = 1e9, hi = -1e9;
  for (const char* p : kPresets)
    for (const char* d : {"free", "red"}) {
      const CaseSummary* zero = find_case(mq, {{"preset", p}, {"downstream", d}, {"equipped", "cacc"}, {"penetration", "0"}});
      const CaseSummary* half = find_case(mq, {{"preset", p}, {"downstream", d}, {"equipped", "cacc"}, {"penetration", "50"}});
      if (!zero || !half) continue;
      const double gain = 100.0 * (half->stats.median / zero->stats.median - 1.0);
      const double eq_gain = 100.0 * (half->equilibrium / zero->equilibrium - 1.0);
      w.row(std::string(p), std::string(d), zero->stats.median, half->stats.median, gain, eq_gain);
      r.line(fmt::format("| {} | {} | {:g} | {:g} | {:+.1f} % | {:+.1f} % |", p, d, zero->stats.median, half->stats.median,
                         gain, eq_gain));
      lo = std::min(lo, gain);
      hi = std::max(hi, gain);
    }
  r.line();
  if (lo <= hi)
    r.line(fmt::format("**Our numbers:** {:+.1f} % to {:+.1f} % at 50 % CACC (paper: +24 % to +44 %): {}.", lo, hi,
                       (lo >= 24.0 && hi <= 44.0) ? "within the paper's range"
                       : (hi < 24.0 || lo > 44.0) ? "outside the paper's range"
                                                  : "overlapping the paper's range but not inside it"));
  r.line();
}

struct Figure {
  const char* file;
  const char* caption;
};

const Figure kFigures[] = {
    {"fig2_trajectories", "Trajectories, speeds and accelerations of the first ten vehicles: free road (left), red light at 300 m (right); paper Fig. 2."},
    {"fig3_models", "Stop-bar detector: flow, gap, speed and acceleration per vehicle under each car-following model, free road; paper Fig. 3."},
    {"fig4_amax", "Stop-bar flows for a_max = 0.8, 1.5 and 2.5 m/s², free road (left) and red light (right); paper Fig. 4."},
    {"fig5_penetration_free", "Stop-bar measurements at 0, 50 and 100 % ACC and CACC, free road; paper Fig. 5."},
    {"fig6_penetration_red", "Stop-bar measurements at 0, 50 and 100 % ACC and CACC, red light at 300 m; paper Fig. 6."},
    {"fig8_arterial_travel_times", "Travel times on the west-to-east through route of the arterial by share of ACC (left) and CACC (right), ordinary and equipped vehicles; the distributions behind Table 4."},
    {"fig9_timespace", "Time-space diagram of the west-to-east direction of the arterial at 50 % CACC, with the through signal state at each stop line (green, yellow, red)."},
    {"fig10_platoons", "Platoon management: stop-bar counts with the CACC law alone and with platoons on the queue (left); platoon events by kind and cause on the arterial (middle); platoons of each size over time on the arterial at 50 % CACC (right)."},
    {"fig7_throughput", "Vehicles per minute against the ACC (top) / CACC (bottom) share, free road (left) and red light (right): median and quartiles of 100 random queues, with the equilibrium curve of eqs. 15-16; paper Fig. 7."},
};

}  // namespace

namespace {

// Issue 5 on the queue: the CACC law alone against platoon management, same queues.
void platoon_section(Report& r, const SweepResult& pl) {
  r.line("## Platoon management on the queue (issue 5)");
  r.line();
  r.line("Vehicles through the stop bar in the first minute, median over 100 random queues (one at 100 %), with "
         "the CACC law alone and with platoon management (leaders with ACC parameters, max 8 vehicles, leader "
         "information without delay; docs/platoons.md). The same queues in both columns.");
  r.line();
  r.line("| downstream | CACC share | CACC law | with platoons |");
  r.line("|---|---|---|---|");
  for (const char* d : {"free", "red"})
    for (const char* p : {"25", "50", "75", "100"}) {
      const CaseSummary* off = find_case(pl, {{"downstream", d}, {"penetration", p}, {"platoons", "off"}});
      const CaseSummary* on = find_case(pl, {{"downstream", d}, {"penetration", p}, {"platoons", "on"}});
      if (off && on) r.line(fmt::format("| {} | {} % | {:g} | {:g} |", d, p, off->stats.median, on->stats.median));
    }
  r.line();
}

void table4_section(Report& r, OutputDir& out, const Table4& t) {
  {
    CsvWriter w(out.open("table4.csv"));
    w.header({"equipped", "share", "class", "trips", "mtt", "std", "paper_mtt", "paper_std"});
    for (const Table4Row& row : t.rows)
      w.row(row.equipped, row.share, row.cls, row.trips, row.mtt, row.std, row.paper_mtt, row.paper_std);
  }
  {
    CsvWriter w(out.open("platoon_events.csv"));
    w.header({"share", "replicate", "t", "event", "cause", "vehicle", "platoon", "size_ahead", "size_behind"});
    for (const Table4Case& c : t.cases)
      for (const PlatoonEvent& e : c.result.platoon_events)
        w.row(c.share, c.replicate, e.t, e.event, e.cause, e.vehicle.value, e.platoon, e.size_ahead, e.size_behind);
    for (const Table4Case& c : t.cases) {
      if (c.equipped != "cacc-platoon" || c.share != 50.0 || c.replicate != 0) continue;
      write_platoon_sizes(out.open("arterial_platoon_sizes.csv"), c.result);
    }
    CsvWriter z(out.open("arterial_platoon_crossings.csv"));
    z.header({"share", "replicate", "node", "vehicles", "in_platoon"});
    for (const Table4Case& c : t.cases) {
      if (!c.result.platoons) continue;
      for (const NodeCrossings& n : crossings_by_node(c.result))
        z.row(c.share, c.replicate, n.node, n.vehicles, n.in_platoon);
    }
  }
  for (const Table4Case& c : t.cases) {
    const std::string stem =
        fmt::format("arterial_{{}}_{}_{:g}_r{}", c.share > 0 ? c.equipped : "none", c.share, c.replicate);
    out.write(fmt::format(fmt::runtime(stem), "trips") + ".csv", trips_csv(c.result));
    out.write(fmt::format(fmt::runtime(stem), "summary") + ".json", network_summary_json(c.result).dump(2) + "\n");
    if (c.result.trajectories.empty()) continue;
    CsvWriter w(out.open("arterial_timespace.csv"));
    w.header({"t", "trip", "class", "pos", "v"});
    for (const TrajectoryPoint& p : c.result.trajectories) w.row(p.t, p.trip, p.cls, p.pos, p.v);
    CsvWriter g(out.open("arterial_timespace_signals.csv"));
    g.header({"t", "node", "pos", "state"});
    for (const SignalSample& s : c.result.signals) g.row(s.t, s.node, s.pos, std::string(1, s.state));
  }
  r.line("## Table 4: travel time on the west-to-east through route of the arterial (Section 5)");
  r.line();
  r.line("`scenarios/arterial/` (13 signalized intersections over 6.4 km; its README gives every number). Every share "
         "inserts the same vehicles at the same times; only the class differs, and equipment is nested across shares. "
         "CACC is the CACC law alone; CACC + platoons adds platoon management (docs/platoons.md). MTT and STD in "
         "seconds; paper values in parentheses.");
  r.line();
  r.line("| share | class | trips | ACC MTT | ACC STD | CACC MTT | CACC STD | CACC + platoons MTT | CACC + platoons STD |");
  r.line("|---|---|---|---|---|---|---|---|---|");
  auto row_of = [&](const std::string& e, double share, const std::string& cls) -> const Table4Row* {
    for (const Table4Row& row : t.rows)
      if (row.equipped == e && row.share == share && row.cls == cls) return &row;
    return nullptr;
  };
  for (const Table4Row& a : t.rows) {
    if (a.equipped != "acc") continue;
    const Table4Row* c = row_of("cacc", a.share, a.cls);
    const Table4Row* p = row_of("cacc-platoon", a.share, a.cls);
    if (a.share == 0.0) p = row_of("cacc", 0.0, a.cls);  // no CACC vehicles: the same run
    if (!c || !p) continue;
    r.line(fmt::format("| {:g} % | {} | {} | {:.0f} ({}) | {:.0f} ({}) | {:.0f} ({}) | {:.0f} ({}) | {:.0f} ({}) | {:.0f} ({}) |",
                       a.share, a.cls, a.trips, a.mtt, cell(a.paper_mtt), a.std, cell(a.paper_std), c->mtt,
                       cell(c->paper_mtt), c->std, cell(c->paper_std), p->mtt, cell(p->paper_mtt), p->std,
                       cell(p->paper_std)));
  }
  r.line();
  r.line("The paper's CACC columns stand beside both of ours: its CACC vehicles formed platoons.");
  r.line();
  {
    std::string line;
    for (const Table4Case& c : t.cases) {
      if (!c.result.platoons || c.replicate != 0) continue;
      std::size_t inside = 0, joins = 0, splits = 0;
      for (const PlatoonCrossing& x : c.result.platoon_crossings) inside += x.in_platoon ? 1 : 0;
      for (const PlatoonEvent& e : c.result.platoon_events) (e.event == "join" ? joins : splits) += e.event != "abort";
      line += fmt::format("{}{:g} % CACC: {:.0f} % of {} stop-line crossings inside a platoon, {} joins, {} splits",
                          line.empty() ? "" : "; ", c.share,
                          100.0 * static_cast<double>(inside) / static_cast<double>(std::max<std::size_t>(1, c.result.platoon_crossings.size())),
                          c.result.platoon_crossings.size(), joins, splits);
    }
    if (!line.empty()) r.line("**Platoons on the arterial** (replicate 0): " + line + ".");
    r.line();
  }
  // The paper's findings, checked on our numbers.
  auto value = [&](const std::string& e, double share, const std::string& cls, bool std_dev) {
    const Table4Row* row = row_of(e, share, cls);
    return !row ? std::nan("") : std_dev ? row->std : row->mtt;
  };
  int falls = 0, checks = 0, cacc_better = 0;
  for (const char* e : {"acc", "cacc"})
    for (const char* cls : {"ordinary", "all"})
      for (bool sd : {false, true}) {
        const double v0 = value(e, 0, "ordinary", sd), v75 = value(e, 75, cls, sd);
        ++checks;
        falls += v75 < v0 ? 1 : 0;
      }
  for (double s : {25.0, 50.0, 75.0}) cacc_better += value("cacc", s, "all", false) <= value("acc", s, "all", false);
  int platoon_better = 0;
  for (double s : {25.0, 50.0, 75.0})
    platoon_better += value("cacc-platoon", s, "all", false) <= value("acc", s, "all", false);
  r.line(fmt::format("**Findings.** MTT and STD at 75 % below 0 % (ordinary and all, ACC and CACC): {} of {}. CACC "
                     "at least as good as ACC (all vehicles, MTT): {} of 3 shares; CACC with platoons: {} of 3. "
                     "Network runs: {}.",
                     falls, checks, cacc_better, platoon_better,
                     [&] {
                       std::string s;
                       for (const Table4Case& c : t.cases)
                         s += fmt::format("{}{} {:g} % r{}: {} trips, {:.1f} M updates/s", s.empty() ? "" : "; ",
                                          c.share > 0 ? c.equipped : "none", c.share, c.replicate, c.result.arrived,
                                          1e-6 * static_cast<double>(c.result.vehicle_updates) / c.result.wall_s);
                       return s;
                     }()));
  r.line();
}

}  // namespace

ReproduceTiming reproduce(const ReproduceOptions& opt, Communicator& comm) {
  const auto t0 = Clock::now();
  ReproduceTiming timing;
  // Every file is checked before anything runs.
  std::vector<Plan> plans;
  for (auto& spec : load_paper_scenarios(opt.scenarios)) plans.push_back(make_plan(std::move(spec)));

  // Every sweep, each into DIR/<name>/ (a fresh start: leftovers of an interrupted run go).
  std::map<std::string, SweepResult> results;
  for (auto& plan : plans) {
    const fs::path dir = fs::path(opt.out) / plan.spec.name;
    if (comm.rank() == 0) fs::remove_all(dir / ".partial");
    comm.barrier();
    RunnerOptions ro;
    ro.threads = opt.threads;
    ro.progress = opt.progress;
    SweepOutcome o = run_sweep(plan, dir.string(), ro, comm);
    const std::string name = plan.spec.name;
    results.emplace(name, SweepResult{std::move(plan), std::move(o)});
  }
  if (comm.rank() != 0) {
    timing.simulation_s = seconds_since(t0);
    return timing;
  }
  const Table4 table4 = run_table4("arterial", opt.arterial_replicates, opt.threads);
  timing.simulation_s = seconds_since(t0);
  // CaseSummary points into the plan: fix the pointers after the move
  for (auto& [name, r] : results)
    for (std::size_t k = 0; k < r.outcome.cases.size(); ++k) r.outcome.cases[k].spec = &r.plan.cases[k];
  auto need = [&](const char* name) -> const SweepResult& {
    auto it = results.find(name);
    if (it == results.end()) throw InputError(fmt::format("the scenario set has no sweep named '{}'", name));
    return it->second;
  };

  // Tables beside the paper's numbers, and the report.
  OutputDir out(opt.out);
  Report r;
  r.line("# platoonsim reproduce: Askari et al., \"Effect of Adaptive and Cooperative Adaptive Cruise Control on "
         "Throughput of Signalized Arterials\", Sections 3-5");
  r.line();
  r.line("Presets of the paper's IIDM (SPEC section 3): `paper-table` (δ1 = 8, δ2 = 4: reproduces Table 2; the default) "
         "and `paper-printed` (δ1 = 4, δ2 = 8: the exponents as printed). Every table shows both. All runs: dt = 0.05 s, "
         "one minute, 60 queued vehicles, ordinary τ = 2.05 s / g_min = 4 m, ACC 1.1 s / 3 m, CACC 0.8 s / 3 m.");
  r.line();
  table2_section(r, need("table2"), out.open("table2.csv"));
  {
    const fs::path src = fs::path(opt.out) / "mixed_queues" / "summary.csv";
    std::ifstream in(src, std::ios::binary);
    out.open("mixed_queues.csv") << in.rdbuf();
  }
  mixed_section(r, need("mixed_queues"));
  {
    const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
    const EquilibriumTable eq = equilibrium_table(classes, 300.0, 1, 0.01);
    write_csv(out.open("equilibrium_classes.csv"), out.open("equilibrium_curves.csv"), eq);
    r.line("## Equilibrium headway and flow per class (eq. 6)");
    r.line();
    r.line("| class | τ (s) | g_min (m) | headway (s) | flow (veh/h) |");
    r.line("|---|---|---|---|---|");
    for (const auto& c : eq.classes)
      r.line(fmt::format("| {} | {} | {} | {:.3f} | {:.0f} |", c.name, c.tau, c.g_min, c.headway_eq6, c.flow_veh_h));
    r.line();
  }
  interleave_section(r, need("interleave"), out.open("interleave.csv"));
  claim_section(r, need("mixed_queues"), out.open("claim.csv"));
  platoon_section(r, need("platoons"));
  {
    const fs::path src = fs::path(opt.out) / "platoons" / "summary.csv";
    std::ifstream in(src, std::ios::binary);
    out.open("platoon_queues.csv") << in.rdbuf();
  }
  table4_section(r, out, table4);
  out.commit();

  // Figures, from the CSV files alone.
  const auto tp = Clock::now();
  std::string plot_status = "not drawn (--no-plots)";
  if (opt.plots) {
    if (!fs::exists(opt.plot_script))
      throw std::runtime_error("plot script not found: " + opt.plot_script + " (give --plot-script)");
    const std::string cmd = fmt::format("\"{}\" \"{}\" \"{}\"", opt.python, opt.plot_script, opt.out);
    const int rc = std::system(cmd.c_str());
    if (rc != 0)
      throw std::runtime_error(fmt::format("plotting failed ({}); the CSV files in {} are complete. Is python3-matplotlib "
                                           "installed (scripts/install_deps.sh)?", cmd, opt.out));
    plot_status = "drawn";
  }
  timing.plotting_s = seconds_since(tp);

  Report figs;
  figs.line("## Figures");
  figs.line();
  for (const auto& f : kFigures) {
    if (!fs::exists(fs::path(opt.out) / "figures" / (std::string(f.file) + ".png"))) continue;
    figs.line(fmt::format("![{}](figures/{}.png)", f.file, f.file));
    figs.line();
    figs.line(fmt::format("*{}* ([SVG](figures/{}.svg))", f.caption, f.file));
    figs.line();
  }
  timing.total_s = seconds_since(t0);
  figs.line("## Timing");
  figs.line();
  figs.line(fmt::format("Simulation {:.2f} s ({} sweeps, {} runs), figures {:.2f} s ({}), total {:.2f} s.",
                        timing.simulation_s, results.size(),
                        [&] {
                          std::size_t n = 0;
                          for (const auto& [k, v] : results) n += v.outcome.runs_total;
                          return n;
                        }(),
                        timing.plotting_s, plot_status, timing.total_s));
  OutputDir final_out(opt.out);
  final_out.write("report.md", r.md + figs.md);
  final_out.write("timing.json", nlohmann::json({{"simulation_s", timing.simulation_s},
                                                 {"plotting_s", timing.plotting_s},
                                                 {"total_s", timing.total_s}})
                                         .dump(2) +
                                     "\n");
  final_out.commit();
  return timing;
}

}  // namespace psim
