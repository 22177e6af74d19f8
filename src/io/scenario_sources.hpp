// The paper's sweep files (scenarios/paper/*.toml), embedded in the binary at build time so
// that `platoonsim reproduce` runs them from anywhere; --scenarios DIR reads files instead.
#pragma once
#include <string>
#include <vector>

#include "io/scenario_file.hpp"
#include "io/sweep_file.hpp"

namespace psim {

struct EmbeddedFile {
  const char* name;     // e.g. "table2.toml"
  const char* content;
};

const std::vector<EmbeddedFile>& embedded_paper_scenarios();
const std::vector<EmbeddedFile>& embedded_network_scenarios();  // scenarios/arterial/*.toml
const std::vector<EmbeddedFile>& embedded_view_assets();        // src/view/assets: the viewer's script and style

// A network scenario by path, or by the name of an embedded one ("arterial").
ScenarioSpec load_network_scenario(const std::string& path_or_name);

// Every sweep of the set, sorted by file name: embedded ones, or DIR/*.toml.
std::vector<SweepSpec> load_paper_scenarios(const std::string& dir);

}  // namespace psim
