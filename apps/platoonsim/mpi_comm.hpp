// The process group of a sweep: MPI ranks when started by mpirun (and built with MPI),
// otherwise this one process.
#pragma once
#include <memory>

#include "exp/comm.hpp"

namespace psim::app {

std::unique_ptr<Communicator> make_communicator(int* argc, char*** argv);
bool built_with_mpi();

}  // namespace psim::app
