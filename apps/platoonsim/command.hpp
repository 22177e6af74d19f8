// The subcommand table (ninja's kTools): each command registers its flags on a CLI11
// subcommand and returns a handler run after parsing.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "io/class_file.hpp"
#include "io/output_dir.hpp"
#include "model/vehicle_class.hpp"
#include "run/load.hpp"
#include "run/pipeline.hpp"
#include "run/scenario.hpp"

namespace psim::app {

using Handler = std::function<int()>;

struct Command {
  const char* name;
  const char* help;
  Handler (*setup)(CLI::App& sub);
};

const std::vector<Command>& commands();

// The whole command line: parses argv, runs the command and says how it ended. Prints to
// std::cout and std::cerr. The exit status is 0, 2 for bad input (a flag, a file, a parameter)
// and 1 for a runtime failure: a broken invariant (gridlock included) or an internal error.
struct CliResult {
  enum class Kind { ok, bad_input, invariant, internal };
  int status = 0;
  Kind kind = Kind::ok;
};
CliResult run_cli(int argc, char** argv);

Handler setup_models(CLI::App& sub);
Handler setup_discharge(CLI::App& sub);
Handler setup_equilibrium(CLI::App& sub);
Handler setup_reproduce(CLI::App& sub);
Handler setup_run(CLI::App& sub);
Handler setup_sweep(CLI::App& sub);
Handler setup_export_sumo(CLI::App& sub);
Handler setup_view(CLI::App& sub);
Handler setup_plot(CLI::App& sub);

// The manifest of a command's --out folder (docs/outputs.md, "Output folders"), and the flag
// that lets it write beside files platoonsim did not write.
ManifestOptions run_manifest(const std::string& command, bool keep_other_files);
// Files `names` added to the run's set in its folder (view, plot): the run's files and other
// files are kept, a foreign file of one of these names is refused.
ManifestOptions added_manifest(const std::string& command, std::vector<std::string> names);
void add_keep_other_files(CLI::App& sub, bool& flag);

// Numeric flags: a finite number in [lo, hi] (or (lo, hi]); a whole number in [lo, hi],
// checked before it is narrowed (flag_checks.cpp).
CLI::Validator finite_in(double lo, double hi, bool lo_open = false);
CLI::Validator whole_in(std::int64_t lo, std::int64_t hi);

// Flags shared by the commands that simulate: the class file, overrides and the preset.
struct ClassOptions {
  std::string class_file;
  std::vector<std::string> overrides;  // --set CLASS.PARAM=VALUE
  std::string preset = "paper-table";
  double a_max = 0.0;                  // 0 = keep the class values
  bool a_max_given = false;

  void add_to(CLI::App& sub, bool with_amax = true);
  // Defaults < preset < class file < --amax < --set. Throws InputError.
  ClassTable build() const;
  ClassSource source() const;
};

// Flags of the commands that take a scenario (run, export-sumo): a scenario file (TOML), an
// embedded scenario or a SUMO configuration, its classes and equipment.
struct ScenarioOptions {
  ClassOptions classes;
  const CLI::Option* preset = nullptr;
  double share = -1.0;
  std::string equipped;
  std::string platoons;
  std::int64_t seed = -1;
  const CLI::Option* seed_option = nullptr;

  void add_to(CLI::App& sub, bool with_platoons = true);
  // A scenario file, an embedded scenario or a SUMO configuration, with its classes.
  // threads: those that route a SUMO configuration's trips
  Scenario load(const std::string& path_or_name, int threads = 1) const;
  // The run's equipment and platoon management from the flags.
  RunOptions run_options(const Scenario& s) const;
};


}  // namespace psim::app
