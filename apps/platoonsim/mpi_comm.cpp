#include "mpi_comm.hpp"

#include <cstdlib>

#ifdef PSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace psim::app {

#ifdef PSIM_HAVE_MPI
namespace {

class MpiCommunicator : public Communicator {
 public:
  MpiCommunicator(int* argc, char*** argv) {
    int provided = 0;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiCommunicator() override { MPI_Finalize(); }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void barrier() override { MPI_Barrier(MPI_COMM_WORLD); }
  bool all(bool ok) override {
    int mine = ok ? 1 : 0, every = 0;
    MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return every == 1;
  }

 private:
  int rank_ = 0, size_ = 1;
};

// Started by mpirun / srun? (OpenMPI, PMI and PMIx launchers set these.)
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

std::unique_ptr<Communicator> make_communicator(int* argc, char*** argv) {
  if (launched_by_mpi()) return std::make_unique<MpiCommunicator>(argc, argv);
  return std::make_unique<Communicator>();
}
bool built_with_mpi() { return true; }
#else
std::unique_ptr<Communicator> make_communicator(int*, char***) { return std::make_unique<Communicator>(); }
bool built_with_mpi() { return false; }
#endif

}  // namespace psim::app
