// Fuzz target: the command line. Each line of the input is one argument after the program name;
// the run happens in a private folder that holds a tiny SUMO scenario (tiny.sumocfg, .net.xml,
// .rou.xml), a TOML network scenario (junction.toml) and a class file (classes.toml), and
// nothing else when each input starts.
//
// The finding is an exit the program does not promise (docs/reliability.md): a crash, a hang, a
// sanitizer report, or status 1 for anything other than a broken invariant. Inputs are skipped
// (not run) when an argument names a path outside the folder ('/' or ".."), so that a run
// writes nowhere else; when they name `sweep` or `reproduce`, which run the paper's whole
// experiments (seconds to minutes) and whose files have their own targets (sweep_toml,
// scenario_toml, class_toml); and when they ask for more simulated work than kWorkBounds.
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "command.hpp"
#include "fuzz_target.hpp"

namespace {

namespace fs = std::filesystem;

// The private folder, the working directory of every run, holding only the fixtures: what the
// last run wrote is removed and a fixture it overwrote is put back.
void prepare_folder() {
  static const fs::path dir = [] {
    const fs::path d = psim::fuzz::scratch() / "cli";
    fs::create_directories(d);
    fs::current_path(d);
    return d;
  }();
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) fs::remove_all(e.path(), ec);
  const fs::path src(PSIM_SOURCE_DIR);
  const std::pair<const char*, const char*> fixtures[] = {
      {"tests/data/sumo/tiny.sumocfg", "tiny.sumocfg"},
      {"tests/data/sumo/tiny.net.xml", "tiny.net.xml"},
      {"tests/data/sumo/tiny.rou.xml", "tiny.rou.xml"},
      {"tests/data/networks/junction.toml", "junction.toml"},
      {"tests/fuzz/seeds/class_toml/classes.toml", "classes.toml"},
  };
  for (const auto& [from, name] : fixtures) fs::copy_file(src / from, dir / name, fs::copy_options::overwrite_existing);
}

// The flags that set how much a run simulates, and the most each may ask for here: a valid run
// of 86400 s at dt 0.001 s with 1000 vehicles takes half an hour, which libFuzzer would report
// as a hang. Values past these bounds are refused or run by the command-line tests
// (tests/cli/bad_input_test.cpp) instead.
struct WorkBound {
  std::string_view flag;
  double lo, hi;
};
constexpr WorkBound kWorkBounds[] = {
    {"--duration", -1e300, 600.0}, {"--end", -1e300, 3600.0}, {"--vehicles", -1e300, 200.0}, {"--dt", 0.01, 1e300}};

bool within_work_bounds(std::string_view flag, const std::string& value) {
  for (const WorkBound& b : kWorkBounds) {
    if (flag != b.flag) continue;
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (end != value.c_str() && !(v >= b.lo && v <= b.hi)) return false;
  }
  return true;
}

bool runnable(const std::vector<std::string>& args) {
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a.find('/') != std::string::npos || a.find("..") != std::string::npos) return false;
    if (a == "sweep" || a == "reproduce") return false;
    if (const std::size_t eq = a.find('='); eq != std::string::npos) {
      if (!within_work_bounds(std::string_view(a).substr(0, eq), a.substr(eq + 1))) return false;
    } else if (k + 1 < args.size() && !within_work_bounds(a, args[k + 1])) {
      return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using psim::app::CliResult;
  const std::string text = psim::fuzz::text_of(data, size);
  std::vector<std::string> args{"platoonsim"};
  for (std::size_t at = 0; at <= text.size() && args.size() <= 32;) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    // what argv holds: a C string ends at its first NUL
    if (end > at || end < text.size()) args.push_back(text.substr(at, std::min(end, text.find('\0', at)) - at));
    at = end + 1;
  }
  if (!runnable(args)) return 0;
  prepare_folder();
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const CliResult r = psim::app::run_cli(static_cast<int>(args.size()), argv.data());
  if (r.kind == CliResult::Kind::internal || r.status < 0 || r.status > 2) std::abort();
  return 0;
}
