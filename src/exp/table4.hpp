// The paper's Table 4 on the arterial (issue 4; SPEC section 5): travel time on the full
// west-to-east through route, for ordinary, equipped and all vehicles, at 0/25/50/75 % ACC
// and CACC (the CACC law without platoon management), beside the paper's values.
#pragma once
#include <string>
#include <vector>

#include "exp/network_scenario.hpp"

namespace psim {

struct Table4Row {
  std::string equipped;  // acc | cacc
  double share;          // %
  std::string cls;       // ordinary | equipped | all
  std::size_t trips;
  double mtt, std;              // s
  double paper_mtt, paper_std;  // s (NaN where the paper has none)
};

struct Table4Case {
  std::string equipped;
  double share;
  NetworkRunResult result;
};

struct Table4 {
  std::vector<Table4Case> cases;  // 0 % once, then acc and cacc at 25, 50, 75 %
  std::vector<Table4Row> rows;
};

// Runs `scenario` (a file or the embedded "arterial") for every case on `threads` threads
// (0: all cores); the 50 % CACC case keeps its time-space record for the figure.
Table4 run_table4(const std::string& scenario, int threads);

}  // namespace psim
