// platoonsim reproduce: the paper's Sections 3-4 from one command (docs/reproduce.md).
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "core/diag.hpp"
#include "report/reproduce.hpp"
#include "mpi_comm.hpp"

namespace psim::app {

namespace {

int run(ReproduceOptions o, bool no_plots, bool quiet) {
  std::unique_ptr<Communicator> comm = make_communicator(nullptr, nullptr);
  o.plots = !no_plots;
  o.progress = !quiet;
  try {
    if (o.threads < 0 || o.threads > 4096) throw InputError(fmt::format("--threads {} must be in [0, 4096]", o.threads));
    if (o.arterial_replicates < 1 || o.arterial_replicates > 100)
      throw InputError(fmt::format("--arterial-replicates {} must be in [1, 100]", o.arterial_replicates));
    const ReproduceTiming t = reproduce(o, *comm);
    if (comm->rank() == 0)
      std::cout << fmt::format("reproduce: simulation {:.2f} s, figures {:.2f} s, total {:.2f} s; see {}/report.md\n",
                               t.simulation_s, t.plotting_s, t.total_s, o.out);
    return 0;
  } catch (const InputError&) {
    if (comm->rank() != 0) return 2;
    throw;
  }
}

}  // namespace

Handler setup_reproduce(CLI::App& sub) {
  auto o = std::make_shared<ReproduceOptions>();
  auto no_plots = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  o->plot_script = std::string(PSIM_SOURCE_DIR) + "/tools/plot/all.py";
  sub.add_option("--out", o->out, "output directory (results)");
  sub.add_option("--threads", o->threads, "worker threads (default: all cores)")->check(whole_in(1, 1024));
  sub.add_option("--arterial-replicates", o->arterial_replicates, "demand seeds per Table 4 case, pooled (default 1)")
      ->check(whole_in(1, 1000));
  sub.add_option("--scenarios", o->scenarios, "directory of sweep files instead of the embedded scenarios/paper");
  sub.add_option("--plot-script", o->plot_script, "figure script (default: tools/plot/all.py of the source tree)");
  sub.add_option("--python", o->python, "Python with matplotlib (default /usr/bin/python3)");
  sub.add_flag("--no-plots", *no_plots, "write tables and report without figures");
  sub.add_flag("--quiet", *quiet, "no progress on stderr");
  return [o, no_plots, quiet] { return run(*o, *no_plots, *quiet); };
}

}  // namespace psim::app
