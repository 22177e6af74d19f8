// Fuzz target: a SUMO configuration (.sumocfg) beside the tiny network and routes, read, built
// into a scenario and run.
#include "sumo_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psim;
  fuzz::run_sumo(fuzz::write_input("in.sumocfg", data, size));
  return 0;
}
