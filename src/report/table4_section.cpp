// The paper's Table 4 on the arterial (the table4 sweep, scenarios/paper/table4.toml): travel
// time on the west-to-east through route for ordinary, equipped and all vehicles at 0/25/50/75 %
// ACC, CACC and CACC with platoons, the trips of all replicates pooled, beside the paper's
// values; and the arterial's files of the report (per-run trips and summaries, platoon events
// and sizes, stop-line crossings inside platoons, the time-space record).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/diag.hpp"
#include "io/csv.hpp"
#include "io/results/network_outputs.hpp"
#include "io/scenario_sources.hpp"
#include "report/sections.hpp"

namespace psim::report {

namespace fs = std::filesystem;

namespace {

// The paper's Table 4: {share, class, ACC MTT, ACC STD, CACC MTT, CACC STD}.
struct PaperCell {
  double share;
  const char* cls;
  double acc_mtt, acc_std, cacc_mtt, cacc_std;
};
constexpr PaperCell kPaper[] = {
    {0, "ordinary", 653, 102, 653, 102}, {25, "ordinary", 640, 96, 638, 96}, {25, "equipped", 605, 82, 600, 76},
    {25, "all", 631, 94, 629, 94},       {50, "ordinary", 583, 66, 579, 60}, {50, "equipped", 583, 61, 570, 64},
    {50, "all", 583, 64, 575, 62},       {75, "ordinary", 595, 45, 583, 41}, {75, "equipped", 558, 58, 540, 52},
    {75, "all", 567, 57, 550, 48},
};

// One run of the sweep: its case as the table names it, and its files.
struct ArterialRun {
  std::string equipped;  // none | acc | cacc (the CACC law alone) | cacc-platoon
  double share;
  int replicate;
  fs::path prefix;  // DIR/runs/NNNNNN.
  bool platoons;
};

struct Row {
  std::string equipped, cls;
  double share;
  std::size_t trips;
  double mtt, std, paper_mtt, paper_std;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("the report cannot read " + p.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The runs in the order the report lists them: replicate by replicate, case by case.
std::vector<ArterialRun> runs_of(const SweepResult& t4) {
  const Plan& plan = t4.plan;
  std::vector<ArterialRun> runs;
  int replicates = 0;
  for (const RunSpec& r : plan.runs) replicates = std::max(replicates, r.replicate + 1);
  for (int rep = 0; rep < replicates; ++rep)
    for (const RunSpec& r : plan.runs) {
      if (r.replicate != rep) continue;
      const RunParams& p = plan.params_of(r);
      const double share = num(p, "share");
      const bool platoons = str(p, "platoons") == "on";
      const std::string equipped = share == 0.0 ? "none" : platoons ? "cacc-platoon" : str(p, "equipped");
      runs.push_back({equipped, share, rep, fs::path(t4.dir) / "runs" / fmt::format("{:06d}.", r.index), platoons});
    }
  return runs;
}

// The trips of a run's trips.csv that the group statistics need.
std::vector<TripRecord> read_trips(const fs::path& file) {
  const auto rows = parse_csv(slurp(file));
  std::vector<TripRecord> trips;
  if (rows.empty()) return trips;
  const auto& h = rows.front();
  auto col = [&](const char* name) {
    const auto it = std::find(h.begin(), h.end(), name);
    if (it == h.end()) throw std::runtime_error(fmt::format("{} has no column '{}'", file.string(), name));
    return static_cast<std::size_t>(it - h.begin());
  };
  const std::size_t eq = col("equipped"), from = col("origin"), to = col("destination"), tt = col("travel_time");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    TripRecord t{};
    t.equipped = rows[k][eq] == "1";
    t.origin = rows[k][from];
    t.destination = rows[k][to];
    t.travel_time = std::stod(rows[k][tt]);
    trips.push_back(std::move(t));
  }
  return trips;
}

// The table's rows: the trips of all replicates of a case pooled; the 0 % case stands for
// every column, as in the paper.
std::vector<Row> table_rows(const std::vector<ArterialRun>& runs, const std::string& from, const std::string& to) {
  std::vector<Row> rows;
  for (const ArterialRun& first : runs) {
    if (first.replicate != 0) continue;
    RunResult pooled;
    for (const ArterialRun& c : runs)
      if (c.equipped == first.equipped && c.share == first.share) {
        std::vector<TripRecord> t = read_trips(fs::path(c.prefix.string() + "trips.csv"));
        pooled.trips.insert(pooled.trips.end(), t.begin(), t.end());
      }
    const GroupStats g = group_stats(pooled, from, to);
    for (const char* e : {"acc", "cacc", "cacc-platoon"}) {
      if (first.share > 0.0 && first.equipped != e) continue;
      for (const auto& [name, s] : {std::pair{"ordinary", g.ordinary}, {"equipped", g.equipped}, {"all", g.all}}) {
        if (first.share == 0.0 && std::string(name) != "ordinary") continue;
        double pm = std::nan(""), ps = std::nan("");
        for (const PaperCell& p : kPaper)
          if (p.share == first.share && std::string(p.cls) == name) {
            pm = std::string(e) == "acc" ? p.acc_mtt : p.cacc_mtt;  // the paper's CACC had platoons
            ps = std::string(e) == "acc" ? p.acc_std : p.cacc_std;
          }
        rows.push_back({e, name, first.share, s.trips, s.mtt, s.std, pm, ps});
      }
    }
  }
  return rows;
}

// The CSV files of the arterial in the report's folder.
void write_files(OutputDir& out, const std::vector<ArterialRun>& runs, const std::vector<Row>& rows) {
  {
    CsvWriter w(out.open("table4.csv"));
    w.header({"equipped", "share", "class", "trips", "mtt", "std", "paper_mtt", "paper_std"});
    for (const Row& row : rows) w.row(row.equipped, row.share, row.cls, row.trips, row.mtt, row.std, row.paper_mtt, row.paper_std);
  }
  // the platoon runs' events and crossings, with their share and replicate
  std::ostream& events = out.open("platoon_events.csv");
  events << CsvWriter::line({"share", "replicate", "t", "event", "cause", "vehicle", "platoon", "size_ahead", "size_behind"});
  std::ostream& crossings = out.open("arterial_platoon_crossings.csv");
  crossings << CsvWriter::line({"share", "replicate", "node", "vehicles", "in_platoon"});
  for (const ArterialRun& c : runs) {
    if (!c.platoons) continue;
    const std::vector<std::string> head = {CsvWriter::field(c.share), CsvWriter::field(c.replicate)};
    for (const char* file : {"platoon_events.csv", "platoon_crossings.csv"}) {
      const auto table = parse_csv(slurp(fs::path(c.prefix.string() + file)));
      for (std::size_t k = 1; k < table.size(); ++k) {
        std::vector<std::string> f = head;
        const std::size_t n = std::string(file) == "platoon_events.csv" ? table[k].size() : 3;  // node, vehicles, in_platoon
        for (std::size_t q = 0; q < n; ++q) f.push_back(CsvWriter::field(table[k][q]));
        (std::string(file) == "platoon_events.csv" ? events : crossings) << CsvWriter::line(f);
      }
    }
    if (c.equipped == "cacc-platoon" && c.share == 50.0 && c.replicate == 0)
      out.write("arterial_platoon_sizes.csv", slurp(fs::path(c.prefix.string() + "platoon_sizes.csv")));
  }
  // every run's trips and summary, and the time-space record of the run that has one
  for (const ArterialRun& c : runs) {
    const std::string stem = fmt::format("{}_{:g}_r{}", c.equipped, c.share, c.replicate);
    out.write("arterial_trips_" + stem + ".csv", slurp(fs::path(c.prefix.string() + "trips.csv")));
    out.write("arterial_summary_" + stem + ".json", slurp(fs::path(c.prefix.string() + "summary.json")));
    if (!fs::exists(c.prefix.string() + "trajectories.csv")) continue;
    out.write("arterial_timespace.csv", slurp(fs::path(c.prefix.string() + "trajectories.csv")));
    out.write("arterial_timespace_signals.csv", slurp(fs::path(c.prefix.string() + "signals.csv")));
  }
}

}  // namespace

void table4_section(Report& r, OutputDir& out, const SweepResult& t4) {
  const std::vector<ArterialRun> runs = runs_of(t4);
  if (runs.empty()) throw InputError("the table4 sweep has no runs");
  // the report group of the runs (`report`, or the scenario's first): its origin and destination
  const RunParams& p0 = t4.plan.params_of(t4.plan.runs.front());
  const ScenarioSpec spec = load_network_scenario(str(p0, "scenario"));
  const ReportSpec* group = nullptr;
  for (const ReportSpec& rep : spec.reports)
    if (!group && (str(p0, "report").empty() || rep.name == str(p0, "report"))) group = &rep;
  if (!group) throw InputError(fmt::format("the table4 sweep's scenario has no report group '{}'", str(p0, "report")));
  const std::vector<Row> rows = table_rows(runs, group->from, group->to);
  write_files(out, runs, rows);

  r.line("## Table 4: travel time on the west-to-east through route of the arterial (Section 5)");
  r.line();
  r.line("`scenarios/arterial/` (13 signalized intersections over 6.4 km; its README gives every number). Every share "
         "inserts the same vehicles at the same times; only the class differs, and equipment is nested across shares. "
         "CACC is the CACC law alone; CACC + platoons adds platoon management (docs/platoons.md). MTT and STD in "
         "seconds; paper values in parentheses.");
  r.line();
  r.line("| share | class | trips | ACC MTT | ACC STD | CACC MTT | CACC STD | CACC + platoons MTT | CACC + platoons STD |");
  r.line("|---|---|---|---|---|---|---|---|---|");
  auto row_of = [&](const std::string& e, double share, const std::string& cls) -> const Row* {
    for (const Row& row : rows)
      if (row.equipped == e && row.share == share && row.cls == cls) return &row;
    return nullptr;
  };
  for (const Row& a : rows) {
    if (a.equipped != "acc") continue;
    const Row* c = row_of("cacc", a.share, a.cls);
    const Row* p = row_of("cacc-platoon", a.share, a.cls);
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
    for (const ArterialRun& c : runs) {
      if (!c.platoons || c.replicate != 0) continue;
      std::int64_t inside = 0, total = 0, joins = 0, splits = 0;
      const auto crossings = parse_csv(slurp(fs::path(c.prefix.string() + "platoon_crossings.csv")));
      for (std::size_t k = 1; k < crossings.size(); ++k) {
        total += std::stoll(crossings[k][1]);
        inside += std::stoll(crossings[k][2]);
      }
      const auto events = parse_csv(slurp(fs::path(c.prefix.string() + "platoon_events.csv")));
      for (std::size_t k = 1; k < events.size(); ++k) (events[k][1] == "join" ? joins : splits) += events[k][1] != "abort";
      line += fmt::format("{}{:g} % CACC: {:.0f} % of {} stop-line crossings inside a platoon, {} joins, {} splits",
                          line.empty() ? "" : "; ", c.share,
                          100.0 * static_cast<double>(inside) / static_cast<double>(std::max<std::int64_t>(1, total)),
                          total, joins, splits);
    }
    if (!line.empty()) r.line("**Platoons on the arterial** (replicate 0): " + line + ".");
    r.line();
  }
  // The paper's findings, checked on our numbers.
  auto value = [&](const std::string& e, double share, const std::string& cls, bool std_dev) {
    const Row* row = row_of(e, share, cls);
    return !row ? std::nan("") : std_dev ? row->std : row->mtt;
  };
  int falls = 0, checks = 0, cacc_better = 0, platoon_better = 0;
  for (const char* e : {"acc", "cacc"})
    for (const char* cls : {"ordinary", "all"})
      for (bool sd : {false, true}) {
        const double v0 = value(e, 0, "ordinary", sd), v75 = value(e, 75, cls, sd);
        ++checks;
        falls += v75 < v0 ? 1 : 0;
      }
  for (double s : {25.0, 50.0, 75.0}) {
    cacc_better += value("cacc", s, "all", false) <= value("acc", s, "all", false);
    platoon_better += value("cacc-platoon", s, "all", false) <= value("acc", s, "all", false);
  }
  std::string runs_line;
  for (const ArterialRun& c : runs) {
    const nlohmann::json j = nlohmann::json::parse(slurp(fs::path(c.prefix.string() + "summary.json")));
    runs_line += fmt::format("{}{} {:g} % r{}: {} trips, {:.1f} M updates/s", runs_line.empty() ? "" : "; ", c.equipped,
                             c.share, c.replicate, j["arrived"].get<std::int64_t>(),
                             1e-6 * j["vehicle_updates"].get<double>() / j["wall_s"].get<double>());
  }
  r.line(fmt::format("**Findings.** MTT and STD at 75 % below 0 % (ordinary and all, ACC and CACC): {} of {}. CACC "
                     "at least as good as ACC (all vehicles, MTT): {} of 3 shares; CACC with platoons: {} of 3. "
                     "Network runs: {}.",
                     falls, checks, cacc_better, platoon_better, runs_line));
  r.line();
}

}  // namespace psim::report
