// A sweep file expanded into an integer-indexed run list (docs/sweeps.md).
// Cases are the Cartesian product of the axes in file order (the first axis slowest);
// each case has `replicates` runs (one if the case matches `once_when`). Run i of a sweep
// named N draws its random numbers from the stream (N, i), on any thread or rank.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "exp/experiment.hpp"
#include "io/sweep_file.hpp"

namespace psim {

struct CaseSpec {
  std::size_t index = 0;
  std::vector<std::string> labels;  // one per axis
  RunParams params;                 // complete (defaults filled in)
  std::size_t first_run = 0;
  std::size_t runs = 0;
};

struct RunSpec {
  std::size_t index = 0;
  std::size_t case_index = 0;
  int replicate = 0;
};

struct Plan {
  SweepSpec spec;
  const ExperimentKind* kind = nullptr;
  std::vector<std::string> axis_names;
  std::vector<CaseSpec> cases;
  std::vector<RunSpec> runs;
  std::uint64_t hash = 0;  // identifies the run list (for --resume)

  const RunParams& params_of(const RunSpec& r) const { return cases[r.case_index].params; }
};

// Validates names and values against the kind's schema; every problem is reported with
// file:line, and nothing is run or written when there is one. Throws InputError.
Plan make_plan(SweepSpec spec);

}  // namespace psim
