// The queue experiments of the report: Table 2 under both presets, the mixed queues, the
// interleaving check, the paper's throughput claim, platoon management on the queue.
#include <cmath>
#include <fmt/format.h>

#include "io/csv.hpp"
#include "report/sections.hpp"

namespace psim::report {

namespace {

const char* kPresets[] = {"paper-table", "paper-printed"};

}  // namespace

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

// Platoon management on the queue: the CACC law alone against platoon management, same queues.
void platoon_section(Report& r, const SweepResult& pl) {
  r.line("## Platoon management on the queue");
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

}  // namespace psim::report
