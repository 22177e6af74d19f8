// The parts of `platoonsim reproduce`'s report (docs/reproduce.md): the sweeps' results, the
// look-ups the sections share, and each section of report.md with the tables it writes.
#pragma once
#include <map>
#include <ostream>
#include <string>

#include "exp/runner.hpp"
#include "exp/sweep.hpp"
#include "io/output_dir.hpp"

namespace psim::report {

// One sweep of the paper's set with its results (in DIR/<name>/).
struct SweepResult {
  Plan plan;
  SweepOutcome outcome;
  std::string dir;
};

// The summary of the case whose parameters have the given text values (nullptr if none).
const CaseSummary* find_case(const SweepResult& r, const std::map<std::string, std::string>& want);
// The paper's value for a case: the [[paper]] entry whose parameters all match (NaN if none).
double paper_value(const Plan& plan, const CaseSpec& c);
// A number as the report prints it ("-" for NaN).
std::string cell(double v);

// report.md, line by line.
struct Report {
  std::string md;
  void line(const std::string& s = "") { md += s + "\n"; }
};

// The queue experiments (queue_sections.cpp): Table 2, the mixed queues, the interleaving
// check, the paper's throughput claim, platoon management on the queue.
void table2_section(Report& r, const SweepResult& t2, std::ostream& csv);
void mixed_section(Report& r, const SweepResult& mq);
void interleave_section(Report& r, const SweepResult& il, std::ostream& csv);
void claim_section(Report& r, const SweepResult& mq, std::ostream& csv);
void platoon_section(Report& r, const SweepResult& pl);
// Table 4 on the arterial (table4_section.cpp), with its CSV files in `out`.
void table4_section(Report& r, OutputDir& out, const SweepResult& t4);

}  // namespace psim::report
