// The command line as a function (main.cpp calls it; so does the command-line fuzz target).
// Exit status: 0 success, 2 bad input (a flag, a file, a parameter), 1 a runtime failure such as
// a broken invariant or gridlock (docs/reliability.md).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "command.hpp"
#include "core/diag.hpp"

namespace psim::app {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"models", "list car-following models, presets, parameters and vehicle classes", setup_models},
      {"discharge", "queue discharge at a signal: free road or red light downstream (paper Section 3)", setup_discharge},
      {"equilibrium", "equilibrium headways, flows and f(lambda) curves (eqs. 6, 14-16)", setup_equilibrium},
      {"run", "run one network scenario (TOML) or SUMO configuration (.sumocfg): trip statistics", setup_run},
      {"export-sumo", "write a network scenario as SUMO plain XML and routes, for netconvert and sumo",
       setup_export_sumo},
      {"sweep", "run a sweep file (TOML) on threads, or on MPI ranks under mpirun", setup_sweep},
      {"view", "write DIR/view.html: a replay of a run recorded with run --fcd, for a browser", setup_view},
      {"plot", "figures of a run's outputs: time-space diagram, travel times by class and OD, platoon sizes", setup_plot},
      {"reproduce", "the paper's experiments: Table 2 under both presets, equilibrium table", setup_reproduce},
  };
  return table;
}

CliResult run_cli(int argc, char** argv) {
  using K = CliResult::Kind;
  CLI::App app{"platoonsim: microscopic simulation of mixed ordinary, ACC and CACC traffic"};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, Handler>> handlers;
  // An unknown command gets the list of valid ones (CLI11 would only say one is required).
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& c : commands()) names.push_back(c.name);
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::cerr << "platoonsim: " << format_diagnostic(unknown_name("command", argv[1], names)) << "\n";
      return {2, K::bad_input};
    }
  }
  try {
    for (const auto& c : commands()) {
      CLI::App* sub = app.add_subcommand(c.name, c.help);
      handlers.emplace_back(sub, c.setup(*sub));
    }
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return {app.exit(e), K::ok};
  } catch (const CLI::CallForAllHelp& e) {
    return {app.exit(e), K::ok};
  } catch (const CLI::ParseError& e) {
    std::cerr << "platoonsim: error: " << e.what() << "\n";
    std::cerr << "run 'platoonsim --help' for usage\n";
    return {2, K::bad_input};
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return {2, K::bad_input};
  }
  try {
    for (auto& [sub, handler] : handlers)
      if (sub->parsed()) {
        const int status = handler();
        return {status, status == 0 ? K::ok : status == 2 ? K::bad_input : K::invariant};
      }
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return {2, K::bad_input};
  } catch (const InvariantViolation& e) {
    std::cerr << "platoonsim: invariant violated: " << e.what() << "\n";
    return {1, K::invariant};
  } catch (const std::exception& e) {
    std::cerr << "platoonsim: error: " << e.what() << "\n";
    return {1, K::internal};
  }
  return {1, K::internal};
}

}  // namespace psim::app

