// platoonsim: the command-line program. Exit status: 0 success, 2 bad input
// (a flag, a file, a parameter), 1 a runtime failure such as a broken invariant.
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
      {"reproduce", "the paper's experiments: Table 2 under both presets, equilibrium table", setup_reproduce},
  };
  return table;
}

}  // namespace psim::app

int main(int argc, char** argv) {
  using namespace psim;
  CLI::App app{"platoonsim: microscopic simulation of mixed ordinary, ACC and CACC traffic"};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, app::Handler>> handlers;
  // An unknown command gets the list of valid ones (CLI11 would only say one is required).
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& c : app::commands()) names.push_back(c.name);
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::cerr << "platoonsim: " << format_diagnostic(unknown_name("command", argv[1], names)) << "\n";
      return 2;
    }
  }
  try {
    for (const auto& c : app::commands()) {
      CLI::App* sub = app.add_subcommand(c.name, c.help);
      handlers.emplace_back(sub, c.setup(*sub));
    }
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "platoonsim: error: " << e.what() << "\n";
    std::cerr << "run 'platoonsim --help' for usage\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  try {
    for (auto& [sub, handler] : handlers)
      if (sub->parsed()) return handler();
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const InvariantViolation& e) {
    std::cerr << "platoonsim: invariant violated: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "platoonsim: error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
