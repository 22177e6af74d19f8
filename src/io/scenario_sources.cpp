#include "io/scenario_sources.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/diag.hpp"

namespace psim {

std::vector<SweepSpec> load_paper_scenarios(const std::string& dir) {
  std::vector<SweepSpec> specs;
  if (dir.empty()) {
    for (const auto& f : embedded_paper_scenarios())
      specs.push_back(parse_sweep_toml(f.content, std::string("scenarios/paper/") + f.name));
  } else {
    namespace fs = std::filesystem;
    if (!fs::is_directory(dir)) throw InputError(Diagnostic{dir, 0, 0, "not a directory of sweep files", ""});
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".toml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) specs.push_back(read_sweep_file(f.string()));
    if (specs.empty()) throw InputError(Diagnostic{dir, 0, 0, "holds no .toml sweep files", ""});
  }
  std::sort(specs.begin(), specs.end(), [](const SweepSpec& a, const SweepSpec& b) { return a.file < b.file; });
  return specs;
}

ScenarioSpec load_network_scenario(const std::string& path_or_name) {
  std::error_code ec;
  if (std::filesystem::exists(path_or_name, ec) || path_or_name.find('/') != std::string::npos)
    return read_scenario_file(path_or_name);  // read_scenario_file names what is wrong with a path
  std::vector<std::string> names;
  for (const auto& f : embedded_network_scenarios()) {
    std::string name = f.name;
    name = name.substr(0, name.rfind('.'));
    if (name == path_or_name || f.name == path_or_name)
      return parse_scenario_toml(f.content, std::string("scenarios/arterial/") + f.name);
    names.push_back(name);
  }
  Diagnostic d = unknown_name("scenario", path_or_name, names);
  d.message = fmt::format("'{}' is neither a scenario file nor an embedded scenario ({})", path_or_name,
                          fmt::join(names, ", "));
  throw InputError(d);
}

}  // namespace psim
