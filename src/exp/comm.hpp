// The process group a sweep runs on: one process (threads only) or MPI ranks. The MPI
// implementation lives in the application, so the library does not depend on MPI.
#pragma once

namespace psim {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  virtual void barrier() {}
  // True on every rank iff `ok` is true on every rank.
  virtual bool all(bool ok) { return ok; }
};

}  // namespace psim
