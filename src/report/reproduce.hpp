// `platoonsim reproduce`: every sweep of the paper's scenario set, the tables beside the
// paper's numbers, the figures (drawn by tools/plot from the CSV files alone) and report.md.
#pragma once
#include <string>

#include "exp/comm.hpp"

namespace psim {

struct ReproduceOptions {
  std::string out = "results";
  std::string scenarios;    // "" = the embedded scenarios/paper set
  int threads = 0;          // 0 = all cores
  int arterial_replicates = 1;  // demand seeds of the arterial per Table 4 case (keeps reproduce < 30 s)
  bool progress = true;
  bool plots = true;
  std::string plot_script;  // tools/plot/all.py
  std::string python = "/usr/bin/python3";
};

struct ReproduceTiming {
  double simulation_s = 0.0;
  double plotting_s = 0.0;
  double total_s = 0.0;
};

// Throws InputError for bad scenario files (before anything is written).
ReproduceTiming reproduce(const ReproduceOptions& opt, Communicator& comm);

}  // namespace psim
