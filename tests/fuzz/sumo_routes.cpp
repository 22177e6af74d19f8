// Fuzz target: a SUMO route file (vTypes, routes, vehicles, trips, flows) on the tiny network,
// built into a scenario and run.
#include "sumo_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psim;
  fuzz::write_input("in.rou.xml", data, size);
  fuzz::run_sumo(fuzz::config_with("in.rou.xml", ""));
  return 0;
}
