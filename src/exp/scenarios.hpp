// The paper's sweep files (scenarios/paper/*.toml), embedded in the binary at build time so
// that `platoonsim reproduce` runs them from anywhere; --scenarios DIR reads files instead.
#pragma once
#include <string>
#include <vector>

#include "io/sweep_file.hpp"

namespace psim {

struct EmbeddedFile {
  const char* name;     // e.g. "table2.toml"
  const char* content;
};

const std::vector<EmbeddedFile>& embedded_paper_scenarios();

// Every sweep of the set, sorted by file name: embedded ones, or DIR/*.toml.
std::vector<SweepSpec> load_paper_scenarios(const std::string& dir);

}  // namespace psim
