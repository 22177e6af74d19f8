// The paper's Table 4 on the arterial (issue 4; SPEC section 5): travel time on the full
// west-to-east through route, for ordinary, equipped and all vehicles, at 0/25/50/75 % ACC
// and CACC (the CACC law without platoon management), beside the paper's values.
#pragma once
#include <string>
#include <vector>

#include "io/results/run_result.hpp"

namespace psim {

struct Table4Row {
  std::string equipped;  // acc | cacc (the CACC law alone) | cacc-platoon (with platoon management)
  double share;          // %
  std::string cls;       // ordinary | equipped | all
  std::size_t trips;
  double mtt, std;              // s
  double paper_mtt, paper_std;  // s (NaN where the paper has none)
};

struct Table4Case {
  std::string equipped;
  double share;
  int replicate;  // demand seed = the scenario's seed + replicate
  RunResult result;
};

struct Table4 {
  int replicates = 1;
  std::vector<Table4Case> cases;  // per replicate: 0 % once, then acc, cacc, cacc-platoon at 25, 50, 75 %
  std::vector<Table4Row> rows;    // trips of all replicates pooled
};

// Runs `scenario` (a file or the embedded "arterial") for every case and each of
// `replicates` demand seeds on `threads` threads (0: all cores). Within a replicate every
// share has the same trips; the replicates are independent demand draws, pooled for the
// statistics. The 50 % CACC case of replicate 0 keeps its time-space record.
Table4 run_table4(const std::string& scenario, int replicates, int threads);

}  // namespace psim
