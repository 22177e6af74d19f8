// Runs a plan on threads (and MPI ranks) and writes its files (docs/sweeps.md):
//   DIR/runs.csv      one row per run, sorted by run index
//   DIR/summary.csv   one row per case: runs, median, q1, q3, min, max, mean, equilibrium
//   DIR/summary.json  the same, with the sweep's metadata
//   DIR/runs/         per-run detector / trajectory CSV when the sweep asks for them
// Rows are appended to DIR/.partial/rank<R>.csv as runs finish (one write per row), so a
// sweep stopped in any way keeps every finished run; --resume runs only the missing ones.
// Results do not depend on the number of threads or ranks: each run's random stream is
// keyed by (sweep name, run index) and the final files are sorted by run index.
#pragma once
#include <filesystem>
#include <string>

#include "exp/comm.hpp"
#include "exp/stats.hpp"
#include "exp/sweep.hpp"

namespace psim {

struct RunnerOptions {
  int threads = 0;        // 0: all cores
  bool resume = false;
  bool progress = true;
};

// The per-case summary of a sweep (first metric).
struct CaseSummary {
  const CaseSpec* spec;
  Summary stats;
  double equilibrium;
};

struct SweepOutcome {
  std::size_t runs_total = 0;
  std::size_t runs_now = 0;      // run by this call (all ranks)
  std::size_t runs_resumed = 0;  // found finished in .partial
  double wall_s = 0.0;
  std::vector<CaseSummary> cases;  // on rank 0
};

SweepOutcome run_sweep(const Plan& plan, const std::string& out_dir, const RunnerOptions& opt, Communicator& comm);

std::vector<CaseSummary> summarize_cases(const Plan& plan, const std::vector<double>& metric_by_run);

// A per-run file name in DIR/runs/ ("000012.trips.csv").
bool is_run_file(const std::string& name);
// Removes an unfinished sweep's DIR/.partial (its rank<R>.csv files and nothing else).
void remove_partials(const std::filesystem::path& partial);

}  // namespace psim
