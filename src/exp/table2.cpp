#include "exp/table2.hpp"

#include <fmt/format.h>

#include "exp/queue_discharge.hpp"
#include "io/csv.hpp"

namespace psim {

int table2_paper_value(double a_max, const std::string& downstream) {
  const bool free = downstream == "free";
  if (a_max == 0.8) return free ? 20 : 19;
  if (a_max == 1.5) return free ? 23 : 21;
  if (a_max == 2.5) return free ? 24 : 22;
  return -1;
}

std::vector<Table2Row> table2(const std::string& preset) {
  std::vector<Table2Row> rows;
  for (double a_max : {0.8, 1.5, 2.5}) {
    std::vector<VehicleClassSpec> specs = default_class_specs();
    for (auto& s : specs) s.params["a_max"] = a_max;
    const ClassTable classes = build_class_table(specs, preset);
    for (Downstream d : {Downstream::kFree, Downstream::kRed}) {
      DischargeConfig cfg;
      cfg.downstream = d;
      const DischargeResult r = run_discharge(cfg, classes);
      rows.push_back({preset, a_max, to_string(d), r.count, table2_paper_value(a_max, to_string(d))});
    }
  }
  return rows;
}

void write_table2_csv(std::ostream& out, const std::vector<Table2Row>& rows) {
  CsvWriter w(out);
  w.header({"preset", "a_max", "downstream", "count", "paper"});
  for (const auto& r : rows) w.row(r.preset, r.a_max, r.downstream, r.count, r.paper);
}

std::string table2_markdown(const std::vector<Table2Row>& rows) {
  std::string s = "## Table 2: vehicles per minute through the stop bar (all ordinary, IIDM)\n\n";
  s += "| a_max (m/s^2) | downstream | paper | paper-table (delta1=8, delta2=4) | paper-printed (delta1=4, delta2=8) |\n";
  s += "|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    if (r.preset != "paper-table") continue;
    int printed = -1;
    for (const auto& q : rows)
      if (q.preset == "paper-printed" && q.a_max == r.a_max && q.downstream == r.downstream) printed = q.count;
    s += fmt::format("| {} | {} | {} | {} | {} |\n", r.a_max, r.downstream, r.paper, r.count, printed);
  }
  int table_match = 0, printed_match = 0;
  for (const auto& r : rows) (r.preset == "paper-table" ? table_match : printed_match) += r.count == r.paper;
  s += fmt::format(
      "\nFinding: with the exponents as printed (delta1 = 4, delta2 = 8) {} of 6 cells match the paper; with them "
      "swapped (delta1 = 8, delta2 = 4) {} of 6 match.\n",
      printed_match, table_match);
  return s;
}

std::string equilibrium_markdown(const EquilibriumTable& t) {
  std::string s = "## Equilibrium headway and flow per class (eq. 6)\n\n| class | tau (s) | g_min (m) | headway (s) | flow (veh/h) |\n|---|---|---|---|---|\n";
  for (const auto& c : t.classes)
    s += fmt::format("| {} | {} | {} | {:.4f} | {:.0f} |\n", c.name, c.tau, c.g_min, c.headway_eq6, c.flow_veh_h);
  s += fmt::format("\n## f(lambda), veh/min (eq. 15 free road, eq. 16 red light at {} m, {} lane)\n\n", t.distance, t.lanes);
  s += "| equipped | lambda | free | red |\n|---|---|---|---|\n";
  for (const auto& p : t.curves)
    if (std::abs(p.lambda * 10 - std::round(p.lambda * 10)) < 1e-9)
      s += fmt::format("| {} | {:.1f} | {:.3f} | {:.3f} |\n", p.equipped, p.lambda, p.free_veh_min, p.red_veh_min);
  return s;
}

}  // namespace psim
