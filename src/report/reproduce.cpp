// `platoonsim reproduce` (docs/reproduce.md): every sweep of the paper's set, in turn on all
// threads (and MPI ranks), then the report's sections (report/sections.hpp), the figures drawn
// by tools/plot from the CSV files alone, and report.md.
#include "report/reproduce.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/diag.hpp"
#include "exp/equilibrium_table.hpp"
#include "exp/runner.hpp"
#include "io/output_dir.hpp"
#include "io/scenario_sources.hpp"
#include "report/sections.hpp"

namespace psim {

namespace fs = std::filesystem;
using namespace report;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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

ReproduceTiming reproduce(const ReproduceOptions& opt, Communicator& comm) {
  const auto t0 = Clock::now();
  ReproduceTiming timing;
  // Every file is checked before anything runs.
  std::vector<Plan> plans;
  for (auto& spec : load_paper_scenarios(opt.scenarios)) {
    if (spec.name == "table4") spec.replicates = opt.arterial_replicates;  // demand seeds pooled per case
    plans.push_back(make_plan(std::move(spec)));
  }

  // Every sweep, each into DIR/<name>/ (a fresh start: leftovers of an interrupted run go).
  std::map<std::string, SweepResult> results;
  for (auto& plan : plans) {
    const fs::path dir = fs::path(opt.out) / plan.spec.name;
    std::vector<Diagnostic> refused;
    if (comm.rank() == 0) try {
        remove_partials(dir / ".partial");
      } catch (const InputError& e) {
        refused = e.diagnostics();
      }
    if (!comm.all(refused.empty())) throw refused.empty() ? InputError("rank 0 could not prepare " + dir.string()) : InputError(refused);
    RunnerOptions ro;
    ro.threads = opt.threads;
    ro.progress = opt.progress;
    SweepOutcome o = run_sweep(plan, dir.string(), ro, comm);
    const std::string name = plan.spec.name;
    results.emplace(name, SweepResult{std::move(plan), std::move(o), dir.string()});
  }
  if (comm.rank() != 0) {
    timing.simulation_s = seconds_since(t0);
    return timing;
  }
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
  r.line("Presets of the paper's IIDM (docs/models.md): `paper-table` (δ1 = 8, δ2 = 4: reproduces Table 2; the default) "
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
  table4_section(r, out, need("table4"));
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
