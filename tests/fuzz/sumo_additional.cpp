// Fuzz target: a SUMO additional file (detectors, stopping places, signal programs, vTypes)
// beside the tiny network and its routes, built into a scenario and run.
#include "sumo_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psim;
  fuzz::write_input("in.add.xml", data, size);
  fuzz::run_sumo(fuzz::config_with("tiny.rou.xml", "in.add.xml"));
  return 0;
}
