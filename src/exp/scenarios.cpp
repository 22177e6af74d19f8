#include "exp/scenarios.hpp"

#include <algorithm>
#include <filesystem>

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

}  // namespace psim
