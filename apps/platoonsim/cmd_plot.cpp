// platoonsim plot DIR: figures of any run's outputs (docs/plots.md), drawn by
// tools/plot/run_figures.py with matplotlib, added to DIR and to its manifest.
#include <unistd.h>

#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "core/diag.hpp"

namespace psim::app {

namespace {

namespace fs = std::filesystem;

struct PlotCommand {
  std::string dir, path, script, python = "/usr/bin/python3";
  int ods = 6;
};

// A shell word: the text in single quotes.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run(const PlotCommand& o) {
  if (!fs::is_directory(o.dir) || !fs::exists(fs::path(o.dir) / "trips.csv"))
    throw InputError(Diagnostic{o.dir, 0, 0, "is not the --out folder of `platoonsim run` (no trips.csv)", ""});
  if (!o.path.empty() && !fs::exists(fs::path(o.dir) / "fcd.npz"))
    throw InputError(Diagnostic{(fs::path(o.dir) / "fcd.npz").string(), 0, 0,
                                "not found: --path draws from the FCD output; run with --fcd (docs/plots.md)", ""});
  if (!fs::exists(o.script)) throw InputError(fmt::format("--plot-script {}: not found", o.script));
  // drawn into a folder of their own, then written into DIR beside the run's files
  const fs::path tmp = fs::temp_directory_path() / fmt::format("platoonsim-plot-{}", ::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  std::string cmd = fmt::format("{} {} {} {} --ods {}", quoted(o.python), quoted(o.script), quoted(o.dir),
                                quoted(tmp.string()), o.ods);
  if (!o.path.empty()) cmd += " --path " + quoted(o.path);
  const int rc = std::system(cmd.c_str());
  std::vector<fs::path> figures;
  for (const auto& e : fs::directory_iterator(tmp)) figures.push_back(e.path());
  std::sort(figures.begin(), figures.end());
  if (rc != 0) {
    fs::remove_all(tmp);
    throw InputError(fmt::format("plotting failed ({}); is python3-matplotlib installed (scripts/install_deps.sh)?", cmd));
  }
  std::vector<std::string> names;
  for (const fs::path& f : figures) names.push_back(f.filename().string());
  OutputDir out(o.dir, added_manifest("plot " + o.dir, names));
  for (const fs::path& f : figures) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    out.write(f.filename().string(), content.str());
  }
  out.commit();
  fs::remove_all(tmp);
  std::cout << fmt::format("wrote {} figures into {}\n", figures.size(), o.dir);
  return 0;
}

}  // namespace

Handler setup_plot(CLI::App& sub) {
  auto o = std::make_shared<PlotCommand>();
  o->script = std::string(PSIM_SOURCE_DIR) + "/tools/plot/run_figures.py";
  sub.add_option("dir", o->dir, "output folder of `platoonsim run ... --out DIR`")->required();
  sub.add_option("--path", o->path,
                 "links of the time-space diagram, comma-separated in driving order (needs a run with --fcd); "
                 "default: the scenario's own path (trajectories.csv)");
  sub.add_option("--ods", o->ods, "origin-destination pairs in the travel-time figure (default 6)")
      ->check(whole_in(1, 50));
  sub.add_option("--plot-script", o->script, "figure script (default: tools/plot/run_figures.py of the source tree)");
  sub.add_option("--python", o->python, "Python with matplotlib (default /usr/bin/python3)");
  return [o] { return run(*o); };
}

}  // namespace psim::app
