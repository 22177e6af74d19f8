// platoonsim sweep FILE.toml --out DIR: a sweep file on threads, or on MPI ranks under mpirun.
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "core/diag.hpp"
#include "exp/runner.hpp"
#include "mpi_comm.hpp"

namespace psim::app {

namespace {

struct SweepCmdOptions {
  std::string file;
  std::string out;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
};

int run(const SweepCmdOptions& o) {
  std::unique_ptr<Communicator> comm = make_communicator(nullptr, nullptr);
  try {
    if (o.threads < 0 || o.threads > 4096) throw InputError(fmt::format("--threads {} must be in [0, 4096]", o.threads));
    const Plan plan = make_plan(read_sweep_file(o.file));
    RunnerOptions ro;
    // under MPI each rank is one process per core unless told otherwise
    ro.threads = o.threads > 0 ? o.threads : (comm->size() > 1 ? 1 : 0);
    ro.resume = o.resume;
    ro.progress = !o.quiet;
    const SweepOutcome r = run_sweep(plan, o.out, ro, *comm);
    if (comm->rank() == 0)
      std::cout << fmt::format("{}: {} runs ({} now, {} resumed) in {:.2f} s on {} rank(s); wrote {}/{{runs.csv,summary.csv,summary_metrics.csv,summary.json}}\n",
                               plan.spec.name, r.runs_total, r.runs_now, r.runs_resumed, r.wall_s, comm->size(), o.out);
    return 0;
  } catch (const InputError&) {
    if (comm->rank() != 0) return 2;  // rank 0 reports it
    throw;
  }
}

}  // namespace

Handler setup_sweep(CLI::App& sub) {
  auto o = std::make_shared<SweepCmdOptions>();
  sub.add_option("file", o->file, "sweep file (TOML, docs/sweeps.md)")->required();
  sub.add_option("--out", o->out, "output directory")->required();
  sub.add_option("--threads", o->threads, "worker threads (default: all cores; 1 per rank under MPI)")
      ->check(whole_in(1, 1024));
  sub.add_flag("--resume", o->resume, "finish an interrupted sweep in --out without repeating a run");
  sub.add_flag("--quiet", o->quiet, "no progress on stderr");
  return [o] { return run(*o); };
}

}  // namespace psim::app
